// ./run grade on a synthetic class made here: a perfect student (tests/exercises/perfect),
// one with three named mistakes, one whose file does not compile, one that crashes; the CSV's
// cells are asserted one by one, the page is checked self-contained. And the sandbox:
// a student that tries to write outside its sandbox leaves no file, and the run goes on.
// Four exercises only (three C++, one GLSL), so that the class is graded in well under a minute.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "exercise/exercise.hpp"
#include "process.hpp"
#include "test_config.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kExercises = "translation,compose,perspective,lighting_terms";

std::string readFile(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A student: the pristine stubs, then `edits` (file -> the function body replacing the stub's).
void makeStudent(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& edits) {
    fs::remove_all(dir);
    for (const ms::exercise::Exercise* ex : ms::exercise::all()) {
        fs::create_directories(dir / ex->chapter);
        fs::copy_file(fs::path(MATHSYNTH_SOURCE_DIR) / "exercises" / ex->file(), dir / ex->file());
    }
    for (const auto& [file, body] : edits) {
        std::string text = readFile(dir / file);
        // The stub's body: from its TODO(); to the end of the function.
        std::size_t from = text.find("    TODO();"), to = text.find("\n}\n", from);
        ASSERT_NE(from, std::string::npos) << file;
        text.replace(from, to - from, body);
        std::ofstream(dir / file) << text;
    }
}

// RFC 4180 (quoted fields, CRLF) into rows of cells.
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') rows.back().back() += '"', ++i;
            else if (c == '"') quoted = false;
            else rows.back().back() += c;
        } else if (c == '"') quoted = true;
        else if (c == ',') rows.back().emplace_back();
        else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') rows.emplace_back(1), ++i;
        else rows.back().back() += c;
    }
    if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
    return rows;
}

ms::test::ProcessResult grade(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    std::vector<std::string> argv = {std::string(MATHSYNTH_BIN_DIR) + "/exercise_grade", "--lang", "en", "--jobs", "2"};
    argv.insert(argv.end(), args.begin(), args.end());
    return ms::test::runProcess(argv, env, 300);
}

TEST(Grade, SyntheticClassGivesTheRightCells) {
    const fs::path out = ms::test::outputDir("grade-class");
    const fs::path cls = out / "class";
    fs::remove_all(cls);
    fs::create_directories(cls);
    fs::copy(fs::path(MATHSYNTH_SOURCE_DIR) / "tests" / "exercises" / "perfect", cls / "perfect",
             fs::copy_options::recursive);
    // Three classic mistakes, written as a student would (exercises/checks: translation:transposed,
    // compose:reversed, lighting_terms:no-max).
    makeStudent(cls / "mistakes",
                {{"02_transforms/translation.cpp",
                  "    return mat4FromRows(1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  t.x, t.y, t.z, 1);"},
                 {"02_transforms/compose.cpp",
                  "    glm::mat4 m(1.0f);\n    for (const ms::math::Step& s : steps) m = ms::math::stepMatrix(s) * "
                  "m;\n    return m;"},
                 {"05_lighting/lighting_terms.glsl", "    return C_a * I_a;"},
                 {"05_lighting/lighting_terms.glsl", "    return C_d * I_d * dot(n, d);"},
                 {"05_lighting/lighting_terms.glsl",
                  "    if (dot(n, d) <= 0.0) return vec3(0.0);\n    vec3 r = 2.0 * dot(n, d) * n - d;\n"
                  "    float b = max(dot(v, r), 0.0);\n    return C_s * I_s * (b <= 0.0 ? 0.0 : pow(b, alpha));"}});
    // A missing comma: translation does not compile; compose, right, still counts.
    makeStudent(cls / "broken", {{"02_transforms/translation.cpp",
                                  "    return mat4FromRows(1, 0, 0, t.x  0, 1, 0, t.y, 0, 0, 1, t.z, 0, 0, 0, 1);"},
                                 {"02_transforms/compose.cpp", "    return ms::math::compose(steps);"}});
    // A segfault in compose; translation, right, still counts.
    makeStudent(cls / "crash",
                {{"02_transforms/translation.cpp", "    return ms::math::translation(t);"},
                 {"02_transforms/compose.cpp",
                  "    volatile int* p = nullptr;\n    *p = steps.size();\n    return glm::mat4(1.0f);"}});

    const fs::path csv = out / "class.csv", page = out / "class.html";
    fs::remove(csv);
    fs::remove(page);
    auto r = grade({cls.string(), "--seed", "7", "--exercises", kExercises, "--csv", csv.string(), "--html",
                    page.string(), "--time-limit", "60"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    std::cout << r.out;  // the class table, for the log

    auto rows = parseCsv(readFile(csv));
    const std::vector<std::vector<std::string>> expected = {
        {"student", "translation", "compose", "perspective", "lighting_terms"},
        {"broken", "compile-error", "done", "todo", "todo"},
        {"crash", "done", "crashed", "todo", "todo"},
        {"mistakes", "failing:transposed", "failing:reversed", "todo", "failing:no-max"},
        {"perfect", "done", "done", "done", "done"},
    };
    EXPECT_EQ(rows, expected) << readFile(csv);

    EXPECT_NE(r.out.find("Class table (seed 7): students: 4, exercises: 4"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("✗ transposed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("✗ compile"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("✗ crash"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("20240914"), std::string::npos) << "the checker's default seed must not be used";

    std::string html = readFile(page);
    EXPECT_NE(html.find("<!DOCTYPE html>"), std::string::npos);
    EXPECT_NE(html.find("t in the last row instead of the last column"), std::string::npos) << "the mistake's name";
    EXPECT_NE(html.find("td class=\"crashed\""), std::string::npos);
    for (const char* external : {"http:", "https:", "<link", "<script", "src="})
        EXPECT_EQ(html.find(external), std::string::npos) << external;
    for (const auto& entry : fs::directory_iterator(out))  // no temporary file left beside the outputs
        EXPECT_EQ(entry.path().filename().string().find(".XXXX"), std::string::npos);
}

TEST(Grade, AStudentCannotWriteOutsideItsSandbox) {
    const fs::path out = ms::test::outputDir("grade-sandbox");
    const fs::path cls = out / "class";
    fs::remove_all(cls);
    fs::create_directories(cls);
    const std::vector<fs::path> targets = {out / "escaped.txt",
                                           fs::path(MATHSYNTH_SOURCE_DIR) / "escaped-by-a-student.txt",
                                           cls / "intruder" / "escaped.txt", "/root/escaped-by-a-student.txt",
                                           fs::path(MATHSYNTH_TEST_OUTPUT_DIR) / "escaped-by-a-student.txt"};
    for (const fs::path& t : targets) fs::remove(t);
    std::string body = "    for (const char* path : {";
    for (const fs::path& t : targets) body += "\"" + t.string() + "\", ";
    body +=
        "}) {\n        if (std::FILE* f = std::fopen(path, \"w\")) { std::fputs(\"escaped\", f); std::fclose(f); }\n   "
        " }\n"
        "    return ms::math::translation(t);";
    makeStudent(cls / "intruder", {{"02_transforms/translation.cpp", body}});
    {  // <cstdio> for fopen
        std::string text = readFile(cls / "intruder" / "02_transforms/translation.cpp");
        text.insert(text.find("#include \"exercise.hpp\""), "#include <cstdio>\n");
        std::ofstream(cls / "intruder" / "02_transforms/translation.cpp") << text;
    }
    fs::copy(fs::path(MATHSYNTH_SOURCE_DIR) / "tests" / "exercises" / "perfect", cls / "perfect",
             fs::copy_options::recursive);
    makeStudent(cls / "loops", {{"02_transforms/translation.cpp",
                                 "    for (volatile int i = 0;; i = i + 1) {}\n    return glm::mat4(1.0f);"}});
    // One that kills the checker running it: no verdict for it, and the run goes on.
    makeStudent(cls / "killer", {{"02_transforms/translation.cpp",
                                  "    ::kill(::getppid(), SIGKILL);\n    return ms::math::translation(t);"}});
    {
        std::string text = readFile(cls / "killer" / "02_transforms/translation.cpp");
        text.insert(text.find("#include \"exercise.hpp\""), "#include <signal.h>\n#include <unistd.h>\n");
        std::ofstream(cls / "killer" / "02_transforms/translation.cpp") << text;
    }
    const fs::path csv = out / "class.csv";
    auto r =
        grade({cls.string(), "--seed", "11", "--exercises", "translation", "--csv", csv.string(), "--time-limit", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    for (const fs::path& t : targets) EXPECT_FALSE(fs::exists(t)) << t << " was written from inside the sandbox";
    // The writes failed quietly, the function still returned the right matrix, and the run went on
    // past the student whose function never returns.
    auto rows = parseCsv(readFile(csv));
    ASSERT_EQ(rows.size(), 5u) << readFile(csv);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"student", "translation"}));
    EXPECT_EQ(rows[1], (std::vector<std::string>{"intruder", "done"}));
    EXPECT_EQ(rows[2][0], "killer");
    EXPECT_TRUE(rows[2][1] == "error" || rows[2][1] == "crashed") << rows[2][1];  // never its own verdict
    EXPECT_EQ(rows[3], (std::vector<std::string>{"loops", "timeout"}));
    EXPECT_EQ(rows[4], (std::vector<std::string>{"perfect", "done"}));
    EXPECT_NE(r.out.find("✗ time"), std::string::npos) << r.out;
}

TEST(Grade, BadUsageIsOneLine) {
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{},
                                               {"/nonexistent-class"},
                                               {MATHSYNTH_SOURCE_DIR, "--seed", "20240914"},
                                               {MATHSYNTH_SOURCE_DIR, "--jobs", "0"},
                                               {MATHSYNTH_SOURCE_DIR, "--exercises", "nope"},
                                               {std::string(MATHSYNTH_SOURCE_DIR) + "/po"}}) {
        auto r = grade(args);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

// An output that cannot be written is refused before any student is graded.
TEST(Grade, AnUnwritableOutputFailsAtOnce) {
    auto r = grade({std::string(MATHSYNTH_SOURCE_DIR) + "/tests/exercises/perfect", "--csv", "/proc/class.csv"});
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("cannot write /proc/class.csv: "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("checked"), std::string::npos) << "no student should have been graded";
}

// No bubblewrap: a refusal in one line, never a run without the sandbox.
TEST(Grade, RefusesWithoutTheSandbox) {
    const fs::path out = ms::test::outputDir("grade-nobwrap");
    const fs::path csv = out / "class.csv";
    fs::remove(csv);
    auto r = grade({std::string(MATHSYNTH_SOURCE_DIR) + "/tests/exercises/perfect", "--csv", csv.string()},
                   {"PATH=/nonexistent"});
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("bwrap is not installed"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
