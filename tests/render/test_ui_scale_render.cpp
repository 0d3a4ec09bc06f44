// The panel at a lecture hall's 1920x1080: the automatic scale of --lecture makes its
// capitals at least 2 % of the picture's height, measured on the pixels of the first glyph the
// panel draws; and from 1x to 3x in French nothing the panel lays out runs past its right edge
// (the labels above their widgets, the titles and the status strip wrapped), the panel widens
// with the scale but leaves the scene half the width, and the caption band stays under a third.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <vector>

#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;

namespace {
constexpr glm::ivec2 kHall{1920, 1080};
constexpr float kCapPerPx = 1493.0f / 2384.0f;  // DejaVu Sans: capital height over ascender - descender

std::string bin(const std::string& demo) { return std::string(MATHSYNTH_BIN_DIR) + "/" + demo; }

// What --verbose says of the layout after the last frame.
struct Layout {
    float scale = 0;
    int panelPx = -1;
    int pastEdgePx = -1;
};

Layout renderFrench(const std::string& demo, std::vector<std::string> args, const std::string& png) {
    std::vector<std::string> argv = {bin(demo), "--backend", "egl",       "--size",    "1920x1080",    "--time", "0",
                                     "--lang",  "fr",        "--lecture", "--verbose", "--screenshot", png};
    argv.insert(argv.end(), args.begin(), args.end());
    const test::ProcessResult r = test::runProcess(argv);
    EXPECT_EQ(r.exitCode, 0) << demo << ": " << r.err;
    Layout l;
    std::smatch m;
    static const std::regex kLine(R"(UI scale ([0-9.]+), panel ([0-9]+) px, items past its right edge: ([0-9]+) px)");
    if (std::regex_search(r.err, m, kLine)) l = {std::stof(m[1]), std::stoi(m[2]), std::stoi(m[3])};
    else ADD_FAILURE() << demo << " --verbose gave no layout line: " << r.err;
    return l;
}

// The height in pixels of the first glyph the panel draws (its title's first character: the
// chapter number's digit, as tall as a capital in DejaVu Sans): the topmost row of ink on the
// panel's background, the leftmost glyph touching it, and the 8-connected ink of that glyph.
int firstGlyphHeight(const image::Image& img, int panelPx) {
    const auto* bg = img.at(2, 2);
    auto ink = [&](int x, int y, int level) {
        const auto* p = img.at(x, y);
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(bg[c])));
        return d > level;
    };
    const int w = std::min(panelPx - 16, img.width), h = img.height / 4;
    int top = -1;
    for (int y = 0; y < h && top < 0; ++y)
        for (int x = 4; x < w; ++x)
            if (ink(x, y, 90)) {
                top = y;
                break;
            }
    if (top < 0) return 0;
    // The leftmost glyph that reaches the line's top rows: the digit (a 'd' or an accent may stand a pixel higher).
    const int bottom = std::min(img.height, top + img.height / 8);
    glm::ivec2 seed{-1};
    for (int x = 4; x < w && seed.x < 0; ++x)
        for (int y = top; y < top + 4; ++y)
            if (ink(x, y, 90)) {
                seed = {x, y};
                break;
            }
    if (seed.x < 0) return 0;
    std::vector<char> seen(size_t(img.width) * size_t(img.height), 0);
    std::vector<glm::ivec2> stack{seed};
    int y0 = seed.y, y1 = seed.y;
    while (!stack.empty()) {
        const glm::ivec2 p = stack.back();
        stack.pop_back();
        if (p.x < 0 || p.x >= w || p.y < top || p.y >= bottom) continue;
        char& s = seen[size_t(p.y) * size_t(img.width) + size_t(p.x)];
        if (s || !ink(p.x, p.y, 60)) continue;
        s = 1;
        y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) stack.push_back({p.x + dx, p.y + dy});
    }
    return y1 - y0 + 1;
}
}  // namespace

// --lecture at 1080p: scale 2.25 (2 % of 1080 = 21.6 px over 16 px · 0.626 = 10.02 px at 1x),
// capitals 22.5 px; at 1x the same glyph measures 10 px (the measurement itself is checked).
TEST(UiScaleRender, LectureCapitalsTwoPercentOfTheHeight) {
    const std::string dir = test::outputDir("render/ui_scale");
    const Layout one = renderFrench("homogeneous", {"--ui-scale", "1"}, dir + "/1x.png");
    const int oneCap = firstGlyphHeight(image::readPng(dir + "/1x.png"), one.panelPx);
    EXPECT_NEAR(oneCap, 16.0f * kCapPerPx, 1.5f) << "the first glyph at scale 1 (the measurement's own check)";

    const Layout lecture = renderFrench("homogeneous", {}, dir + "/auto.png");
    EXPECT_FLOAT_EQ(lecture.scale, 2.25f);
    const int cap = firstGlyphHeight(image::readPng(dir + "/auto.png"), lecture.panelPx);
    EXPECT_GE(cap, 0.02 * kHall.y) << "capitals " << cap << " px in a " << kHall.y << "-px picture (see " << dir
                                   << "/auto.png)";
    EXPECT_NEAR(cap, 2.25f * 16.0f * kCapPerPx, 1.5f);
    EXPECT_LE(lecture.panelPx, kHall.x / 2) << "the scene keeps half the width";
    EXPECT_EQ(lecture.pastEdgePx, 0);
}

// Every chapter in French, 1x to 3x: nothing past the panel's right edge (a clipped label, a cut
// status line), the panel wider with the scale up to half the picture.
class UiScaleLayout : public ::testing::TestWithParam<const char*> {};

TEST_P(UiScaleLayout, NothingClippedFrom1xTo3x) {
    const std::string demo = GetParam();
    const std::string dir = test::outputDir("render/ui_scale/" + demo);
    int lastPanel = 0;
    for (const char* scale : {"1", "2", "3"}) {
        std::vector<std::string> args = {"--ui-scale", scale};
        if (demo == "lighting")
            args.insert(args.end(), {"--preset", "four-lights"});  // the most widgets: spots' directions
        const Layout l = renderFrench(demo, args, dir + "/" + scale + "x.png");
        EXPECT_EQ(l.pastEdgePx, 0) << demo << " at " << scale << "x: an item runs " << l.pastEdgePx
                                   << " px past the panel's edge (see " << dir << "/" << scale << "x.png)";
        EXPECT_LE(l.panelPx, kHall.x / 2) << scale << "x";
        EXPECT_GE(l.panelPx, lastPanel) << "the panel widens with the scale";
        lastPanel = l.panelPx;
    }
}

INSTANTIATE_TEST_SUITE_P(Chapters, UiScaleLayout,
                         ::testing::Values("homogeneous", "transforms", "projections", "rotations", "lighting",
                                           "shading"));

// At 3x the caption band (the rows --lecture changes in the scene) stays under a third of the height.
TEST(UiScaleRender, CaptionBandUnderAThirdAt3x) {
    const std::string dir = test::outputDir("render/ui_scale");
    const std::vector<std::string> common = {"--ui-scale", "3", "--no-ui"};
    std::vector<std::string> lecture = common;
    lecture.push_back("--lecture");
    const image::Image plain = test::renderDemo(bin("lighting"), "egl", common, dir + "/3x-plain.png", kHall);
    const image::Image shown = test::renderDemo(bin("lighting"), "egl", lecture, dir + "/3x-lecture.png", kHall);
    ASSERT_EQ(shown.height, kHall.y);
    int rows = 0;
    for (int y = 0; y < kHall.y; ++y)
        for (int x = 0; x < kHall.x; x += 2)
            if (std::memcmp(plain.at(x, y), shown.at(x, y), 3) != 0) {
                ++rows;
                break;
            }
    EXPECT_GT(rows, 0) << "no caption drawn";
    EXPECT_LE(rows, kHall.y / 3 + 4) << "the caption band covers " << rows << " of " << kHall.y << " rows";
}
