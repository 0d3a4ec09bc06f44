// Parameters declared once: parsing, range checks, presets, suggestions.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <string>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "app/params.hpp"
#include "test_config.hpp"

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
        EXPECT_NE(std::string(err.what()).find("parameter 'focal' given twice (--set focal=2 and --set focal=3)"),
                  std::string::npos)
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

namespace {
// The text a parameter's widget draws in one ImGui frame (headless: no GL, the default font),
// as ImGui's own log captures it from every text the widget renders.
std::string drawnText(Param& param) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // writes nothing into the current folder (ImGui's imgui.ini by default)
    io.DisplaySize = ImVec2(1200.0f, 400.0f);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ImGui::NewFrame();
    ImGui::SetNextWindowSize(ImVec2(1100.0f, 300.0f));
    ImGui::Begin("panel");
    ImGui::PushItemWidth(900.0f);
    ImGui::LogToBuffer();
    param.drawWidget();
    const std::string text = ImGui::GetCurrentContext()->LogBuffer.c_str();
    ImGui::LogFinish();
    ImGui::PopItemWidth();
    ImGui::End();
    ImGui::EndFrame();
    ImGui::DestroyContext();
    return text;
}
}  // namespace

// ImGui's ColorEdit3 wrote "R:0.250" in the French panel, beside "1,800".
TEST_F(Fixture, ColourFieldsSpeakThePanelsLanguage) {
    Param& diffuse = p.get("diffuse");  // (0.8, 0.5, 0.2)
    const std::string en = drawnText(diffuse);
    EXPECT_NE(en.find("R:0.800"), std::string::npos) << en;
    EXPECT_NE(en.find("G:0.500"), std::string::npos) << en;
    i18n::init(i18n::Language::French, MATHSYNTH_LOCALE_DIR);
    const std::string fr = drawnText(diffuse);
    i18n::select(i18n::Language::English);
    // Rouge, vert, bleu, a narrow no-break space before the colon, the decimal comma.
    EXPECT_NE(fr.find("R\u202F: 0,800"), std::string::npos) << fr;
    EXPECT_NE(fr.find("V\u202F: 0,500"), std::string::npos) << fr;
    EXPECT_NE(fr.find("B\u202F: 0,200"), std::string::npos) << fr;
    EXPECT_EQ(fr.find("0.800"), std::string::npos) << "a dot decimal in the French panel: " << fr;
    EXPECT_EQ(fr.find("0.5"), std::string::npos) << fr;
}

// A component that rounds to zero is shown 0.000, in both languages, never -0.000.
TEST_F(Fixture, SlidersNeverShowANegativeZero) {
    p.set("light", "-0.0001,2,-0.5");
    const std::string en = drawnText(p.get("light"));
    EXPECT_EQ(en.find("-0.000"), std::string::npos) << en;
    EXPECT_NE(en.find("0.000"), std::string::npos) << en;
    EXPECT_NE(en.find("-0.500"), std::string::npos) << en;
    i18n::init(i18n::Language::French, MATHSYNTH_LOCALE_DIR);
    const std::string fr = drawnText(p.get("light"));
    i18n::select(i18n::Language::English);
    EXPECT_EQ(fr.find("-0,000"), std::string::npos) << fr;
    EXPECT_NE(fr.find("0,000"), std::string::npos) << fr;
    EXPECT_NE(fr.find("-0,500"), std::string::npos) << fr;
}

// A panel control's action (app/record.hpp) writes several values as one change: all, or none.
TEST_F(Fixture, SetAllWritesEveryValueOrNone) {
    p.setAll({{"focal", "2"}, {"segments", "8"}});
    EXPECT_EQ(f, 2.0f);
    EXPECT_EQ(i, 8);
    EXPECT_THROW(p.setAll({{"focal", "3"}, {"segments", "2"}}), UsageError);  // 2 is below 3: the first write undone
    EXPECT_EQ(f, 2.0f);
    EXPECT_EQ(i, 8);
    EXPECT_THROW(p.setAll({{"focal", "4"}, {"no_such", "1"}}), UsageError);   // unknown: nothing written
    EXPECT_EQ(f, 2.0f);
}

// Two coupled representations of one angle, as rotations' are: the one set last is the one being
// edited (onChange), the other follows it (the demo rewrites it, Param::follows).
namespace {
struct Coupled {
    float deg = 0.0f, turns = 0.0f, zoom = 1.0f;
    int edit = 0;  // 0: deg, 1: turns
    Params p;
    Coupled() {
        p.addEnum("edit", &edit, {"deg", "turns"}, 0);
        p.addFloat("deg", &deg, 0.0f, -720.0f, 720.0f).onChange([this] { edit = 0; }).follows([this] {
            return edit != 0;
        });
        p.addFloat("turns", &turns, 0.0f, -2.0f, 2.0f).onChange([this] { edit = 1; }).follows([this] {
            return edit != 1;
        });
        p.addFloat("zoom", &zoom, 1.0f, 0.5f, 4.0f);
        p.addPreset("quarter", "a quarter turn", {{"deg", "90"}});
    }
    void derive() {  // the demo's paramsChanged: the follower from the edited one
        if (edit == 0) turns = deg / 360.0f;
        else deg = turns * 360.0f;
    }
    // What a link does: the preset, then its assignments as --set applies them, then the demo's derive.
    void reopen(const std::string& preset, const PresetValues& link) {
        p.applyPreset(preset);
        std::vector<std::string> sets;
        for (const auto& [name, text] : link) sets.push_back(name + "=" + text);
        p.setAssignments(sets);
        derive();
    }
};
}  // namespace

TEST(ParamsLink, ChangedSincePresetReopensACoupledState) {
    Coupled a;
    a.p.applyPreset("quarter");
    a.derive();
    EXPECT_TRUE(a.p.changedSincePreset().empty()) << "nothing changed since the preset";
    a.p.set("turns", "0.3");  // edit the other representation: deg follows, 108
    a.derive();
    a.p.set("zoom", "2");
    a.derive();
    ASSERT_FLOAT_EQ(a.deg, 108.0f);
    const PresetValues link = a.p.changedSincePreset();
    // The edited representation and what is independent; deg (rewritten from turns) is not state.
    EXPECT_EQ(link, (PresetValues{{"edit", "turns"}, {"turns", "0.3"}, {"zoom", "2"}}));
    Coupled b;
    b.reopen("quarter", link);
    EXPECT_EQ(b.edit, a.edit);
    EXPECT_EQ(b.turns, a.turns);
    EXPECT_EQ(b.deg, a.deg);
    EXPECT_EQ(b.zoom, a.zoom);
    // Edited again the first way: turns follows now, and the link says deg.
    a.p.set("deg", "45");
    a.derive();
    EXPECT_EQ(a.p.changedSincePreset(), (PresetValues{{"deg", "45"}, {"zoom", "2"}}));
    Coupled c;
    c.reopen("quarter", a.p.changedSincePreset());
    EXPECT_EQ(c.edit, 0);
    EXPECT_FLOAT_EQ(c.turns, 0.125f);
}

TEST(ParamsLink, WithoutFollowsTheLinkWouldEditTheLastOne) {
    // The mistake the follows() rule prevents: every changed value written, the follower after
    // the edited one, makes the follower the edited one on reopening (here turns → deg).
    Coupled a;
    a.p.applyPreset("quarter");
    a.derive();
    a.p.set("deg", "100");  // edit = deg; turns follows
    a.derive();
    PresetValues naive{{"deg", a.p.get("deg").valueString()}, {"turns", a.p.get("turns").valueString()}};
    Coupled b;
    b.reopen("quarter", naive);
    EXPECT_EQ(b.edit, 1) << "the naive link makes turns the edited one";
    Coupled c;
    c.reopen("quarter", a.p.changedSincePreset());
    EXPECT_EQ(c.edit, 0);
    EXPECT_EQ(c.deg, 100.0f);
}
