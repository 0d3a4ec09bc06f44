// The themes on the pixels: a demo's panel rendered offscreen in each theme, every text line's
// ink measured against what it is drawn on, at least 7:1 (WCAG AAA, the relative-luminance
// formula written out here, not the framework's); and the theme recorded in the PNG like the
// language, read back by --from.
//
// How a line is found: the panel's background is its most frequent colour; a band is a run of
// rows with anything else in it, split into pieces at gaps of background at least kGap wide. In
// each piece, its own most frequent colour is what the text sits on (the panel, a button, a
// slider's frame) and its ink the pixel of the highest contrast against it: the glyphs' full
// coverage, which is the text colour itself. ImGui's default grey (TextDisabled 0.5 on 0.06,
// 4.8:1) fails it: the status line is such a piece.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;

namespace {

constexpr glm::ivec2 kSize{1280, 720};
constexpr int kGap = 8;          // px of background between two pieces of one band
constexpr int kDiffers = 8;      // a channel this far from the background is not background
constexpr double kAaa = 7.0;

double channelLinear(int v) {
    const double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double luminance(const std::uint8_t* p) {
    return 0.2126 * channelLinear(p[0]) + 0.7152 * channelLinear(p[1]) + 0.0722 * channelLinear(p[2]);
}
double contrast(const std::uint8_t* a, const std::uint8_t* b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}
std::uint32_t key(const std::uint8_t* p) { return std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]; }
bool differs(const std::uint8_t* p, const std::uint8_t* bg) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(bg[c])) > kDiffers) return true;
    return false;
}
std::string rgb(const std::uint8_t* p) {
    std::ostringstream s;
    s << "(" << int(p[0]) << ", " << int(p[1]) << ", " << int(p[2]) << ")";
    return s.str();
}

struct Piece {
    int x0, x1, y0, y1;  // inclusive
    double ratio;
    std::string ink, under;
};

// The pieces of text in the panel column [0, width) of `img`, each with its measured contrast.
std::vector<Piece> measurePanel(const image::Image& img, int width) {
    const int x0 = 2, x1 = width - 3;  // inside the column, its right edge line left out
    std::map<std::uint32_t, int> counts;
    for (int y = 0; y < img.height; ++y)
        for (int x = x0; x <= x1; ++x) ++counts[key(img.at(x, y))];
    const std::uint32_t bgKey =
        std::max_element(counts.begin(), counts.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    const std::uint8_t bg[3] = {std::uint8_t(bgKey >> 16), std::uint8_t(bgKey >> 8), std::uint8_t(bgKey)};
    // Columns that are something else from top to bottom (the scrollbar of a panel taller than
    // the window) are left out: they would join every line into one band.
    std::vector<bool> column(size_t(x1 + 1), true);
    for (int x = x0; x <= x1; ++x) {
        int n = 0;
        for (int y = 0; y < img.height; ++y) n += differs(img.at(x, y), bg);
        column[size_t(x)] = n < img.height * 6 / 10;
    }
    auto inked = [&](int x, int y) { return column[size_t(x)] && differs(img.at(x, y), bg); };
    auto rowHasInk = [&](int y) {
        for (int x = x0; x <= x1; ++x)
            if (inked(x, y)) return true;
        return false;
    };
    std::vector<Piece> pieces;
    for (int y = 0; y < img.height;) {
        if (!rowHasInk(y)) { ++y; continue; }
        int yEnd = y;
        while (yEnd + 1 < img.height && rowHasInk(yEnd + 1)) ++yEnd;
        if (yEnd - y + 1 >= 6) {  // shorter: a separator or an edge, not a line of text
            auto colHasInk = [&](int x) {
                for (int yy = y; yy <= yEnd; ++yy)
                    if (inked(x, yy)) return true;
                return false;
            };
            for (int x = x0; x <= x1;) {
                if (!colHasInk(x)) { ++x; continue; }
                int xEnd = x, gap = 0;
                for (int xx = x + 1; xx <= x1 && gap < kGap; ++xx) {
                    if (colHasInk(xx)) xEnd = xx, gap = 0;
                    else ++gap;
                }
                std::map<std::uint32_t, int> local;
                int inkedPixels = 0;
                for (int yy = y; yy <= yEnd; ++yy)
                    for (int xx = x; xx <= xEnd; ++xx) {
                        ++local[key(img.at(xx, yy))];
                        inkedPixels += inked(xx, yy);
                    }
                if (inkedPixels >= 12) {
                    const std::uint32_t uk = std::max_element(local.begin(), local.end(), [](auto& a, auto& b) {
                                                 return a.second < b.second;
                                             })->first;
                    const std::uint8_t under[3] = {std::uint8_t(uk >> 16), std::uint8_t(uk >> 8), std::uint8_t(uk)};
                    const std::uint8_t* best = img.at(x, y);
                    for (int yy = y; yy <= yEnd; ++yy)
                        for (int xx = x; xx <= xEnd; ++xx)
                            if (column[size_t(xx)] && contrast(img.at(xx, yy), under) > contrast(best, under))
                                best = img.at(xx, yy);
                    pieces.push_back({x, xEnd, y, yEnd, contrast(best, under), rgb(best), rgb(under)});
                }
                x = xEnd + 1;
            }
        }
        y = yEnd + 1;
    }
    return pieces;
}

std::map<std::string, std::string> metadataOf(const std::string& png) {
    std::map<std::string, std::string> m;
    for (const auto& [k, v] : image::readPngText(png)) m[k] = v;
    return m;
}

struct Case {
    const char* demo;
    const char* preset;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.demo << " --preset " << c.preset; }

class ThemeRender : public ::testing::TestWithParam<std::tuple<Case, const char*>> {};

TEST_P(ThemeRender, PanelTextIsAtLeast7To1OnThePixels) {
    const auto [c, themeName] = GetParam();
    const std::string dir = test::outputDir(std::string("render/theme/") + c.demo);
    const std::string png = dir + "/" + themeName + ".png";
    const image::Image img = test::renderDemo(std::string(MATHSYNTH_BIN_DIR) + "/" + c.demo, "egl",
                                              {"--preset", c.preset, "--theme", themeName, "--lang", "fr"}, png, kSize);
    ASSERT_EQ(img.width, kSize.x);
    const auto meta = metadataOf(png);
    EXPECT_EQ(meta.at("theme"), themeName);
    const int panel = std::stoi(meta.at("panel_width_px"));
    ASSERT_GT(panel, 100);
    const std::vector<Piece> pieces = measurePanel(img, panel);
    ASSERT_GE(pieces.size(), 20u) << "too few lines of text found in the panel of " << png;
    double worst = 1e9;
    for (const Piece& p : pieces) {
        worst = std::min(worst, p.ratio);
        EXPECT_GE(p.ratio, kAaa) << c.demo << " in " << themeName << ": text at x " << p.x0 << "-" << p.x1 << ", y "
                                 << p.y0 << "-" << p.y1 << ": ink " << p.ink << " on " << p.under << ", " << p.ratio
                                 << ":1 (" << png << ")";
    }
    std::printf("%s %s: %zu pieces of text, lowest contrast %.2f:1\n", c.demo, themeName, pieces.size(), worst);
}

INSTANTIATE_TEST_SUITE_P(
    Themes, ThemeRender,
    ::testing::Combine(::testing::Values(Case{"homogeneous", "seed-example"}, Case{"lighting", "default"}),
                       ::testing::Values("dark", "light", "contrast")),
    [](const auto& info) { return std::string(std::get<0>(info.param).demo) + "_" + std::get<1>(info.param); });

// The theme is in the PNG like the language; --from opens it in that theme; --theme wins over it.
TEST(ThemeRender, ScreenshotRecordsTheThemeAndFromReadsItBack) {
    const std::string dir = test::outputDir("render/theme/from");
    const std::string demo = std::string(MATHSYNTH_BIN_DIR) + "/homogeneous";
    test::renderDemo(demo, "egl", {"--theme", "contrast"}, dir + "/shot.png", {320, 180});
    EXPECT_EQ(metadataOf(dir + "/shot.png").at("theme"), "contrast");
    test::renderDemo(demo, "egl", {"--from", dir + "/shot.png"}, dir + "/again.png", {320, 180});
    EXPECT_EQ(metadataOf(dir + "/again.png").at("theme"), "contrast");
    test::renderDemo(demo, "egl", {"--from", dir + "/shot.png", "--theme", "light"}, dir + "/light.png", {320, 180});
    EXPECT_EQ(metadataOf(dir + "/light.png").at("theme"), "light");
}

}  // namespace
