// The command-line contract, for every demo: bad input gets one line naming
// what was wrong and what is allowed, and exit status 2 (usage) or 1 (runtime).
//   cli_test --demo PATH
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "process.hpp"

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
    for (const char* f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "missing '" << f << "' in: " << r.err;
}

std::string firstParam() {
    const ProcessResult r = run({"--list-params"});
    const auto line2 = r.out.substr(r.out.find('\n') + 1);
    return line2.substr(0, line2.find(' '));
}

std::string tmpPng(const char* name) { return ms::test::outputDir("cli") + "/" + name; }

}  // namespace

TEST(Cli, HelpListsTheContract) {
    const ProcessResult r = run({"--help"});
    EXPECT_EQ(r.exitCode, 0);
    for (const char* flag : {"--list-params", "--preset", "--set", "--offscreen", "--backend", "--size", "--frames", "--time",
                             "--screenshot", "--no-ui", "--ui-scale", "--verbose", "--bench", "--gl-debug"})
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

TEST(Cli, UnknownFlagSuggestsTheClosest) { expectOneLineError(run({"--fram", "3"}), 2, {"unknown flag '--fram'", "--frames"}); }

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

TEST(Cli, UnknownPreset) { expectOneLineError(run({"--preset", "nope-nope"}), 2, {"unknown preset", "--list-presets"}); }

TEST(Cli, BadSize) {
    expectOneLineError(run({"--offscreen", "--size", "640by360"}), 2, {"--size", "WxH"});
    expectOneLineError(run({"--offscreen", "--size", "0x360"}), 2, {"--size"});
}

TEST(Cli, BadNumbers) {
    expectOneLineError(run({"--frames", "-1"}), 2, {"--frames"});
    expectOneLineError(run({"--time", "nan"}), 2, {"--time"});
    expectOneLineError(run({"--ui-scale", "9"}), 2, {"--ui-scale", "0.5 to 4"});
}

TEST(Cli, UnknownBackend) { expectOneLineError(run({"--backend", "vulkan"}), 2, {"window|egl|osmesa"}); }

TEST(Cli, UnwritableScreenshotPath) {
    expectOneLineError(run({"--offscreen", "--screenshot", "/nonexistent-dir/x.png"}), 2, {"does not exist"});
    expectOneLineError(run({"--offscreen", "--screenshot", tmpPng("shot.jpg")}), 2, {".png"});
}

TEST(Cli, MissingShaderFolder) {
    expectOneLineError(run({"--offscreen", "--shader-dir", "/nonexistent-shaders", "--screenshot", tmpPng("s.png")}), 2,
                       {"shader folder not found", "/nonexistent-shaders"});
    expectOneLineError(run({"--offscreen", "--screenshot", tmpPng("s.png")}, {"MATHSYNTH_SHADER_DIR=/nonexistent-env"}), 2,
                       {"/nonexistent-env"});
}

TEST(Cli, BrokenShaderNamesFileAndLineAndPrintsTheLog) {
    namespace fs = std::filesystem;
    // One copy per demo: the cli tests of the demos run in parallel.
    const fs::path copy = fs::path(ms::test::outputDir("cli")) / ("broken-shaders-" + fs::path(gDemo).filename().string());
    fs::remove_all(copy);
    fs::copy(MATHSYNTH_SHADER_DIR, copy, fs::copy_options::recursive);
    {
        std::ofstream broken(copy / "common" / "line.frag", std::ios::app);
        broken << "this is not GLSL;\n";
    }
    const ProcessResult r = run({"--offscreen", "--shader-dir", copy.string(), "--screenshot", tmpPng("b.png")});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    const std::string first = r.err.substr(0, r.err.find('\n'));
    EXPECT_NE(first.find("GLSL compile error"), std::string::npos) << first;
    EXPECT_NE(first.find((copy / "common" / "line.frag").string() + ":"), std::string::npos) << first;
    EXPECT_GT(r.err.size(), first.size() + 1) << "the GLSL log should follow the first line";
}

TEST(Cli, MissingFont) {
    expectOneLineError(run({"--offscreen", "--screenshot", tmpPng("f.png")}, {"MATHSYNTH_FONT=/nonexistent/font.ttf"}), 1,
                       {"UI font not found", "/nonexistent/font.ttf"});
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
    expectOneLineError(run({"--offscreen", "--set", "camera_distance= 1"}), 2, {"' 1'", "camera_distance", "not a number"});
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
    expectOneLineError(run({"--offscreen", "--set", name + "=4294967297"}), 2, {"'4294967297'", name.c_str(), "out of range"});
}

TEST(Cli, ProbeIsRefusedBeforeAnyFrameOnADemoWithoutOne) {
    // A million frames: refused after rendering them, the run would outlast the 60 s timeout.
    const ProcessResult r = run({"--offscreen", "--size", "16x16", "--frames", "1000000", "--probe", "10,10", "--screenshot",
                                 tmpPng("probe.png")});
    if (r.exitCode != 2 || r.err.find("has no pixel probe") == std::string::npos)
        GTEST_SKIP() << "this demo has a probe: " << r.err;
    expectOneLineError(r, 2, {"--probe", "has no pixel probe"});
    expectOneLineError(run({"--probe", "10,10", "--frames", "1"}), 2, {"--probe"});  // a window run: refused before any window
}

TEST(Cli, AParameterGivenTwiceIsAnError) {
    expectOneLineError(run({"--offscreen", "--set", "camera_yaw=10", "--set", "camera_yaw=20"}), 2,
                       {"'camera_yaw' given twice", "camera_yaw=10", "camera_yaw=20"});
}

TEST(Cli, EmptyShaderDirIsAnError) { expectOneLineError(run({"--offscreen", "--shader-dir", ""}), 2, {"--shader-dir"}); }

TEST(Cli, GlDebugRunsCleanOnEveryHeadlessBackend) {
    std::vector<std::string> backends = {"egl"};
    if (MATHSYNTH_HAVE_OSMESA) backends.push_back("osmesa");
    for (const auto& b : backends) {
        const ProcessResult r = run({"--backend", b, "--gl-debug", "--frames", "3", "--size", "160x90", "--screenshot", tmpPng("d.png")},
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
    expectOneLineError(run({"--backend", "osmesa", "--screenshot", tmpPng("o.png")}), 2, {"not built", "--backend egl"});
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
