// Under Xvfb, a demo opens a real window, draws frames with the UI, takes its
// own screenshot from the default framebuffer, and exits 0.
//   window_test --demo PATH
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "image/image.hpp"
#include "process.hpp"

namespace {
std::string gDemo;
}

TEST(Window, OpensDrawsAndScreenshotsUnderXvfb) {
    if (!std::filesystem::exists("/usr/bin/xvfb-run"))
        GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    const std::string png =
        ms::test::outputDir("window") + "/" + std::filesystem::path(gDemo).filename().string() + ".png";
    std::filesystem::remove(png);
    const auto r = ms::test::runProcess({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", gDemo, "--frames", "20",
                                         "--size", "960x540", "--screenshot", png},
                                        {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const ms::image::Image img = ms::image::readPng(png);
    ASSERT_EQ(img.width, 960);
    ASSERT_EQ(img.height, 540);
    bool found = false;
    for (const auto& [k, v] : ms::image::readPngText(png))
        if (k == "backend") {
            EXPECT_EQ(v, "window");
            found = true;
        }
    EXPECT_TRUE(found);
    // The panel (left) and the scene (right) both drew something: neither is one flat colour.
    auto varied = [&](int x0, int x1) {
        const auto* first = img.at(x0, 10);
        for (int y = 10; y < img.height - 10; y += 7)
            for (int x = x0; x < x1; x += 7)
                if (std::memcmp(img.at(x, y), first, 3) != 0) return true;
        return false;
    };
    EXPECT_TRUE(varied(0, 300)) << "the UI panel is blank";
    EXPECT_TRUE(varied(420, 960)) << "the scene is blank";
}

// The number in "DEMO: quit after S s: N frames drawn", or -1.
long framesDrawn(const std::string& out) {
    const auto at = out.find(" frames drawn");
    if (at == std::string::npos) return -1;
    auto from = out.rfind(' ', at - 1);
    return std::stol(out.substr(from + 1, at - from - 1));
}

// Idle means idle: a window left alone draws its first frames, then waits for events
// instead of redrawing a picture that did not change. Drawing all the time gives hundreds of
// frames in 3 s, even on a loaded machine; waiting gives the first few and one per event.
TEST(Window, IdleWindowWaitsInsteadOfRedrawing) {
    if (!std::filesystem::exists("/usr/bin/xvfb-run"))
        GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    const auto r = ms::test::runProcess(
        {"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", gDemo, "--quit-after", "3", "--size", "640x360"}, {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const long idle = framesDrawn(r.out);
    ASSERT_GE(idle, 1) << "no frame count in: " << r.out;
    EXPECT_LE(idle, 30) << "an idle window kept redrawing: " << r.out;
}

// An animation playing is a change every frame: the window must keep drawing. Only the demos
// with one (a `play` parameter, as in rotations) have this test; the others have nothing to play.
TEST(Window, PlayingAnimationKeepsDrawing) {
    if (!std::filesystem::exists("/usr/bin/xvfb-run"))
        GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    const auto r = ms::test::runProcess({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", gDemo, "--quit-after", "3",
                                         "--size", "640x360", "--set", "play=true"},
                                        {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_GT(framesDrawn(r.out), 30) << "the animation stopped drawing: " << r.out;
}

// In a window the panel reaches the screen through a copy of its cache kept upside down, into which
// only the bands of rows redrawn are copied each frame (ui/ui_layer.cpp). While rotations'
// interpolation plays (the `interpolate-all` preset), its numbers change every frame: the twelfth
// frame of a run from t = 0 (eleven frames redrawn in bands) is, byte for byte, the third frame of a
// run from t = 0.15 s, both at t = 11/60 s, and not the third of a run from 1/60 s later (the test
// can tell two moments apart). A band copied into the wrong rows, or not copied, leaves an earlier
// frame's numbers on screen. And the column is the right way up: its title and first lines (the
// top left 300 x 60 pixels, above the window's own chapter and language buttons) are those of the
// same moment drawn offscreen (egl), where the cache is copied straight.
TEST(Window, PlayingAnimationsPanelIsTheSameWhateverFrameItStartedFrom) {
    if (!std::filesystem::exists("/usr/bin/xvfb-run"))
        GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    const std::string dir = ms::test::outputDir("window");
    const std::string name = std::filesystem::path(gDemo).filename().string();
    auto shot = [&](const std::string& start, int frames, const std::string& tag) {
        const std::string png = dir + "/" + name + "-playing-" + tag + ".png";
        std::filesystem::remove(png);
        const auto r = ms::test::runProcess({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", gDemo, "--preset",
                                             "interpolate-all", "--set", "play=true", "--time", start, "--frames",
                                             std::to_string(frames), "--size", "960x540", "--screenshot", png},
                                            {}, 120);
        EXPECT_EQ(r.exitCode, 0) << r.err << r.out;
        return ms::image::readPng(png);
    };
    const ms::image::Image played = shot("0", 12, "from-0");
    const ms::image::Image shorter = shot("0.15", 3, "from-0.15");
    const ms::image::Image later = shot("0.16666667", 3, "later");
    ASSERT_FALSE(played.rgba.empty());
    ASSERT_EQ(played.rgba.size(), shorter.rgba.size());
    EXPECT_TRUE(played.rgba == shorter.rgba) << "the twelfth frame from t = 0 is not the third from t = 0.15 s";
    EXPECT_FALSE(played.rgba == later.rgba);

    const std::string offscreenPng = dir + "/" + name + "-playing-offscreen.png";
    const auto r = ms::test::runProcess({gDemo, "--backend", "egl", "--preset", "interpolate-all", "--set",
                                         "play=true", "--time", "0.18333333", "--size", "960x540", "--screenshot",
                                         offscreenPng},
                                        {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const ms::image::Image offscreen = ms::image::readPng(offscreenPng);
    ASSERT_EQ(offscreen.rgba.size(), played.rgba.size());
    int differ = 0;
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 300; ++x) differ += std::memcmp(played.at(x, y), offscreen.at(x, y), 3) != 0;
    EXPECT_EQ(differ, 0) << "pixels of the panel's top differ from the offscreen frame's";
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
    // A demo without an animation does not run the animation tests (rather than skipping them,
    // which CTest would report as a skipped window test).
    std::string skip;
    if (ms::test::runProcess({gDemo, "--list-params"}).out.find("\nplay ") == std::string::npos)
        skip += ":Window.PlayingAnimationKeepsDrawing";
    if (ms::test::runProcess({gDemo, "--list-presets"}).out.find("interpolate-all ") == std::string::npos)
        skip += ":Window.PlayingAnimationsPanelIsTheSameWhateverFrameItStartedFrom";
    if (!skip.empty()) {
        const std::string filter = ::testing::GTEST_FLAG(filter);
        ::testing::GTEST_FLAG(filter) = filter + (filter.find('-') == std::string::npos ? "-" : ":") + skip.substr(1);
    }
    return RUN_ALL_TESTS();
}
