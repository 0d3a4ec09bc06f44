// The golden policy's region split (tests/support/golden_regions.hpp) on made-up
// images: a 100x40 frame whose 30 left columns are the panel.
#include <gtest/gtest.h>

#include "golden_regions.hpp"

using namespace ms;

namespace {

constexpr int kPanel = 30;

image::Image frame() {
    image::Image img;
    img.width = 100;
    img.height = 40;
    img.rgba.assign(size_t(img.width * img.height) * 4, 255);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            auto* p = img.at(x, y);
            const bool text = x < kPanel - 1 && y % 4 == 1 && x % 3 != 0;  // rows of "glyphs"
            const std::uint8_t v = x == kPanel - 1 ? 110 : x < kPanel ? (text ? 230 : 15) : std::uint8_t(40 + x);
            p[0] = p[1] = p[2] = v;
        }
    return img;
}

// Paints a w x h block of grey `v` at (x, y).
void paint(image::Image& img, int x, int y, int w, int h, std::uint8_t v) {
    for (int j = y; j < y + h; ++j)
        for (int i = x; i < x + w; ++i) img.at(i, j)[0] = img.at(i, j)[1] = img.at(i, j)[2] = v;
}

const std::map<std::string, std::string> kMeta = {{"imgui", "1.90.1"}, {"panel_width_px", "30"}, {"gl_renderer", "r"}};
const std::map<std::string, std::string> kSameImgui = {{"imgui", "1.90.1"}, {"gl_renderer", "r"}};
const std::map<std::string, std::string> kOtherImgui = {{"imgui", "1.86"}, {"gl_renderer", "r"}};

}  // namespace

TEST(GoldenRegions, CropCopiesTheRectangle) {
    const image::Image img = frame();
    const image::Image c = test::crop(img, {kPanel, 5, 10, 3});
    ASSERT_EQ(c.width, 10);
    ASSERT_EQ(c.height, 3);
    EXPECT_EQ(c.at(0, 0)[0], 40 + kPanel);
    EXPECT_EQ(c.at(9, 2)[0], 40 + kPanel + 9);
}

TEST(GoldenRegions, PanelChangeFailsOnTheGoldensImguiVersion) {
    image::Image actual = frame();
    paint(actual, 2, 10, 20, 8, 200);  // a moved widget: 160 pixels, 4% of the image
    const auto v = test::compareGolden(actual, frame(), kMeta, kSameImgui);
    EXPECT_FALSE(v.pass) << v.report;
    EXPECT_NE(v.failure.find("panel differs"), std::string::npos) << v.failure;
}

TEST(GoldenRegions, PanelLayoutChangeIsReportedNotFailedOnAnotherImgui) {
    image::Image actual = frame();
    paint(actual, 2, 10, 20, 1, 230);  // text reflowed a little
    const auto v = test::compareGolden(actual, frame(), kMeta, kOtherImgui);
    EXPECT_TRUE(v.pass) << v.failure;
    EXPECT_NE(v.report.find("NOT compared strictly (ImGui 1.90.1 here, golden made with ImGui 1.86)"),
              std::string::npos)
        << v.report;
}

TEST(GoldenRegions, SceneChangeFailsWhateverTheImguiVersion) {
    image::Image actual = frame();
    paint(actual, 60, 10, 5, 5, 0);  // 25 pixels of the scene: 0.6% of the image
    for (const auto& renderer : {kSameImgui, kOtherImgui}) {
        const auto v = test::compareGolden(actual, frame(), kMeta, renderer);
        EXPECT_FALSE(v.pass) << v.report;
        EXPECT_NE(v.failure.find("3D scene differs"), std::string::npos) << v.failure;
    }
}

TEST(GoldenRegions, OnAnotherImguiThePanelBackgroundEdgeAndTextAmountStillCount) {
    image::Image bg = frame();
    for (int y = 0; y < bg.height; ++y)
        for (int x = 0; x < kPanel - 1; ++x)
            if (bg.at(x, y)[0] == 15) bg.at(x, y)[0] = bg.at(x, y)[1] = bg.at(x, y)[2] = 20;
    EXPECT_FALSE(test::compareGolden(bg, frame(), kMeta, kOtherImgui).pass);
    image::Image edge = frame();
    paint(edge, kPanel - 1, 0, 1, 40, 60);
    EXPECT_FALSE(test::compareGolden(edge, frame(), kMeta, kOtherImgui).pass);
    image::Image blank = frame();
    paint(blank, 0, 0, kPanel - 1, 40, 15);  // the panel lost its text
    const auto v = test::compareGolden(blank, frame(), kMeta, kOtherImgui);
    EXPECT_FALSE(v.pass);
    EXPECT_NE(v.failure.find("text pixels"), std::string::npos) << v.failure;
}

TEST(GoldenRegions, WithoutAPanelTheWholeImageIsTheScene) {
    image::Image actual = frame();
    paint(actual, 2, 10, 20, 8, 200);
    const auto v = test::compareGolden(actual, frame(), {{"imgui", "1.90.1"}, {"panel_width_px", "0"}}, kOtherImgui);
    EXPECT_FALSE(v.pass);
    EXPECT_NE(v.report.find("whole image (no panel)"), std::string::npos) << v.report;
}
