// The command-line contract, for every demo: bad input gets one line naming
// what was wrong and what is allowed, and exit status 2 (usage) or 1 (runtime).
//   cli_test --demo PATH
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "image/image.hpp"
#include "process.hpp"
#include "test_config.hpp"

using ms::test::ProcessResult;
using ms::test::runProcess;

namespace {

std::string gDemo;

ProcessResult run(std::vector<std::string> args, std::vector<std::string> env = {}) {
    args.insert(args.begin(), gDemo);
    return runProcess(args, env, 60);
}

// Exactly one line on stderr, containing every fragment.
void expectOneLineError(const ProcessResult& r, int code, std::initializer_list<const char*> fragments) {
    EXPECT_FALSE(r.timedOut);
    EXPECT_EQ(r.exitCode, code) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected one line, got:\n" << r.err;
    for (const char* f : fragments)
        EXPECT_NE(r.err.find(f), std::string::npos) << "missing '" << f << "' in: " << r.err;
}

std::string firstParam() {
    const ProcessResult r = run({"--list-params"});
    const auto line2 = r.out.substr(r.out.find('\n') + 1);
    return line2.substr(0, line2.find(' '));
}

// A folder per demo: the seven cli tests run in parallel, and one's remove() must not take
// another's freshly written file.
std::string tmpPng(const char* name) {
    return ms::test::outputDir("cli/" + std::filesystem::path(gDemo).filename().string()) + "/" + name;
}

}  // namespace

TEST(Cli, HelpListsTheContract) {
    const ProcessResult r = run({"--help"});
    EXPECT_EQ(r.exitCode, 0);
    for (const char* flag :
         {"--list-params", "--preset", "--set", "--offscreen", "--backend", "--size", "--frames", "--time",
          "--screenshot", "--no-ui", "--ui-scale", "--verbose", "--bench", "--quit-after", "--gl-debug"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST(Cli, ListParamsAndPresets) {
    const ProcessResult p = run({"--list-params"});
    EXPECT_EQ(p.exitCode, 0);
    EXPECT_NE(p.out.find("camera_yaw"), std::string::npos);
    const ProcessResult s = run({"--list-presets"});
    EXPECT_EQ(s.exitCode, 0);
    EXPECT_FALSE(s.out.empty());
}

// Every preset carries its caption: --list-presets prints it after a tab on the
// preset's line, and lecture mode shows it. A sentence of its own, not the title again.
TEST(Cli, EveryPresetHasACaption) {
    for (const char* lang : {"en", "fr"}) {
        const ProcessResult s = run({"--list-presets", "--lang", lang});
        ASSERT_EQ(s.exitCode, 0);
        std::istringstream in(s.out);
        int presets = 0;
        for (std::string line; std::getline(in, line); ++presets) {
            const auto tab = line.find('\t');
            ASSERT_NE(tab, std::string::npos) << "preset without a caption: " << line;
            const std::string head = line.substr(0, tab), caption = line.substr(tab + 1);
            EXPECT_GE(caption.size(), 30u) << line;
            EXPECT_EQ(caption.back(), '.') << "a caption is one or two sentences: " << caption;
            EXPECT_EQ(head.find(caption), std::string::npos) << "the caption repeats the title: " << line;
        }
        EXPECT_GT(presets, 0);
    }
    EXPECT_NE(run({"--list-presets", "--lang", "fr"}).out, run({"--list-presets", "--lang", "en"}).out);
}

// A vector lists its components in the order its label names them: the rotations
// demo's quaternion is w first, as the slide writes Q = w + x·i + y·j + z·k, in --list-params
// and in the error for a bad value, in both languages.
TEST(Cli, AQuaternionListsItsComponentsWFirst) {
    int quaternions = 0;
    for (const char* lang : {"en", "fr"}) {
        const ProcessResult p = run({"--list-params", "--lang", lang});
        ASSERT_EQ(p.exitCode, 0);
        std::istringstream in(p.out);
        for (std::string line; std::getline(in, line);) {
            if (line.find(" vec4 ") == std::string::npos || line.find("w x y z") == std::string::npos) continue;
            ++quaternions;
            EXPECT_NE(line.find(std::string(lang) == "fr" ? "w,x,y,z, chacun dans [-1, 1]" : "w,x,y,z each in [-1, 1]"),
                      std::string::npos)
                << line;
            EXPECT_EQ(line.find("x,y,z,w"), std::string::npos) << line;
            EXPECT_NE(line.find("Q = w + x·i + y·j + z·k"), std::string::npos) << line;
            const std::string name = line.substr(0, line.find(' '));
            expectOneLineError(run({"--offscreen", "--lang", lang, "--set", name + "=1,0"}), 2, {"w,x,y,z"});
        }
    }
    if (std::filesystem::path(gDemo).filename() == "rotations")
        EXPECT_EQ(quaternions, 2) << "rotations' quat, in English and in French";
    else if (quaternions == 0) GTEST_SKIP() << "no quaternion parameter in this demo";
}

namespace {
// A line as the columns a terminal shows: one entry a character (UTF-8 decoded here, not by the
// code under test; the course's text has no wide or combining characters).
std::vector<std::string> columnsOf(const std::string& line) {
    std::vector<std::string> cells;
    for (unsigned char c : line) {
        if ((c & 0xC0) == 0x80 && !cells.empty()) cells.back() += char(c);
        else cells.emplace_back(1, char(c));
    }
    return cells;
}
}  // namespace

// --list-params and --list-presets stay in columns after accented text ("DÉFAUT", a teacher's
// preset "étape 1"): padded by characters, not bytes.
TEST(Cli, ListColumnsAlignAfterAccentedText) {
    for (const char* lang : {"en", "fr"}) {
        const ProcessResult r = run({"--list-params", "--lang", lang});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::istringstream in(r.out);
        std::string header;
        std::getline(in, header);
        // The header's cells start after two spaces or more; every row has a space before each
        // start and something at it.
        const std::vector<std::string> h = columnsOf(header);
        std::vector<size_t> starts;
        for (size_t i = 2; i < h.size(); ++i)
            if (h[i] != " " && h[i - 1] == " " && h[i - 2] == " ") starts.push_back(i);
        ASSERT_EQ(starts.size(), 4u) << header;
        for (std::string line; std::getline(in, line);) {
            const std::vector<std::string> cells = columnsOf(line);
            for (size_t c : starts) {
                ASSERT_GT(cells.size(), c) << lang << ": a short row: " << line;
                EXPECT_TRUE(cells[c - 1] == " " && cells[c] != " ") << lang << ": column " << c << " misaligned in:\n"
                                                                    << header << "\n"
                                                                    << line;
            }
        }
    }
    // A teacher's presets with accented names: the titles start in one column.
    const std::string firstLine = run({"--list-params"}).out;
    std::istringstream params(firstLine.substr(firstLine.find('\n') + 1));
    std::string name, type, value;
    params >> name >> type >> value;
    const std::string file = tmpPng("accents.presets");
    {
        std::ofstream out(file);
        out << "[étape 1]\n" << name << "=" << value << "\n[Œuvre à voir]\n" << name << "=" << value << "\n";
    }
    const ProcessResult list = run({"--list-presets", "--presets", file, "--lang", "fr"});
    ASSERT_EQ(list.exitCode, 0) << list.err;
    std::istringstream in(list.out);
    std::set<size_t> titleColumns;
    for (std::string line; std::getline(in, line);) {
        const std::vector<std::string> cells = columnsOf(line);
        std::string teacher;
        for (const char* n : {"étape 1", "Œuvre à voir"})
            if (line.rfind(n, 0) == 0) teacher = n;
        size_t i = teacher.empty() ? line.find(' ') : columnsOf(teacher).size();
        i = std::min(i, cells.size());
        while (i < cells.size() && cells[i] == " ") ++i;
        titleColumns.insert(i);
    }
    EXPECT_EQ(titleColumns.size(), 1u) << "titles start in " << titleColumns.size() << " columns:\n" << list.out;
    std::filesystem::remove(file);
}

// The lecture hall's flags: for a window only, numbers checked like every other.
TEST(Cli, WindowPlacementFlags) {
    expectOneLineError(run({"--offscreen", "--fullscreen"}), 2, {"--fullscreen", "window"});
    expectOneLineError(run({"--backend", "egl", "--monitor", "2"}), 2, {"--monitor", "window"});
    expectOneLineError(run({"--monitor", "0"}), 2, {"--monitor", "from 1"});
    expectOneLineError(run({"--monitor", "two"}), 2, {"--monitor"});
    expectOneLineError(run({"--window-pos", "10x20"}), 2, {"--window-pos", "X,Y"});
}

TEST(Cli, UnknownFlagSuggestsTheClosest) {
    expectOneLineError(run({"--fram", "3"}), 2, {"unknown flag '--fram'", "--frames"});
}

TEST(Cli, UnknownParameterSuggestsTheClosest) {
    const std::string p = firstParam();
    expectOneLineError(run({"--set", p + "x=1"}), 2, {"unknown parameter", ("did you mean '" + p + "'").c_str()});
}

TEST(Cli, MalformedSet) { expectOneLineError(run({"--set", "novalue"}), 2, {"NAME=VALUE"}); }

TEST(Cli, OutOfRangeValue) {
    expectOneLineError(run({"--set", "camera_pitch=120"}), 2, {"camera_pitch", "out of range", "[-89, 89]"});
}

TEST(Cli, MalformedValue) { expectOneLineError(run({"--set", "camera_distance=abc"}), 2, {"not a number", "allowed"}); }

TEST(Cli, MalformedVector) {
    expectOneLineError(run({"--set", "camera_target=1,2"}), 2, {"expected 3 comma-separated numbers"});
}

TEST(Cli, UnknownPreset) {
    expectOneLineError(run({"--preset", "nope-nope"}), 2, {"unknown preset", "--list-presets"});
}

TEST(Cli, BadSize) {
    expectOneLineError(run({"--offscreen", "--size", "640by360"}), 2, {"--size", "WxH"});
    expectOneLineError(run({"--offscreen", "--size", "0x360"}), 2, {"--size"});
}

TEST(Cli, BadNumbers) {
    expectOneLineError(run({"--frames", "-1"}), 2, {"--frames"});
    expectOneLineError(run({"--time", "nan"}), 2, {"--time"});
    expectOneLineError(run({"--ui-scale", "9"}), 2, {"--ui-scale", "0.5 to 4"});
    expectOneLineError(run({"--quit-after", "0"}), 2, {"--quit-after", "0.1 to 86400"});
    expectOneLineError(run({"--orbit-drag", "500"}), 2, {"--orbit-drag", "-100 to 100"});
    expectOneLineError(run({"--orbit-drag", "nan"}), 2, {"--orbit-drag", "-100 to 100"});
}

// --quit-after closes a window; offscreen there is nothing to close.
TEST(Cli, QuitAfterNeedsAWindow) {
    expectOneLineError(run({"--offscreen", "--quit-after", "2"}), 2, {"--quit-after", "window"});
}

TEST(Cli, UnknownBackend) { expectOneLineError(run({"--backend", "vulkan"}), 2, {"window|egl|osmesa"}); }

TEST(Cli, UnwritableScreenshotPath) {
    expectOneLineError(run({"--offscreen", "--screenshot", "/nonexistent-dir/x.png"}), 2, {"does not exist"});
    expectOneLineError(run({"--offscreen", "--screenshot", tmpPng("shot.jpg")}), 2, {".png"});
}

// --report: refused before any frame when it could not be written, one line naming why.
TEST(Cli, UnwritableReportPath) {
    expectOneLineError(run({"--offscreen", "--report", "/nonexistent-dir/r.json", "--screenshot", tmpPng("r.png")}), 2,
                       {"report", "/nonexistent-dir/r.json", "does not exist"});
    expectOneLineError(run({"--offscreen", "--report", tmpPng("r.txt")}), 2, {"--report", ".json"});
    expectOneLineError(run({"--offscreen", "--report", ms::test::outputDir("cli"), "--screenshot", tmpPng("r.png")}), 2,
                       {"--report"});
    const std::string dir = ms::test::outputDir("cli") + "/report-folder.json";
    std::filesystem::create_directories(dir);
    expectOneLineError(run({"--offscreen", "--report", dir, "--screenshot", tmpPng("r.png")}), 2,
                       {"report", "it is a folder"});
}

TEST(Cli, MissingShaderFolder) {
    expectOneLineError(run({"--offscreen", "--shader-dir", "/nonexistent-shaders", "--screenshot", tmpPng("s.png")}), 2,
                       {"shader folder not found", "/nonexistent-shaders"});
    expectOneLineError(run({"--offscreen", "--screenshot", tmpPng("s.png")}, {"MATHSYNTH_SHADER_DIR=/nonexistent-env"}),
                       2, {"/nonexistent-env"});
}

// The demo's own presets are data (demos/NN_topic/presets.ini): without them the demo cannot open,
// and says so in one line naming the file (exit 1: the installation's fault, not the command line's).
TEST(Cli, MissingDemoPresetsFileIsOneLineNamingIt) {
    expectOneLineError(run({"--list-presets"}, {"MATHSYNTH_DEMO_DIR=/nonexistent-demos"}), 1,
                       {"/nonexistent-demos/", "/presets.ini", "MATHSYNTH_DEMO_DIR"});
}

TEST(Cli, BrokenDemoPresetsFileNamesFileAndLine) {
    namespace fs = std::filesystem;
    const fs::path root =
        fs::path(ms::test::outputDir("cli")) / ("broken-presets-" + fs::path(gDemo).filename().string());
    fs::remove_all(root);
    for (const char* topic :
         {"01_homogeneous", "02_transforms", "03_projections", "04_rotations", "05_lighting", "06_shading"}) {
        fs::create_directories(root / topic);
        std::ofstream(root / topic / "presets.ini") << "[first]\ntitle = A title\nno_such_parameter = 1\n";
    }
    expectOneLineError(run({"--list-presets"}, {"MATHSYNTH_DEMO_DIR=" + root.string()}), 1,
                       {"presets.ini:3", "no_such_parameter"});
}

// A copy of the shader folder for this demo (the cli tests of the demos run in parallel).
std::filesystem::path shaderCopy(const std::string& what) {
    namespace fs = std::filesystem;
    const fs::path copy =
        fs::path(ms::test::outputDir("cli")) / (what + "-shaders-" + fs::path(gDemo).filename().string());
    fs::remove_all(copy);
    fs::copy(MATHSYNTH_SHADER_DIR, copy, fs::copy_options::recursive);
    return copy;
}

TEST(Cli, BrokenShaderNamesFileAndLineInOneLineAndTheLogUnderVerbose) {
    const std::filesystem::path copy = shaderCopy("broken");
    {
        std::ofstream broken(copy / "common" / "line.frag", std::ios::app);
        broken << "this is not GLSL;\n";
    }
    const std::vector<std::string> args = {"--offscreen", "--shader-dir", copy.string(), "--screenshot",
                                           tmpPng("b.png")};
    expectOneLineError(run(args), 1, {"GLSL compile error", ((copy / "common" / "line.frag").string() + ":").c_str()});
    std::vector<std::string> verbose = args;
    verbose.push_back("--verbose");
    const ProcessResult r = run(verbose);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("error: GLSL compile error"), std::string::npos) << r.err;
    EXPECT_GT(std::count(r.err.begin(), r.err.end(), '\n'), 2) << "--verbose should print the driver's log:\n" << r.err;
}

// Regression: an empty fragment shader was reported as the vertex shader's line 1 (source
// string 0 before any #line), over three lines.
TEST(Cli, AnEmptyFragmentShaderIsNamedItself) {
    const std::filesystem::path copy = shaderCopy("empty");
    std::ofstream(copy / "common" / "line.frag", std::ios::trunc).flush();
    expectOneLineError(run({"--offscreen", "--shader-dir", copy.string(), "--screenshot", tmpPng("e.png")}), 1,
                       {"GLSL compile error", ((copy / "common" / "line.frag").string() + ":1").c_str()});
}

// Regression: a FIFO in the shader folder hung the demo forever; a folder in a file's place too.
TEST(Cli, AShaderThatIsNotARegularFileIsRefusedAtOnce) {
    namespace fs = std::filesystem;
    const fs::path copy = shaderCopy("fifo");
    const fs::path frag = copy / "common" / "line.frag";
    fs::remove(frag);
    ASSERT_EQ(::mkfifo(frag.c_str(), 0600), 0);
    const ProcessResult r =
        runProcess({gDemo, "--offscreen", "--shader-dir", copy.string(), "--screenshot", tmpPng("f.png")}, {}, 20);
    expectOneLineError(r, 1, {"shader file", frag.c_str(), "is a FIFO: allowed a regular file"});
    fs::remove(frag);
    fs::create_directory(frag);
    expectOneLineError(run({"--offscreen", "--shader-dir", copy.string(), "--screenshot", tmpPng("f.png")}), 1,
                       {frag.c_str(), "is a folder: allowed a regular file"});
}

TEST(Cli, MissingFont) {
    expectOneLineError(run({"--offscreen", "--screenshot", tmpPng("f.png")}, {"MATHSYNTH_FONT=/nonexistent/font.ttf"}),
                       1, {"UI font not found", "/nonexistent/font.ttf"});
}

// A font stb_truetype would crash on is one line naming the file, exit 1, with or without the panel.
TEST(Cli, BadFontFile) {
    namespace fs = std::filesystem;
    const std::string dir = ms::test::outputDir("cli/fonts");
    std::ofstream(dir + "/text.ttf") << "x\n";
    std::ofstream(dir + "/empty.ttf");
    {
        std::ifstream real(MATHSYNTH_FONT_FILE, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(real)), std::istreambuf_iterator<char>());
        std::ofstream(dir + "/truncated.ttf", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    for (const std::string& f : {dir + "/text.ttf", dir + "/empty.ttf", dir + "/truncated.ttf", dir})
        for (const bool noUi : {false, true}) {
            std::vector<std::string> args = {"--offscreen", "--size", "64x64", "--screenshot", tmpPng("font.png")};
            if (noUi) args.push_back("--no-ui");
            expectOneLineError(run(args, {"MATHSYNTH_FONT=" + f}), 1, {"bad UI font", f.c_str(), "allowed"});
        }
}

TEST(Cli, LenientNumbersAreRefusedQuotingTheWholeValue) {
    expectOneLineError(run({"--offscreen", "--size", " 16x16"}), 2, {"' 16x16'", "--size"});
    expectOneLineError(run({"--offscreen", "--size", "16x 16"}), 2, {"'16x 16'"});
    expectOneLineError(run({"--offscreen", "--size", "+16x16"}), 2, {"'+16x16'"});
    expectOneLineError(run({"--offscreen", "--size", "1x1"}), 2, {"'1x1'", "16 <= W, H <= 8192"});
    expectOneLineError(run({"--offscreen", "--time", "0x1p3"}), 2, {"'0x1p3'", "--time", "decimal"});
    expectOneLineError(run({"--offscreen", "--frames", "4294967297"}), 2, {"'4294967297'", "--frames"});
    expectOneLineError(run({"--offscreen", "--set", "camera_distance= 1"}), 2,
                       {"' 1'", "camera_distance", "not a number"});
    expectOneLineError(run({"--offscreen", "--set", "camera_target=1, 2,3"}), 2, {"'1, 2,3'", "camera_target"});
}

TEST(Cli, IntegerParametersNeverWrap) {
    const ProcessResult list = run({"--list-params"});
    std::istringstream in(list.out);
    std::string line, name;
    while (std::getline(in, line))
        if (line.find(" int ") != std::string::npos) {
            name = line.substr(0, line.find(' '));
            break;
        }
    if (name.empty()) GTEST_SKIP() << "no integer parameter in this demo";
    // 2^32 + 1 was cast from long to int: 1, silently in range.
    expectOneLineError(run({"--offscreen", "--set", name + "=4294967297"}), 2,
                       {"'4294967297'", name.c_str(), "out of range"});
}

TEST(Cli, ProbeIsRefusedBeforeAnyFrameOnADemoWithoutOne) {
    // A million frames: refused after rendering them, the run would outlast the 60 s timeout.
    const ProcessResult r = run({"--offscreen", "--size", "16x16", "--frames", "1000000", "--probe", "10,10",
                                 "--screenshot", tmpPng("probe.png")});
    if (r.exitCode != 2 || r.err.find("has no pixel probe") == std::string::npos)
        GTEST_SKIP() << "this demo has a probe: " << r.err;
    expectOneLineError(r, 2, {"--probe", "has no pixel probe"});
    expectOneLineError(run({"--probe", "10,10", "--frames", "1"}), 2,
                       {"--probe"});  // a window run: refused before any window
}

TEST(Cli, AParameterGivenTwiceIsAnError) {
    expectOneLineError(run({"--offscreen", "--set", "camera_yaw=10", "--set", "camera_yaw=20"}), 2,
                       {"'camera_yaw' given twice", "camera_yaw=10", "camera_yaw=20"});
}

TEST(Cli, EmptyShaderDirIsAnError) {
    expectOneLineError(run({"--offscreen", "--shader-dir", ""}), 2, {"--shader-dir"});
}

TEST(Cli, GlDebugRunsCleanOnEveryHeadlessBackend) {
    std::vector<std::string> backends = {"egl"};
    if (MATHSYNTH_HAVE_OSMESA) backends.push_back("osmesa");
    for (const auto& b : backends) {
        const ProcessResult r =
            run({"--backend", b, "--gl-debug", "--frames", "3", "--size", "160x90", "--screenshot", tmpPng("d.png")},
                {"-MATHSYNTH_GL_DEBUG"});
        EXPECT_EQ(r.exitCode, 0) << b << ": " << r.err;
    }
}

TEST(Cli, NoDisplaySuggestsOffscreen) {
    expectOneLineError(run({"--frames", "1"}, {"-DISPLAY", "-WAYLAND_DISPLAY"}), 1, {"no display", "--offscreen"});
}

TEST(Cli, BackendNotBuilt) {
#if MATHSYNTH_HAVE_OSMESA
    GTEST_SKIP() << "OSMesa is built here; the not-built message is covered where it is missing";
#else
    expectOneLineError(run({"--backend", "osmesa", "--screenshot", tmpPng("o.png")}), 2,
                       {"not built", "--backend egl"});
#endif
}

TEST(Cli, NoGl33Context) {
    // Mesa honours MESA_GL_VERSION_OVERRIDE: cap it below 3.3 and the demo must refuse cleanly.
    expectOneLineError(run({"--backend", "egl", "--screenshot", tmpPng("v.png")}, {"MESA_GL_VERSION_OVERRIDE=3.1"}), 1,
                       {"3.3"});
}

TEST(Cli, ContradictoryFlags) { expectOneLineError(run({"--offscreen", "--backend", "window"}), 2, {"contradict"}); }

TEST(Cli, OffscreenWritesThePngAndSaysSo) {
    const std::string png = tmpPng("ok.png");
    std::filesystem::remove(png);
    const ProcessResult r = run({"--offscreen", "--size", "320x180", "--screenshot", png});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + png), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(png));
}

// ./run's own lines in French too, from the project's catalogue (gettext in the
// script), chosen as the demos choose: --lang among the arguments, else the environment.
TEST(Cli, RunScriptSpeaksTheDemosLanguage) {
    const std::string script = std::string(MATHSYNTH_SOURCE_DIR) + "/run";
    const std::string locale = std::string("MATHSYNTH_LOCALE_DIR=") + MATHSYNTH_LOCALE_DIR;
    auto firstLine = [](const std::string& text) { return text.substr(0, text.find('\n')); };
    const auto fr = ms::test::runProcess({"bash", script, "no-such-demo", "--lang", "fr"}, {locale});
    EXPECT_EQ(fr.exitCode, 2) << fr.err;
    EXPECT_EQ(firstLine(fr.err), "run: démo ou commande inconnue « no-such-demo »") << fr.err;
    const auto env = ms::test::runProcess({"bash", script, "no-such-demo"}, {locale, "LANG=fr_FR.UTF-8"});
    EXPECT_EQ(firstLine(env.err), "run: démo ou commande inconnue « no-such-demo »") << env.err;
    const auto en = ms::test::runProcess({"bash", script, "no-such-demo"}, {locale});
    EXPECT_EQ(firstLine(en.err), "run: unknown demo or command 'no-such-demo'") << en.err;
    const auto enFlag =
        ms::test::runProcess({"bash", script, "no-such-demo", "--lang", "en"}, {locale, "LANG=fr_FR.UTF-8"});
    EXPECT_EQ(firstLine(enFlag.err), "run: unknown demo or command 'no-such-demo'") << enFlag.err;
}

// Language: French from a French environment (no fr_FR locale needs to exist), --lang
// overriding it, and the flags, names and machine-read values identical in both.
TEST(Cli, FrenchEnvironmentGivesFrenchHelp) {
    const ProcessResult r = run({"--help"}, {"LANG=fr_FR.UTF-8"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* fr : {"chapitre", "usage\u202F: ", "ce texte", "Code de sortie"})
        EXPECT_NE(r.out.find(fr), std::string::npos) << fr << " in:\n" << r.out;
    EXPECT_EQ(r.out.find("course chapter"), std::string::npos) << r.out;
    for (const char* flag : {"--list-params", "--preset", "--set", "--lang", "--offscreen", "--backend", "--size"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
    // LANGUAGE first, as gettext reads it; LC_ALL over LANG.
    EXPECT_NE(run({"--help"}, {"LANG=en_US.UTF-8", "LANGUAGE=fr:en"}).out.find("chapitre"), std::string::npos);
    EXPECT_NE(run({"--help"}, {"LANG=en_US.UTF-8", "LC_ALL=fr_BE.UTF-8"}).out.find("chapitre"), std::string::npos);
    EXPECT_NE(run({"--help"}, {"LANG=de_DE.UTF-8"}).out.find("course chapter"), std::string::npos);
}

TEST(Cli, LangOverridesTheEnvironment) {
    const ProcessResult en = run({"--help", "--lang", "en"}, {"LANG=fr_FR.UTF-8"});
    EXPECT_EQ(en.exitCode, 0);
    EXPECT_NE(en.out.find("course chapter"), std::string::npos) << en.out;
    const ProcessResult fr = run({"--lang=fr", "--help"}, {"LANG=C.UTF-8"});
    EXPECT_NE(fr.out.find("chapitre"), std::string::npos) << fr.out;
    // Preset and parameter names stay as they are; only their descriptions change.
    const ProcessResult pe = run({"--list-presets"}), pf = run({"--list-presets", "--lang", "fr"});
    ASSERT_EQ(pe.exitCode, 0);
    EXPECT_NE(pe.out, pf.out) << "--list-presets titles are not translated";
    auto names = [](const std::string& out) {
        std::string n;
        std::istringstream in(out);
        for (std::string line; std::getline(in, line);) n += line.substr(0, line.find(' ')) + "\n";
        return n;
    };
    EXPECT_EQ(names(pe.out), names(pf.out));
    const ProcessResult le = run({"--list-params"}), lf = run({"--list-params", "--lang", "fr"});
    EXPECT_EQ(names(le.out).substr(names(le.out).find('\n')), names(lf.out).substr(names(lf.out).find('\n')));
}

TEST(Cli, UnknownTheme) {
    expectOneLineError(run({"--theme", "blue"}), 2, {"unknown theme 'blue'", "--theme", "dark|light|contrast"});
    expectOneLineError(run({"--theme", "Dark"}), 2, {"'Dark'", "dark|light|contrast"});
    expectOneLineError(run({"--theme"}), 2, {"--theme needs a value"});
}

TEST(Cli, UnknownLanguage) {
    expectOneLineError(run({"--lang", "de"}), 2, {"unknown language 'de'", "--lang", "fr|en"});
    expectOneLineError(run({"--lang=FR", "--help"}), 2, {"'FR'", "fr|en"});
    expectOneLineError(run({"--lang"}), 2, {"--lang needs a value"});
    // Errors come in the environment's language when --lang itself is wrong.
    expectOneLineError(run({"--lang", "xx"}, {"LANG=fr_FR.UTF-8"}), 2, {"langue inconnue", "fr|en"});
}

TEST(Cli, FrenchErrorsAreOneLineToo) {
    expectOneLineError(run({"--set", "camera_distance=abc", "--lang", "fr"}), 2,
                       {"erreur", "camera_distance", "nombre"});
    expectOneLineError(run({"--fram", "3"}, {"LANG=fr_FR.UTF-8"}), 2, {"option inconnue", "--frames"});
    // A French run whose catalog cannot be found says so (never an English fallback in silence).
    expectOneLineError(run({"--help", "--lang", "fr"}, {"MATHSYNTH_LOCALE_DIR=/nonexistent"}), 1,
                       {"French catalog not found", "MATHSYNTH_LOCALE_DIR"});
}

TEST(Cli, FrenchScreenshotMetadataStaysDotDecimal) {
    const std::string png =
        ms::test::outputDir("cli") + "/" + std::filesystem::path(gDemo).filename().string() + "-fr.png";
    std::filesystem::remove(png);
    const ProcessResult r =
        run({"--offscreen", "--size", "160x90", "--time", "0.5", "--set", "camera_distance=7.25", "--screenshot", png},
            {"LANG=fr_FR.UTF-8"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::map<std::string, std::string> meta;
    for (const auto& [k, v] : ms::image::readPngText(png)) meta[k] = v;
    EXPECT_EQ(meta["language"], "fr");
    EXPECT_EQ(meta["param.camera_distance"], "7.25");
    EXPECT_EQ(meta["time"], "0.5000");
    const ProcessResult e =
        run({"--offscreen", "--size", "160x90", "--lang", "en", "--screenshot", png}, {"LANG=fr_FR.UTF-8"});
    ASSERT_EQ(e.exitCode, 0) << e.err;
    for (const auto& [k, v] : ms::image::readPngText(png))
        if (k == "language") EXPECT_EQ(v, "en");
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
    if (gDemo.empty()) {
        std::fprintf(stderr, "cli_test: --demo PATH is required\n");
        return 2;
    }
    return RUN_ALL_TESTS();
}
