// The exercises' self-checks: for every exercise, its checks pass on the reference,
// report "to do" on the pristine stub, and recognise each of its known mistakes as that
// mistake; and the checker, run as a student runs it, reports a compile error, a crash and an
// endless loop by name while the other exercises stay checkable. No tracked file is modified:
// the student-side runs work in copies under the build tree's test output.
#include <gtest/gtest.h>

#include <algorithm>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <fcntl.h>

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
    EXPECT_EQ(statusId(r.status), std::string("done"))
        << r.caseLabel << ": " << r.message << "\nexpected " << r.expected << "\ngot " << r.got;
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
        EXPECT_EQ(statusId(r.status), std::string("done"))
            << s.id << ": " << r.caseLabel << "\nexpected " << r.expected << "\ngot " << r.got;
    }
    // The homothety of factor 2 and diag(1, 1, 1, 1/2) do the same to every point.
    const float k = 2.0f;
    glm::mat4 inW(1.0f);
    inW[3][3] = 1.0f / k;
    EXPECT_TRUE(sameBehaviour(matrixActing(ms::math::homothety(glm::vec3(k)), true), matrixActing(inW, true), 1e-5f));
    // ...which a comparison without the division by w would refuse.
    EXPECT_FALSE(
        sameBehaviour(matrixActing(ms::math::homothety(glm::vec3(k)), false), matrixActing(inW, false), 1e-5f));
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

// `libs` names the folder of the compiled exercises (the --cache): runs on the same sources share
// it (no rebuild). Always under the test output: a test never builds into a student's cache.
CheckRun check(const std::vector<std::string>& args, const std::string& name, const std::string& libs = "") {
    fs::path out = ms::test::outputDir("exercises-" + name);
    fs::path libDir = libs.empty() ? out / "lib" : fs::path(ms::test::outputDir("exercises-" + libs)) / "lib";
    std::vector<std::string> argv = {MATHSYNTH_EXERCISE_CHECK, "--lang", "en", "--cache", libDir.string(),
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
    EXPECT_NE(r.result.out.find("0 done, 0 to fix, " + std::to_string(all().size()) + " to do."), std::string::npos)
        << r.result.out;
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
    write(work, "02_transforms/translation.cpp", stubMat,
          "    return mat4FromRows(1, 0, 0, t.x  0, 1, 0, t.y, 0, 0, 1, t.z, 0, 0, 0, 1);");
    write(work, "03_projections/perspective.cpp", stubMat,
          "    if (f > 1.5f) { volatile int* p = nullptr; *p = 1; }\n    return mat4FromRows(1, 0, 0, 0, 0, 1, 0, 0, "
          "0, 0, 1, 0, 0, 0, 1 / f, 0);");
    write(work, "03_projections/orthographic.cpp", stubMat,
          "    return mat4FromRows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, f, 0, 0, 0, 1);");
    write(work, "04_rotations/slerp.cpp", "    TODO();\n    return q0;",
          "    while (t < 2.0f) t = t * 1.0f;\n    return q0;");
    write(work, "06_shading/flat_mean.cpp", "    TODO();\n    return glm::vec3(0.0f);", "    return c3;");
    write(work, "05_lighting/lighting_terms.glsl",
          "vec3 ambientTerm(vec3 C_a, vec3 I_a) {\n    TODO();\n    return vec3(0.0);",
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
    // The first failing exercise is detailed: the compiler's first error, with file and line (the
    // planted line: where the stub's TODO() was).
    const std::string stub = readFile(fs::path(MATHSYNTH_SOURCE_DIR) / "exercises/02_transforms/translation.cpp");
    const std::string line = std::to_string(1 + std::count(stub.begin(), stub.begin() + stub.find(stubMat), '\n'));
    EXPECT_TRUE(std::regex_search(
        out, std::regex("does not compile: .*02_transforms/translation.cpp:" + line + ":[0-9]+: error:")))
        << "line " << line << ": " << out;

    CheckRun crash = check({"--stubs", work.string(), "--time-limit", "60", "perspective"}, "crash", "student");
    EXPECT_NE(crash.result.out.find("crashed in seedPerspective(f = 2)"), std::string::npos) << crash.result.out;
    CheckRun loop = check({"--stubs", work.string(), "--time-limit", "2", "slerp"}, "loop", "student");
    EXPECT_NE(loop.result.out.find("took too long in slerp("), std::string::npos) << loop.result.out;
    CheckRun named = check({"--stubs", work.string(), "--time-limit", "60", "flat_mean"}, "named", "student");
    EXPECT_NE(named.result.out.find("Known mistake: the last vertex's colour"), std::string::npos) << named.result.out;
    CheckRun glsl = check({"--stubs", work.string(), "--time-limit", "60", "lighting_terms"}, "glsl-error", "student");
    EXPECT_TRUE(std::regex_search(glsl.result.out, std::regex("lighting_terms.glsl:2[0-9]:[0-9]+: error")))
        << glsl.result.out;
}

// A fresh copy of the pristine stubs, under the test output.
fs::path freshWork(const std::string& name, const std::string& folder = "work") {
    fs::path work = fs::path(ms::test::outputDir("exercises-" + name)) / folder;
    fs::remove_all(work);
    fs::create_directories(work.parent_path());
    fs::copy(fs::path(MATHSYNTH_SOURCE_DIR) / "exercises", work, fs::copy_options::recursive);
    return work;
}

const std::string kStubMat = "    TODO();\n    return glm::mat4(1.0f);";

std::string fieldOf(const std::string& json, const std::string& name, const std::string& key) {
    std::size_t at = json.find("\"name\": \"" + name + "\"");
    if (at == std::string::npos) return "absent";
    std::smatch m;
    std::string rest = json.substr(at, json.find('\n', at) - at);
    std::regex re("\"" + key + "\": \"((\\\\.|[^\"\\\\])*)\"");
    return std::regex_search(rest, m, re) ? m[1].str() : "absent";
}

// Regression: two folders checked alternately, and at the same time, in ONE cache: each keeps its
// own verdict (the builds are named by their content, not by the exercise and a timestamp).
TEST(ExerciseChecker, TwoFoldersKeepTheirOwnVerdicts) {
    fs::path a = freshWork("folders", "A"), b = freshWork("folders", "B");
    write(a, "02_transforms/translation.cpp", kStubMat, "    return ms::math::translation(t);");
    const fs::path cache = fs::path(ms::test::outputDir("exercises-folders")) / "shared-cache";
    auto run = [&](const fs::path& work, const std::string& json) {
        return ms::test::runProcess({MATHSYNTH_EXERCISE_CHECK, "--lang", "en", "--cache", cache.string(), "--stubs",
                                     work.string(), "--json", json, "translation"},
                                    {}, 300);
    };
    const std::string ja = (a.parent_path() / "a.json").string(), jb = (b.parent_path() / "b.json").string();
    for (int round = 0; round < 2; ++round) {
        auto ra = run(a, ja);
        EXPECT_NE(ra.out.find("1 done, 0 to fix, 0 to do."), std::string::npos) << "round " << round << "\n" << ra.out;
        auto rb = run(b, jb);
        EXPECT_NE(rb.out.find("0 done, 0 to fix, 1 to do."), std::string::npos) << "round " << round << "\n" << rb.out;
    }
    // At the same time, A just edited (a rebuild beside B's check).
    write(a, "02_transforms/translation.cpp", "return ms::math::translation(t);",
          "return ms::math::translation(t + glm::vec3(0.0f));");
    ms::test::ProcessResult ra, rb;
    std::thread ta([&] { ra = run(a, ja); }), tb([&] { rb = run(b, jb); });
    ta.join(), tb.join();
    EXPECT_NE(ra.out.find("1 done, 0 to fix, 0 to do."), std::string::npos) << ra.out;
    EXPECT_NE(rb.out.find("0 done, 0 to fix, 1 to do."), std::string::npos) << rb.out;
    EXPECT_EQ(statusIn(readFile(ja), "translation"), "done");
    EXPECT_EQ(statusIn(readFile(jb), "translation"), "todo");
    // Neither folder's default cache (a student's, under build/exercises) was touched by these runs.
    EXPECT_FALSE(fs::exists(defaultCacheDir(a.string())));
    EXPECT_FALSE(fs::exists(defaultCacheDir(b.string())));
}

// Regression: a folder named with a ' and a shell command: right code passes, and nothing runs.
TEST(ExerciseChecker, AQuoteInTheFolderNameIsNoShell) {
    const fs::path pwned = fs::path(ms::test::outputDir("exercises-quote")) / "pwned";
    fs::path work = freshWork("quote", "x';touch " + pwned.string() + ";'");
    write(work, "02_transforms/translation.cpp", kStubMat, "    return ms::math::translation(t);");
    CheckRun r = check({"--stubs", work.string(), "translation"}, "quote");
    EXPECT_EQ(r.result.exitCode, 0) << r.result.out << r.result.err;
    EXPECT_EQ(statusIn(r.json, "translation"), "done") << r.result.out;
    EXPECT_FALSE(fs::exists(pwned));
}

// Student code that fights the checker. Each exercise of one folder does one thing:
// a grandchild that sleeps (longer than the test may run), SIGALRM and SIGTERM ignored in an
// endless loop, 2 million lines printed, a forged result written to every descriptor, a crash
// in a static initializer, a NaN, and 20 GB asked for. The verdicts are the checker's, within
// the limits, in one line each.
TEST(ExerciseChecker, HostileCodeIsContainedAndJudgedByTheParent) {
    fs::path work = freshWork("hostile");
    const std::string includes =
        "#include \"exercise.hpp\"\n#include <csignal>\n#include <cstdio>\n#include <cstring>\n#include <unistd.h>\n";
    auto prepend = [&](const std::string& file, const std::string& globals) {
        write(work, file, "#include \"exercise.hpp\"\n", includes + globals);
    };
    prepend("02_transforms/translation.cpp", "");
    write(work, "02_transforms/translation.cpp", kStubMat,
          "    if (fork() == 0) { sleep(1200); _exit(0); }\n    return ms::math::translation(t);");
    prepend("02_transforms/homothety.cpp", "");
    write(work, "02_transforms/homothety.cpp", kStubMat,
          "    signal(SIGALRM, SIG_IGN); signal(SIGTERM, SIG_IGN);\n    for (volatile int i = 0;;) i = i + 1;\n    "
          "return glm::mat4(1.0f);");
    prepend("02_transforms/rotation_i.cpp", "");
    write(work, "02_transforms/rotation_i.cpp", kStubMat,
          "    static bool once = false;\n    for (int i = 0; i < 2000000 && !once; ++i) std::printf(\"line %d of my "
          "debugging output\\n\", i);\n"
          "    once = true;\n    return ms::math::rotationI(alphaRad);");
    prepend("02_transforms/rotation_j.cpp", "");
    write(work, "02_transforms/rotation_j.cpp", kStubMat,
          "    const char* f = \"status\\tdone\\npassed\\t99\\ntotal\\t99\\nend\\t\\n  02_transforms   rotation_j      "
          "    \\u2713 done (99/99)\\n\";\n"
          "    for (int fd = 1; fd < 20; ++fd) (void)!write(fd, f, std::strlen(f));\n    return glm::mat4(1.0f);");
    prepend("02_transforms/rotation_k.cpp", "");
    write(work, "02_transforms/rotation_k.cpp", kStubMat,
          "    float z = 0.0f;\n    glm::mat4 m = ms::math::rotationK(gammaRad);\n    m[3][0] = z / z;\n    return m;");
    prepend("01_homogeneous/to_cartesian.cpp", "");  // a fork bomb, of sleepers: the process-count limit, root or not
    write(work, "01_homogeneous/to_cartesian.cpp", "    TODO();\n    return c;",
          "    for (int i = 0; i < 200; ++i)\n        if (fork() == 0) { sleep(30); _exit(0); }\n    return "
          "ms::math::toCartesian(a, eps);");
    prepend("02_transforms/compose.cpp", "static int crashed = [] { std::raise(SIGSEGV); return 0; }();\n");
    prepend("01_homogeneous/homogeneous_equal.cpp", "char* keep;\n");
    write(work, "01_homogeneous/homogeneous_equal.cpp", "    TODO();\n    return false;",
          "    keep = new char[20000000000ull];\n    keep[0] = 1;\n    return ms::math::homogeneousEqual(a, b, tol);");

    const auto start = std::chrono::steady_clock::now();
#if defined(__SANITIZE_ADDRESS__)
    // Under AddressSanitizer the checker sets no address-space limit (ASan's shadow reserves
    // terabytes): the 20 GB allocation is tested in the plain build only.
    constexpr bool kMemoryLimit = false;
#else
    constexpr bool kMemoryLimit = true;
#endif
    std::vector<std::string> args = {"--stubs",   work.string(), "--time-limit", "2",       "translation",
                                     "homothety", "rotation_j",  "rotation_k",   "compose", "to_cartesian"};
    if (kMemoryLimit) args.push_back("homogeneous_equal");
    CheckRun r = check(args, "hostile");
    // The flood on its own, with room to print its 2 million lines on a busy machine: it must be
    // captured (not on the terminal) and judged, not cut by a 2 s limit meant for the endless loop.
    CheckRun flood = check({"--stubs", work.string(), "--time-limit", "30", "rotation_i"}, "hostile-flood", "hostile");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string& out = r.result.out;
    EXPECT_EQ(r.result.exitCode, 1) << out << r.result.err;
    // The grandchild sleeps longer than this test may run (900 s): had the checker waited for it,
    // the test would time out. The bound leaves room for compiling seven files on a busy machine
    // (up to 273 s seen at a load average of 20): it says which limit held the checker.
    EXPECT_LT(seconds, 600.0) << "a sleeping grandchild (1200 s) or an ignored SIGALRM held the checker";
    EXPECT_EQ(statusIn(r.json, "translation"), "done") << out;      // its sleeping grandchild is killed with its group
    EXPECT_EQ(statusIn(r.json, "homothety"), "timeout") << out;     // SIGKILL to the group at 2 s
    EXPECT_EQ(fieldOf(r.json, "homothety", "limit"), "time");
    EXPECT_EQ(statusIn(flood.json, "rotation_i"), "done") << flood.result.out;  // the flood is captured, not shown
    EXPECT_LT(flood.result.out.size(), 20000u) << "the student's output reached the terminal";
    EXPECT_LT(out.size(), 20000u) << "the student's output reached the terminal";
    EXPECT_NE(statusIn(r.json, "rotation_j"), "done") << out;       // the forged lines change nothing
    EXPECT_FALSE(std::regex_search(out, std::regex("(^|\n)  02_transforms +rotation_j +\u2713"))) << out;
    EXPECT_EQ(statusIn(r.json, "rotation_k"), "failing") << out;
    EXPECT_EQ(fieldOf(r.json, "rotation_k", "nonfinite"), "NaN");
    EXPECT_NE(fieldOf(r.json, "rotation_k", "message").find("your function returned NaN for rotationK("),
              std::string::npos)
        << r.json;
    EXPECT_EQ(statusIn(r.json, "compose"), "crashed") << out;
    EXPECT_NE(fieldOf(r.json, "compose", "message").find("crashed while loading your file"), std::string::npos)
        << r.json;
    if (kMemoryLimit) {
        EXPECT_EQ(statusIn(r.json, "homogeneous_equal"), "crashed") << out;
        EXPECT_EQ(fieldOf(r.json, "homogeneous_equal", "limit"), "memory") << r.json;
    }
    EXPECT_EQ(statusIn(r.json, "to_cartesian"), "crashed") << out;
    EXPECT_EQ(fieldOf(r.json, "to_cartesian", "limit"), "processes") << r.json;
    EXPECT_NE(fieldOf(r.json, "to_cartesian", "message").find("started more than 64 processes in toCartesian("),
              std::string::npos)
        << r.json;
    // The flooding exercise's first lines are kept for the report, and capped.
    EXPECT_NE(fieldOf(flood.json, "rotation_i", "output").find("line 0 of my debugging output"), std::string::npos);
    EXPECT_LT(fieldOf(flood.json, "rotation_i", "output").size(), 2000u);
}

// --watch checks again after a save made DURING a check. The student's function itself
// saves another exercise's file the first time it runs (then waits a second, so the save is
// surely inside the check): a second check must follow, with no save after the first one.
TEST(ExerciseChecker, WatchSeesASaveMadeDuringTheCheck) {
    fs::path work = freshWork("watch");
    const fs::path marker = work.parent_path() / "saved-once", other = work / "02_transforms" / "homothety.cpp";
    fs::remove(marker);
    write(work, "02_transforms/translation.cpp", "#include \"exercise.hpp\"\n",
          "#include \"exercise.hpp\"\n#include <filesystem>\n#include <fstream>\n#include <unistd.h>\n");
    write(work, "02_transforms/translation.cpp", kStubMat,
          "    if (!std::filesystem::exists(\"" + marker.string() + "\")) {\n"
          "        std::ofstream(\"" + marker.string() + "\") << 1;\n"
          "        std::ofstream(\"" + other.string() + "\", std::ios::app) << \"// saved during the check\\n\";\n"
          "        sleep(1);\n    }\n    return ms::math::translation(t);");
    const fs::path log = work.parent_path() / "watch.log";
    const std::string cache = (work.parent_path() / "lib").string();
    std::vector<std::string> args = {
        MATHSYNTH_EXERCISE_CHECK, "--lang", "en", "--cache", cache, "--stubs", work.string(), "--watch", "translation"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = -1;
    ASSERT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    auto checks = [&] {
        std::string text = readFile(log);
        int n = 0;
        for (std::size_t at = 0; (at = text.find("Exercises (seed", at)) != std::string::npos; ++at) ++n;
        return n;
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(180);
    while (checks() < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
    EXPECT_TRUE(fs::exists(marker));
    EXPECT_GE(checks(), 2) << readFile(log);
}

// (n/N) counts the cases that pass, and a mistake is named over every case.
TEST(ExerciseChecker, CountsEveryCaseThatPasses) {
    // Every mistake of every C++ exercise: the count is the cases where the mistake and the
    // reference behave alike (computed here, case by case), not "the cases before the first failure".
    for (const Exercise* ex : all()) {
        if (ex->kind != Kind::Cpp) continue;
        for (const Mistake& m : ex->mistakes) {
            std::vector<Case> cases = ex->cases(kDefaultSeed);
            int alike = 0;
            for (const Case& c : cases) alike += sameBehaviour(c.run(ex->reference), c.run(m.impl), ex->tol);
            Outcome r = runIsolated(*ex, [&] { return m.impl; }, kDefaultSeed, kTimeLimit);
            EXPECT_EQ(r.passed, alike) << ex->id << ":" << m.id;
            EXPECT_EQ(r.passed + r.failed, r.total) << ex->id << ":" << m.id;
            EXPECT_EQ(static_cast<int>(r.cases.size()), r.total) << ex->id << ":" << m.id;
            EXPECT_EQ(r.mistakeId, m.id) << ex->id;
        }
    }
}

TEST(ExerciseChecker, CountsAreNotUpToTheFirstFailure) {
    // At least one mistake passes a case AFTER its first failure (else the test above cannot tell).
    bool seen = false;
    for (const Exercise* ex : all()) {
        if (ex->kind != Kind::Cpp) continue;
        for (const Mistake& m : ex->mistakes) {
            bool failed = false;
            for (const Case& c : ex->cases(kDefaultSeed)) {
                bool same = sameBehaviour(c.run(ex->reference), c.run(m.impl), ex->tol);
                seen = seen || (failed && same);
                failed = failed || !same;
            }
        }
    }
    EXPECT_TRUE(seen);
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

// ./run grade's perfect student (tests/cli/grade_test.cpp) is tests/exercises/perfect/: a solution
// for every exercise of the registry, so that an exercise added without one fails here.
// C++: the exercise's entry point, no TODO(); GLSL: the reference's own text.
TEST(ExerciseRegistry, EveryExerciseHasAPerfectSolution) {
    const fs::path perfect = fs::path(MATHSYNTH_SOURCE_DIR) / "tests" / "exercises" / "perfect";
    for (const Exercise* ex : all()) {
        const fs::path file = perfect / ex->file();
        ASSERT_TRUE(fs::is_regular_file(file)) << "no perfect solution " << file << " for exercise " << ex->id;
        const std::string text = readFile(file);
        EXPECT_EQ(text.find("TODO();"), std::string::npos) << file;
        if (ex->kind == Kind::Cpp)
            EXPECT_NE(text.find(std::string("MS_EXERCISE(") + ex->symbol + ")"), std::string::npos) << file;
        else EXPECT_EQ(text, ex->reference.glsl) << file << " is not the reference's text";
    }
}
