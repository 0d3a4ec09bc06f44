// Parameters declared once: parsing, range checks, presets, suggestions.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "app/params.hpp"

using namespace ms;

namespace {
struct Fixture : ::testing::Test {
    float f = 0;
    int i = 0, e = 0;
    bool b = false;
    glm::vec3 c{0}, v{0};
    glm::vec4 w{0};
    Params p;
    void SetUp() override {
        p.addFloat("focal", &f, 1.0f, 0.1f, 10.0f);
        p.addInt("segments", &i, 16, 3, 256);
        p.addBool("wireframe", &b, false);
        p.addEnum("mode", &e, {"perspective", "orthographic"}, 0);
        p.addColor("diffuse", &c, {0.8f, 0.5f, 0.2f});
        p.addVec3("light", &v, {1, 2, 3}, -10, 10);
        p.addVec4("point", &w, {1, 2, 3, 1}, -10, 10);
        p.addPreset("ortho", "Orthographic", {{"mode", "orthographic"}, {"focal", "2"}});
    }
};
}  // namespace

TEST_F(Fixture, DefaultsAreApplied) {
    EXPECT_EQ(f, 1.0f);
    EXPECT_EQ(i, 16);
    EXPECT_EQ(c, glm::vec3(0.8f, 0.5f, 0.2f));
    EXPECT_EQ(w, glm::vec4(1, 2, 3, 1));
}

TEST_F(Fixture, SetParsesEveryType) {
    p.setAssignment("focal=2.5");
    p.set("segments", "32");
    p.set("wireframe", "true");
    p.set("mode", "orthographic");
    p.set("diffuse", "1,0.5,0");
    p.set("point", "2,4,6,2");
    EXPECT_EQ(f, 2.5f);
    EXPECT_EQ(i, 32);
    EXPECT_TRUE(b);
    EXPECT_EQ(e, 1);
    EXPECT_EQ(c, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(w, glm::vec4(2, 4, 6, 2));
    EXPECT_EQ(p.get("point").valueString(), "2,4,6,2");
}

TEST_F(Fixture, RejectsBadValuesWithWhatIsAllowed) {
    auto message = [&](const std::string& name, const std::string& value) {
        try {
            p.set(name, value);
        } catch (const UsageError& err) {
            return std::string(err.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("focal", "11").find("[0.1, 10]"), std::string::npos);
    EXPECT_NE(message("focal", "nan").find("not a number"), std::string::npos);
    EXPECT_NE(message("focal", "1.0x").find("not a number"), std::string::npos);
    EXPECT_NE(message("segments", "2.5").find("not an integer"), std::string::npos);
    EXPECT_NE(message("mode", "ortho").find("did you mean 'orthographic'"), std::string::npos);
    EXPECT_NE(message("diffuse", "1,2,0").find("out of range"), std::string::npos);
    EXPECT_NE(message("point", "1,2,3").find("expected 4"), std::string::npos);
    EXPECT_NE(message("point", "1,2,3,11").find("component 4 out of range"), std::string::npos);
    EXPECT_EQ(f, 1.0f);  // nothing changed by a rejected value
}

TEST_F(Fixture, IntegersNeverWrap) {
    // 2^32 + 6 used to be read as a long and cast to int: 6 segments.
    EXPECT_THROW(p.set("segments", "4294967302"), UsageError);
    EXPECT_THROW(p.set("segments", "-4294967290"), UsageError);
    EXPECT_EQ(i, 16);
}

TEST_F(Fixture, LenientNumbersAreRefused) {
    for (const char* bad : {" 1", "1 ", "+1", "0x1p3", "0x10", "inf", "1e400", "", "1,5"}) {
        EXPECT_THROW(p.set("focal", bad), UsageError) << "'" << bad << "'";
        EXPECT_THROW(p.set("segments", bad), UsageError) << "'" << bad << "'";
    }
    EXPECT_THROW(p.set("light", "1, 2,3"), UsageError);
    EXPECT_THROW(p.set("light", "1,2,3,"), UsageError);
    EXPECT_THROW(p.set("light", "1,+2,3"), UsageError);
    EXPECT_EQ(f, 1.0f);
}

TEST_F(Fixture, AParameterGivenTwiceIsRefused) {
    try {
        p.setAssignments({"focal=2", "segments=4", "focal=3"});
        FAIL();
    } catch (const UsageError& err) {
        EXPECT_NE(std::string(err.what()).find("parameter 'focal' given twice (--set focal=2 and --set focal=3)"), std::string::npos)
            << err.what();
    }
    p.setAssignments({"focal=2", "segments=4"});
    EXPECT_EQ(f, 2.0f);
}

TEST_F(Fixture, UnknownNameSuggestsTheClosest) {
    try {
        p.set("foca", "1");
        FAIL();
    } catch (const UsageError& err) {
        EXPECT_NE(std::string(err.what()).find("did you mean 'focal'"), std::string::npos);
    }
}

TEST_F(Fixture, PresetResetsThenApplies) {
    p.set("segments", "99");
    p.applyPreset("ortho");
    EXPECT_EQ(e, 1);
    EXPECT_EQ(f, 2.0f);
    EXPECT_EQ(i, 16);  // back to default
    EXPECT_THROW(p.applyPreset("orto"), UsageError);
}

TEST(EditDistance, Basics) {
    EXPECT_EQ(editDistance("kitten", "sitting"), 3);
    EXPECT_EQ(closestOf("--fram", {"--frames", "--size"}), "--frames");
    EXPECT_EQ(closestOf("zzzzzz", {"--frames", "--size"}), "");
}
