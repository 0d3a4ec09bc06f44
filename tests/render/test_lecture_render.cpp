// Lecture mode offscreen (--lecture): the step's title and caption drawn large in a band at the
// bottom of the scene, over a translucent black box. The box's alpha (200/255) gives the
// band's colour in closed form: what was under it times (1 - 200/255); the rest of the picture
// is untouched, and the band holds light text (title, caption) and the step number.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;

namespace {
const std::string kDemo = std::string(MATHSYNTH_BIN_DIR) + "/homogeneous";
constexpr glm::ivec2 kSize{1280, 720};
// The band's layout at UI scale 1 (app.cpp, drawLecture): the caption font is 34 px, the
// margin half of it, the inner padding 0.45 of it.
constexpr float kFont = 34.0f, kMargin = 0.5f * kFont, kPad = 0.45f * kFont;

long lightPixels(const image::Image& img, int x0, int y0, int x1, int y1, int level) {
    long n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const auto* p = img.at(x, y);
            if (p[0] > level && p[1] > level && p[2] > level) ++n;
        }
    return n;
}
}  // namespace

TEST(LectureRender, CaptionBandOverTheScene) {
    const std::string dir = test::outputDir("render/lecture");
    const std::vector<std::string> common = {"--preset", "sum", "--no-ui", "--ui-scale",
                                             "1"};  // the band's layout at scale 1, not --lecture's automatic one
    const image::Image plain = test::renderDemo(kDemo, "egl", common, dir + "/plain.png", kSize);
    std::vector<std::string> lecture = common;
    lecture.push_back("--lecture");
    const image::Image shown = test::renderDemo(kDemo, "egl", lecture, dir + "/lecture.png", kSize);
    ASSERT_EQ(shown.width, kSize.x);

    // Above the band (its top is below the middle of the frame): not a pixel changed.
    long changed = 0;
    for (int y = 0; y < kSize.y / 2; ++y)
        for (int x = 0; x < kSize.x; ++x)
            if (std::memcmp(plain.at(x, y), shown.at(x, y), 3) != 0) ++changed;
    EXPECT_EQ(changed, 0) << "lecture mode changed the scene above its band";

    // In the band's left padding (no text there): the scene darkened by the box, alpha 200/255.
    const int x = int(kMargin + 0.5f * kPad);
    for (int y = kSize.y - int(kMargin) - 40; y < kSize.y - int(kMargin) - 8; y += 8) {
        for (int c = 0; c < 3; ++c) {
            const double expected = plain.at(x, y)[c] * (1.0 - 200.0 / 255.0);
            EXPECT_NEAR(shown.at(x, y)[c], expected, 2.0) << "pixel (" << x << ", " << y << ") channel " << c;
        }
    }
    // The title and caption: light text in the band, where the plain render has little.
    const int bandTop = kSize.y / 2;
    const long textShown =
        lightPixels(shown, int(kMargin + kPad), bandTop, kSize.x - int(kMargin + kPad), kSize.y, 200);
    const long textPlain =
        lightPixels(plain, int(kMargin + kPad), bandTop, kSize.x - int(kMargin + kPad), kSize.y, 200);
    EXPECT_GT(textShown, textPlain + 1500) << "no caption text in the band";
    // The step number ("7 / 10", grey) at the band's right end, on the title's line.
    const long number =
        lightPixels(shown, kSize.x - int(kMargin + kPad) - 110, bandTop, kSize.x - int(kMargin + kPad), kSize.y, 150);
    EXPECT_GT(number, 60) << "no step number at the right of the title";
}

// Without --lecture, nothing of it: the goldens' renders stay as they were.
TEST(LectureRender, OffByDefault) {
    const std::string dir = test::outputDir("render/lecture");
    const image::Image a = test::renderDemo(kDemo, "egl", {"--preset", "sum", "--no-ui"}, dir + "/a.png", kSize);
    const image::Image b =
        test::renderDemo(kDemo, "egl", {"--preset", "sum", "--no-ui", "--lecture"}, dir + "/b.png", kSize);
    EXPECT_NE(a.rgba, b.rgba);
}
