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

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
    // A demo without an animation does not run the animation test (rather than skipping it,
    // which CTest would report as a skipped window test).
    if (ms::test::runProcess({gDemo, "--list-params"}).out.find("\nplay ") == std::string::npos) {
        const std::string filter = ::testing::GTEST_FLAG(filter);
        ::testing::GTEST_FLAG(filter) =
            filter + (filter.find('-') == std::string::npos ? "-" : ":") + "Window.PlayingAnimationKeepsDrawing";
    }
    return RUN_ALL_TESTS();
}
