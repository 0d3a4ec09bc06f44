// The exercises' self-checks (issue 14): for every exercise, its checks pass on the reference,
// report "to do" on the pristine stub, and recognise each of its known mistakes as that
// mistake; and the checker, run as a student runs it, reports a compile error, a crash and an
// endless loop by name while the other exercises stay checkable. No tracked file is modified:
// the student-side runs work in copies under the build tree's test output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "exercise/checks.hpp"
#include "exercise/exercise.hpp"
#include "math/transforms.hpp"
#include "process.hpp"
#include "test_config.hpp"

namespace fs = std::filesystem;
using namespace ms::exercise;

namespace {

constexpr int kTimeLimit = 60;  // generous: the tests share two cores; a hang still ends

std::vector<std::string> names() {
    std::vector<std::string> n;
    for (const Exercise* ex : all()) n.push_back(ex->id);
    return n;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class EachExercise : public ::testing::TestWithParam<std::string> {
protected:
    const Exercise& ex() const { return *find(GetParam()); }
};

TEST_P(EachExercise, ReferencePasses) {
    Outcome r = runIsolated(ex(), [&] { return ex().reference; }, kDefaultSeed, kTimeLimit);
    EXPECT_EQ(statusId(r.status), std::string("done")) << r.caseLabel << ": " << r.message << "\nexpected " << r.expected << "\ngot " << r.got;
    EXPECT_GT(r.total, 3);
    EXPECT_EQ(r.passed, r.total);
}

TEST_P(EachExercise, ReferencePassesOnOtherSeeds) {
    for (std::uint32_t seed : {1u, 777u}) {
        Outcome r = runIsolated(ex(), [&] { return ex().reference; }, seed, kTimeLimit);
        EXPECT_EQ(statusId(r.status), std::string("done")) << "seed " << seed << ", " << r.caseLabel;
    }
}

TEST_P(EachExercise, EachMistakeIsNamed) {
    ASSERT_GE(ex().mistakes.size(), 2u) << "each exercise lists at least two typical wrong answers";
    std::set<std::string> ids;
    for (const Mistake& m : ex().mistakes) {
        EXPECT_TRUE(ids.insert(m.id).second) << "mistake id given twice: " << m.id;
        Outcome r = runIsolated(ex(), [&] { return m.impl; }, kDefaultSeed, kTimeLimit);
        EXPECT_EQ(statusId(r.status), std::string("failing")) << m.id << " passes the checks: they are too weak";
        EXPECT_EQ(r.mistakeId, m.id) << m.id << " was reported as '" << r.mistakeId << "' at " << r.caseLabel;
        EXPECT_FALSE(r.expected.empty());
        EXPECT_FALSE(r.got.empty());
    }
}

TEST_P(EachExercise, StubIsPristineAndNamesTheFormula) {
    fs::path stub = fs::path(MATHSYNTH_SOURCE_DIR) / "exercises" / ex().file();
    ASSERT_TRUE(fs::exists(stub)) << stub;
    std::string text = readFile(stub);
    EXPECT_NE(text.find("TODO();"), std::string::npos) << stub << ": the stub must report à faire";
    EXPECT_NE(text.find("EN:"), std::string::npos) << stub;
    EXPECT_NE(text.find("FR :"), std::string::npos) << stub;
    if (ex().kind == Kind::Cpp)
        EXPECT_NE(text.find(std::string("MS_EXERCISE(") + ex().symbol + ")"), std::string::npos) << stub;
    for (const char* hint : ex().hints) EXPECT_GT(std::string(hint).size(), 10u);
}

// "By what it does": k·M (k ≠ 0, negative too) is the same projective transformation as M
// (slide "l'égalité": A ≡ k·A), so a matrix answer scaled by k passes, and diag(1, 1, 1, 1/k) is
// the homothety of factor k.
glm::mat4 homothetyTimesMinusTwo(const glm::vec3& h) { return -2.0f * ms::math::homothety(h); }
glm::mat4 translationTimesThree(const glm::vec3& t) { return 3.0f * ms::math::translation(t); }
glm::mat4 rotationKTimesHalf(float a) { return 0.5f * ms::math::rotationK(a); }
TEST(ExerciseComparison, ProjectivelyEquivalentMatricesPass) {
    struct Scaled { const char* id; Impl impl; };
    for (const Scaled& s : {Scaled{"homothety", cpp<glm::mat4(const glm::vec3&)>(&homothetyTimesMinusTwo)},
                            Scaled{"translation", cpp<glm::mat4(const glm::vec3&)>(&translationTimesThree)},
                            Scaled{"rotation_k", cpp<glm::mat4(float)>(&rotationKTimesHalf)}}) {
        Outcome r = runChecks(*find(s.id), s.impl, kDefaultSeed);
        EXPECT_EQ(statusId(r.status), std::string("done")) << s.id << ": " << r.caseLabel << "\nexpected " << r.expected << "\ngot " << r.got;
    }
    // The homothety of factor 2 and diag(1, 1, 1, 1/2) do the same to every point.
    const float k = 2.0f;
    glm::mat4 inW(1.0f);
    inW[3][3] = 1.0f / k;
    EXPECT_TRUE(sameBehaviour(matrixActing(ms::math::homothety(glm::vec3(k)), true), matrixActing(inW, true), 1e-5f));
    // ...which a comparison without the division by w would refuse.
    EXPECT_FALSE(sameBehaviour(matrixActing(ms::math::homothety(glm::vec3(k)), false), matrixActing(inW, false), 1e-5f));
}

INSTANTIATE_TEST_SUITE_P(Exercises, EachExercise, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(ExerciseRegistry, CoversEveryChapterInOrder) {
    std::vector<std::string> chapters;
    for (const Exercise* ex : all())
        if (chapters.empty() || chapters.back() != ex->chapter) chapters.push_back(ex->chapter);
    EXPECT_EQ(chapters, (std::vector<std::string>{"01_homogeneous", "02_transforms", "03_projections", "04_rotations",
                                                  "05_lighting", "06_shading"}));
    EXPECT_GE(all().size(), 30u);
    int glsl = 0;
    for (const Exercise* ex : all()) glsl += ex->kind == Kind::Glsl;
    EXPECT_GE(glsl, 2);
}

// ---- the checker as a student runs it ------------------------------------------------------

struct CheckRun {
    ms::test::ProcessResult result;
    std::string json;
};

// `libs` names the folder of the compiled exercises: runs on the same sources share it (no rebuild).
CheckRun check(const std::vector<std::string>& args, const std::string& name, const std::string& libs = "") {
    fs::path out = ms::test::outputDir("exercises-" + name);
    fs::path libDir = libs.empty() ? out / "lib" : fs::path(ms::test::outputDir("exercises-" + libs)) / "lib";
    std::vector<std::string> argv = {MATHSYNTH_EXERCISE_CHECK, "--lang", "en", "--lib-dir", libDir.string(),
                                     "--json", (out / "result.json").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    CheckRun r;
    r.result = ms::test::runProcess(argv, {}, 600);
    r.json = readFile(out / "result.json");
    return r;
}

std::string statusIn(const std::string& json, const std::string& name) {
    std::smatch m;
    std::regex re("\"name\": \"" + name + "\", \"chapter\": \"[^\"]*\", \"status\": \"([a-z-]+)\"");
    return std::regex_search(json, m, re) ? m[1].str() : "absent";
}

TEST(ExerciseChecker, PristineStubsAreAllToDo) {
    CheckRun r = check({"--stubs", std::string(MATHSYNTH_SOURCE_DIR) + "/exercises", "--time-limit", "60"}, "stubs");
    EXPECT_EQ(r.result.exitCode, 0) << r.result.out << r.result.err;
    for (const Exercise* ex : all()) EXPECT_EQ(statusIn(r.json, ex->id), "todo") << ex->id << "\n" << r.result.out;
    EXPECT_NE(r.result.out.find("0 done, 0 to fix, " + std::to_string(all().size()) + " to do."), std::string::npos) << r.result.out;
}

// A student's folder: the pristine stubs, with some exercises written (right, wrong, broken).
void write(const fs::path& work, const std::string& file, const std::string& from, const std::string& to) {
    fs::path p = work / file;
    std::string text = readFile(p);
    std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << p;
    text.replace(at, from.size(), to);
    std::ofstream(p) << text;
}

TEST(ExerciseChecker, NamesCompileErrorsCrashesLoopsAndMistakes) {
    fs::path work = ms::test::outputDir("exercises-student") + "/work";
    fs::remove_all(work);
    fs::copy(fs::path(MATHSYNTH_SOURCE_DIR) / "exercises", work, fs::copy_options::recursive);
    const std::string stubMat = "    TODO();\n    return glm::mat4(1.0f);";
    write(work, "02_transforms/translation.cpp", stubMat, "    return mat4FromRows(1, 0, 0, t.x  0, 1, 0, t.y, 0, 0, 1, t.z, 0, 0, 0, 1);");
    write(work, "03_projections/perspective.cpp", stubMat,
          "    if (f > 1.5f) { volatile int* p = nullptr; *p = 1; }\n    return mat4FromRows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1 / f, 0);");
    write(work, "03_projections/orthographic.cpp", stubMat, "    return mat4FromRows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, f, 0, 0, 0, 1);");
    write(work, "04_rotations/slerp.cpp", "    TODO();\n    return q0;", "    while (t < 2.0f) t = t * 1.0f;\n    return q0;");
    write(work, "06_shading/flat_mean.cpp", "    TODO();\n    return glm::vec3(0.0f);", "    return c3;");
    write(work, "05_lighting/lighting_terms.glsl", "vec3 ambientTerm(vec3 C_a, vec3 I_a) {\n    TODO();\n    return vec3(0.0);",
          "vec3 ambientTerm(vec3 C_a, vec3 I_a) {\n    return C_a * I_a\n");

    CheckRun r = check({"--stubs", work.string(), "--time-limit", "60"}, "student");
    const std::string& out = r.result.out;
    EXPECT_EQ(r.result.exitCode, 1) << out << r.result.err;
    EXPECT_EQ(statusIn(r.json, "translation"), "compile-error");
    EXPECT_EQ(statusIn(r.json, "perspective"), "crashed");
    EXPECT_EQ(statusIn(r.json, "orthographic"), "done");  // checkable beside a broken file
    EXPECT_EQ(statusIn(r.json, "slerp"), "timeout");
    EXPECT_EQ(statusIn(r.json, "flat_mean"), "failing");
    EXPECT_EQ(statusIn(r.json, "lighting_terms"), "compile-error");
    EXPECT_EQ(statusIn(r.json, "rotation_i"), "todo");
    EXPECT_NE(r.json.find("\"mistake\": \"provoking\""), std::string::npos) << r.json;
    // The first failing exercise is detailed: the compiler's first error, with file and line.
    EXPECT_TRUE(std::regex_search(out, std::regex("does not compile: .*02_transforms/translation.cpp:19:[0-9]+: error:"))) << out;

    CheckRun crash = check({"--stubs", work.string(), "--time-limit", "60", "perspective"}, "crash", "student");
    EXPECT_NE(crash.result.out.find("crashed in seedPerspective(f = 2)"), std::string::npos) << crash.result.out;
    CheckRun loop = check({"--stubs", work.string(), "--time-limit", "2", "slerp"}, "loop", "student");
    EXPECT_NE(loop.result.out.find("took too long in slerp("), std::string::npos) << loop.result.out;
    CheckRun named = check({"--stubs", work.string(), "--time-limit", "60", "flat_mean"}, "named", "student");
    EXPECT_NE(named.result.out.find("Known mistake: the last vertex's colour"), std::string::npos) << named.result.out;
    CheckRun glsl = check({"--stubs", work.string(), "--time-limit", "60", "lighting_terms"}, "glsl-error", "student");
    EXPECT_TRUE(std::regex_search(glsl.result.out, std::regex("lighting_terms.glsl:2[0-9]:[0-9]+: error"))) << glsl.result.out;
}

TEST(ExerciseChecker, BadUsageIsOneLine) {
    auto r = ms::test::runProcess({MATHSYNTH_EXERCISE_CHECK, "--lang", "en", "nosuch"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no exercise named \"nosuch\" (allowed: to_cartesian,"), std::string::npos) << r.err;
    auto m = ms::test::runProcess({MATHSYNTH_EXERCISE_CHECK, "--lang", "en", "--mistake", "perspective:nosuch"});
    EXPECT_EQ(m.exitCode, 2);
    auto s = ms::test::runProcess({MATHSYNTH_EXERCISE_CHECK, "--lang", "en", "--seed", "x"});
    EXPECT_EQ(s.exitCode, 2);
    EXPECT_NE(s.err.find("--seed wants a whole number"), std::string::npos) << s.err;
}

}  // namespace
