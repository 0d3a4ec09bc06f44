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
    if (!std::filesystem::exists("/usr/bin/xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    const std::string png = ms::test::outputDir("window") + "/" + std::filesystem::path(gDemo).filename().string() + ".png";
    std::filesystem::remove(png);
    const auto r = ms::test::runProcess({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", gDemo, "--frames", "20", "--size",
                                         "960x540", "--screenshot", png},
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

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
    return RUN_ALL_TESTS();
}
