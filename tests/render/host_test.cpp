// The host (build/bin/mathsynth --chapter ID): the six chapters in one process and one GL
// context, offscreen (egl). Its tour (--tour) switches through them as a lecture would and
// prints, per switch, the time it took, whether the context is the one it started with, and
// the GL objects and memory the process holds. Each picture after a switch must be the
// standalone program's picture of the same state; a chapter that cannot open leaves the
// current one on screen and the program running.
//   host_test [--host build/bin/mathsynth] [--bin-dir build/bin]
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "golden_regions.hpp"
#include "image/image.hpp"
#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

namespace fs = std::filesystem;
using namespace ms;

namespace {
std::string gHost, gBinDir;
const std::vector<std::string> kChapters = {"homogeneous", "transforms", "projections",
                                            "rotations",   "lighting",   "shading"};

struct TourStep {
    std::string id;
    bool opened = false;
    double ms = 0.0;
    bool contextKept = false;
    int glObjects = -1;
    long rssKb = -1;
};

// The tour's lines: "tour N: ID opened in X ms; context kept; GL objects N (...); RSS N kB".
std::vector<TourStep> parseTour(const std::string& out) {
    std::vector<TourStep> steps;
    const std::regex line(
        R"(tour (\d+): (\w+) (opened|NOT opened) in ([0-9.]+) ms; )"
        R"(context (kept|NEW); GL objects (-?\d+) .*; RSS (-?\d+) kB)");
    std::istringstream in(out);
    std::string l;
    while (std::getline(in, l)) {
        std::smatch m;
        if (!std::regex_search(l, m, line)) continue;
        steps.push_back({m[2], m[3] == "opened", std::stod(m[4]), m[5] == "kept", std::stoi(m[6]), std::stol(m[7])});
    }
    return steps;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
}

// A config folder of its own: no teacher's presets file of this machine changes a picture.
std::vector<std::string> env(const std::string& dir) {
    fs::create_directories(dir + "/config");
    return {"XDG_CONFIG_HOME=" + dir + "/config", "LANGUAGE=en"};
}

// The standalone program's picture of `id` (with `args`), as the goldens take it.
image::Image standalone(const std::string& dir, const std::string& id, const std::vector<std::string>& args = {}) {
    const std::string png = dir + "/standalone-" + id + (args.empty() ? "" : "-" + args.back()) + ".png";
    std::vector<std::string> argv = {gBinDir + "/" + id, "--offscreen", "--size", "640x360", "--screenshot", png};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = test::runProcess(argv, env(dir), 120);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return image::readPng(png);
}

// Byte-identical, or within the render tests' tolerance (said which).
void expectSamePicture(const std::string& dir, const std::string& what, const image::Image& hosted,
                       const image::Image& expected) {
    ASSERT_GT(hosted.width, 0) << what;
    const image::CompareResult r = image::compare(hosted, expected);
    if (!r.pass) test::writeFailureReport(dir, what, hosted, expected, r);
    EXPECT_TRUE(r.pass) << what << ": the hosted picture differs from the standalone one (" << r.differing
                        << " pixels over tolerance, mean error " << r.meanAbsError << "); report in " << dir;
    std::printf("  %-34s %s\n", what.c_str(),
                r.identical ? "byte-identical"
                : r.pass    ? "within tolerance"
                            : "DIFFERENT");
}

// After a failure the error's banner (App::showError: white on dark red, over the top of the
// scene, in offscreen pictures too) is shown; below it the picture is the chapter's as it was.
void expectSameBelowTheBanner(const std::string& dir, const std::string& what, const image::Image& hosted,
                              const image::Image& expected) {
    ASSERT_GT(hosted.width, 0) << what;
    ASSERT_EQ(hosted.width, expected.width);
    ASSERT_EQ(hosted.height, expected.height);
    auto bannerRed = [](const std::uint8_t* p) { return p[0] > 110 && p[1] < 40 && p[2] < 40; };
    int lastRow = -1;
    long red = 0;
    for (int y = 0; y < hosted.height; ++y)
        for (int x = 0; x < hosted.width; ++x)
            if (bannerRed(hosted.at(x, y)) && !bannerRed(expected.at(x, y))) ++red, lastRow = y;
    EXPECT_GT(red, long(hosted.width) * hosted.height / 40) << what << ": no error banner in the picture";
    ASSERT_LT(lastRow, hosted.height * 2 / 3) << what << ": the banner covers most of the picture";
    auto below = [&](const image::Image& im) {
        image::Image out;
        out.width = im.width;
        out.height = im.height - (lastRow + 4);
        out.rgba.assign(im.rgba.begin() + std::ptrdiff_t(size_t(lastRow + 4) * size_t(im.width) * 4), im.rgba.end());
        return out;
    };
    expectSamePicture(dir, what + " (below the banner)", below(hosted), below(expected));
}

// A copy of the shaders in the test's own folder (dir/shaders, made afresh) where transforms'
// fragment shader does not compile: the chapter that cannot open.
fs::path brokenTransformsShaders(const std::string& dir) {
    const fs::path shaders = fs::path(dir) / "shaders";
    fs::remove_all(shaders);
    fs::copy(fs::path(MATHSYNTH_SHADER_DIR), shaders, fs::copy_options::recursive);
    std::ofstream broken(shaders / "02_transforms" / "transforms.frag", std::ios::app);
    broken << "\nthis is not GLSL;\n";
    return shaders;
}

}  // namespace

// Three rounds through the six chapters in one process: every picture after a switch is the
// standalone program's, every switch keeps the context and finishes well within 2 s (the
// measured times are printed: on llvmpipe they are tens of milliseconds).
TEST(Host, EveryChapterAfterASwitchIsItsStandalonePicture) {
    const std::string dir = test::outputDir("host/tour");
    std::vector<std::string> tour;
    for (int round = 0; round < 3; ++round)
        for (size_t i = 1; i <= kChapters.size(); ++i) tour.push_back(kChapters[i % kChapters.size()]);
    const auto r = test::runProcess({gHost, "--chapter", "homogeneous", "--offscreen", "--size", "640x360", "--tour",
                                     join(tour), "--tour-dir", dir},
                                    env(dir), 300);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<TourStep> steps = parseTour(r.out);
    ASSERT_EQ(steps.size(), tour.size()) << r.out;
    std::map<std::string, image::Image> expected;
    for (const auto& id : kChapters) expected[id] = standalone(dir, id);
    std::vector<double> times;
    for (size_t k = 0; k < steps.size(); ++k) {
        EXPECT_EQ(steps[k].id, tour[k]);
        EXPECT_TRUE(steps[k].opened) << tour[k];
        EXPECT_TRUE(steps[k].contextKept) << "switch " << k + 1 << " to " << tour[k] << ": not the same GL context";
        EXPECT_LT(steps[k].ms, 2000.0) << "switch " << k + 1 << " to " << tour[k] << " took " << steps[k].ms << " ms";
        times.push_back(steps[k].ms);
        char name[16];
        std::snprintf(name, sizeof name, "%02zu-", k + 1);
        expectSamePicture(dir, name + tour[k], image::readPng(dir + "/" + name + tour[k] + ".png"), expected[tour[k]]);
    }
    expectSamePicture(dir, "00-homogeneous", image::readPng(dir + "/00-homogeneous.png"), expected["homogeneous"]);
    std::sort(times.begin(), times.end());
    std::printf("switch times (ms, egl/llvmpipe, 640x360): first visits include compiling the chapter's shaders\n");
    for (size_t k = 0; k < steps.size(); ++k)
        std::printf("  %2zu %-12s %7.1f ms\n", k + 1, steps[k].id.c_str(), steps[k].ms);
    std::printf("median %.1f ms, slowest %.1f ms\n", times[times.size() / 2], times.back());
}

// Each chapter comes back as it was left: a preset chosen in transforms is still there after
// two other chapters, and its picture is that preset's golden (and the standalone program's).
TEST(Host, AChapterComesBackWithItsPreset) {
    const std::string dir = test::outputDir("host/memory");
    const std::string preset = "rotate-then-translate";
    const auto r = test::runProcess({gHost, "--chapter", "homogeneous", "--offscreen", "--size", "640x360", "--tour",
                                     "transforms@" + preset + ",lighting,homogeneous,transforms", "--tour-dir", dir},
                                    env(dir), 300);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(parseTour(r.out).size(), 4u) << r.out;
    const image::Image back = image::readPng(dir + "/04-transforms.png");
    expectSamePicture(dir, "transforms back at " + preset, back, standalone(dir, "transforms", {"--preset", preset}));
    std::map<std::string, std::string> meta;
    for (const auto& [k, v] : image::readPngText(dir + "/04-transforms.png")) meta[k] = v;
    EXPECT_EQ(meta["preset"], preset) << "the screenshot's metadata does not name the preset it came back to";
    const std::string golden = std::string(MATHSYNTH_GOLDEN_DIR) + "/02_transforms";
    const test::GoldenVerdict v = test::compareGolden(back, image::readPng(golden + "/" + preset + ".png"), meta,
                                                      test::readRendererFile(golden + "/RENDERER.txt"));
    std::printf("%s\n", v.report.c_str());
    EXPECT_TRUE(v.pass) << v.failure;
    // And a chapter never visited opens in its default state, whatever the others did.
    expectSamePicture(dir, "lighting, first visit", image::readPng(dir + "/02-lighting.png"),
                      standalone(dir, "lighting"));
}

// 50 switches: the GL objects the process holds are the same each time it is back on the same
// chapter (the old demo's meshes, textures and framebuffers are freed; the shader cache is
// filled in the first round and no more), and its memory does not grow with the switches.
TEST(Host, FiftySwitchesLeakNoGlObjectsNorMemory) {
    const std::string dir = test::outputDir("host/leak");
    std::vector<std::string> tour;
    for (int k = 1; k <= 50; ++k) tour.push_back(kChapters[size_t(k) % kChapters.size()]);
    const auto r = test::runProcess(
        {gHost, "--chapter", "homogeneous", "--offscreen", "--size", "640x360", "--tour", join(tour)}, env(dir), 300);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<TourStep> steps = parseTour(r.out);
    ASSERT_EQ(steps.size(), 50u) << r.out;
    // From the second round on (the cache is full), step k and step k + 6 show the same chapter.
    for (size_t k = 6; k + 6 < steps.size(); ++k)
        EXPECT_EQ(steps[k + 6].glObjects, steps[k].glObjects)
            << "GL objects on " << steps[k].id << " grew from " << steps[k].glObjects << " (switch " << k + 1 << ") to "
            << steps[k + 6].glObjects << " (switch " << k + 7 << ")";
    const long growthKb = steps.back().rssKb - steps[11].rssKb;
    std::printf(
        "GL objects on %s: %d at switch 12, %d at switch 48; RSS %ld kB at switch 12, %ld kB at switch 50 (%+ld kB)\n",
        steps[11].id.c_str(), steps[11].glObjects, steps[47].glObjects, steps[11].rssKb, steps.back().rssKb, growthKb);
#if defined(__SANITIZE_ADDRESS__)
    // Under ASan (./run sanitize) freed memory waits in its quarantine (256 MB), so RSS measures
    // nothing there; LeakSanitizer checks the process's leaks when it exits instead.
    (void)growthKb;
#else
    EXPECT_LT(growthKb, 16 * 1024) << "the process grew by " << growthKb << " kB over 38 switches";
#endif
    for (const TourStep& s : steps) EXPECT_TRUE(s.contextKept && s.opened) << s.id;
}

// A chapter whose shader does not compile: one line naming the file and line, the current
// chapter stays on screen as it was, the program goes on to the next chapter and exits 0.
TEST(Host, AChapterThatFailsLeavesTheCurrentOneRunning) {
    const std::string dir = test::outputDir("host/failing");
    const fs::path shaders = brokenTransformsShaders(dir);
    const auto r =
        test::runProcess({gHost, "--chapter", "homogeneous", "--offscreen", "--size", "640x360", "--shader-dir",
                          shaders.string(), "--tour", "transforms,projections", "--tour-dir", dir},
                         env(dir), 300);
    ASSERT_EQ(r.exitCode, 0) << "a failing chapter ended the program: " << r.err;
    const std::vector<TourStep> steps = parseTour(r.out);
    ASSERT_EQ(steps.size(), 2u) << r.out;
    EXPECT_FALSE(steps[0].opened);
    EXPECT_EQ(steps[0].id, "homogeneous") << "not back on the chapter that was shown";
    EXPECT_TRUE(steps[1].opened) << "the next chapter did not open after the failure";
    EXPECT_NE(r.err.find("cannot open chapter transforms: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("transforms.frag:"), std::string::npos)
        << "the error does not name the shader file: " << r.err;
    EXPECT_NE(r.err.find("staying on homogeneous"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    expectSameBelowTheBanner(dir, "homogeneous after the failure", image::readPng(dir + "/01-homogeneous.png"),
                      image::readPng(dir + "/00-homogeneous.png"));
}

// A standalone program's switch opens the host on its own chapter, then (--then) the next one:
// when the next one cannot open, the one that was shown is still there and the program runs on.
TEST(Host, ThenFallsBackOnTheChapterThatWasShown) {
    const std::string dir = test::outputDir("host/then");
    const fs::path shaders = brokenTransformsShaders(dir);
    const std::string fine = dir + "/fine.png", failed = dir + "/failed.png";
    const auto ok = test::runProcess({gHost, "--chapter", "rotations", "--then", "shading", "--offscreen", "--size",
                                      "640x360", "--screenshot", fine},
                                     env(dir), 120);
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    expectSamePicture(dir, "--then shading", image::readPng(fine), standalone(dir, "shading"));
    const auto r = test::runProcess({gHost, "--chapter", "rotations", "--then", "transforms", "--offscreen", "--size",
                                     "640x360", "--shader-dir", shaders.string(), "--screenshot", failed},
                                    env(dir), 120);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("cannot open chapter transforms: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("transforms.frag:"), std::string::npos) << r.err;
    expectSameBelowTheBanner(dir, "--then transforms (broken): rotations", image::readPng(failed),
                             standalone(dir, "rotations"));
}

// The host's own flags: one line naming what is wrong and what is allowed, exit 2.
TEST(Host, BadHostFlags) {
    const std::string dir = test::outputDir("host/flags");
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--chapter", "nope", "--offscreen"},
         "unknown chapter 'nope' for --chapter: allowed homogeneous|transforms|projections|rotations|lighting|shading"},
        {{"--chapter", "lighting", "--offscreen", "--tour", "shading,nope@x"}, "unknown chapter 'nope@x' in --tour"},
        {{"--chapter", "lighting", "--backend", "window", "--tour", "shading"}, "--tour switches chapters offscreen"},
        {{"--chapter", "lighting", "--offscreen", "--tour-dir", dir}, "--tour-dir needs --tour"},
        {{"--chapter", "lighting", "--offscreen", "--tour", "shading@no-such-preset"}, "no-such-preset"},
        {{"--chapter"}, "--chapter needs a value"},
        {{"--chapter", "lighting", "--then", "nope"}, "unknown chapter 'nope' for --then"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> argv = {gHost};
        argv.insert(argv.end(), c.args.begin(), c.args.end());
        const auto r = test::runProcess(argv, env(dir), 120);
        EXPECT_EQ(r.exitCode, 2) << join(c.args) << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << join(c.args) << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << join(c.args) << ": " << r.err;
    }
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::string(argv[i]) == "--host") gHost = argv[++i];
        else if (std::string(argv[i]) == "--bin-dir") gBinDir = argv[++i];
    }
    // By default the build tree's programs (gtest_discover_tests lists the tests without the flags).
    if (gBinDir.empty()) gBinDir = MATHSYNTH_BIN_DIR;
    if (gHost.empty()) gHost = gBinDir + "/mathsynth";
    return RUN_ALL_TESTS();
}
