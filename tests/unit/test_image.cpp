// The golden comparator and PNG metadata: the rules the screenshot tests rely on.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "image/image.hpp"
#include "test_config.hpp"

using namespace ms::image;

namespace {
Image solid(int w, int h, std::uint8_t v) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(size_t(w) * h * 4, v);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}
}  // namespace

TEST(ImageCompare, IdenticalPasses) {
    const Image a = solid(50, 40, 100);
    const CompareResult r = compare(a, a);
    EXPECT_TRUE(r.identical);
    EXPECT_TRUE(r.pass);
    EXPECT_TRUE(std::isinf(r.psnr));
}

TEST(ImageCompare, SmallNoiseWithinToleranceUnderFourPasses) {
    Image a = solid(100, 100, 100), b = solid(100, 100, 100);
    b.at(10, 10)[0] = 104;  // exactly 4/255: not a differing pixel
    const CompareResult r = compare(a, b);
    EXPECT_FALSE(r.identical);
    EXPECT_EQ(r.differing, 0);
    EXPECT_TRUE(r.pass);
    EXPECT_EQ(r.worstDiff, 4);
}

TEST(ImageCompare, OnePixelShiftIsForgivenByTheNeighbourhood) {
    Image a = solid(100, 100, 0), b = solid(100, 100, 0);
    for (int y = 0; y < 100; ++y) {
        a.at(50, y)[0] = 255;
        b.at(51, y)[0] = 255;
    }
    const CompareResult r = compare(a, b);
    EXPECT_EQ(r.differing, 0);
    EXPECT_EQ(r.worstDiff, 255);
}

TEST(ImageCompare, MoreThanOneTenthOfAPercentFails) {
    Image a = solid(100, 100, 0), b = solid(100, 100, 0);
    for (int i = 0; i < 11; ++i) b.at(5 + 8 * i, 50)[1] = 20;  // 11 isolated faint pixels = 0.11%
    CompareResult r = compare(a, b);
    EXPECT_EQ(r.differing, 11);
    EXPECT_EQ(r.largestCluster, 1);
    EXPECT_FALSE(r.pass);
    b.at(5, 50)[1] = 0;  // 10 pixels = 0.1%: allowed
    r = compare(a, b);
    EXPECT_EQ(r.differing, 10);
    EXPECT_TRUE(r.pass) << r.summary();
    EXPECT_EQ(r.worstX, 13);
    EXPECT_EQ(r.worstY, 50);
}

TEST(ImageCompare, MeanErrorOverHalfALevelFails) {
    const Image a = solid(64, 64, 100), b = solid(64, 64, 102);  // 2/255 everywhere on rgb
    const CompareResult r = compare(a, b);
    EXPECT_EQ(r.differing, 0);
    EXPECT_DOUBLE_EQ(r.meanAbsError, 2.0);  // over R, G, B only: alpha does not dilute it
    EXPECT_FALSE(r.pass);
    EXPECT_NEAR(r.psnr, 10.0 * std::log10(255.0 * 255.0 / 4.0), 1e-6);
}

TEST(ImageCompare, WholeImageOneLevelBrighterFails) {
    const Image a = solid(64, 64, 100), b = solid(64, 64, 101);
    const CompareResult r = compare(a, b);
    EXPECT_DOUBLE_EQ(r.meanAbsError, 1.0);
    EXPECT_FALSE(r.pass) << r.summary();
}

TEST(ImageCompare, SizeMismatchFails) {
    const CompareResult r = compare(solid(10, 10, 0), solid(10, 11, 0));
    EXPECT_TRUE(r.sizeMismatch);
    EXPECT_FALSE(r.pass);
}

// Synthetic regressions of the kind a course demo is made of, painted on a
// real golden (a dark scene with labels, grids and gizmos): each must fail.
namespace {
Image golden() { return readPng(std::string(MATHSYNTH_GOLDEN_DIR) + "/01_homogeneous/seed-example.png"); }

void disc(Image& img, float cx, float cy, float diameter, std::array<std::uint8_t, 3> rgb) {
    const float r = 0.5f * diameter;
    for (int y = int(cy - r) - 1; y <= int(cy + r) + 1; ++y)
        for (int x = int(cx - r) - 1; x <= int(cx + r) + 1; ++x) {
            if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
            const float d = std::hypot(x + 0.5f - cx, y + 0.5f - cy);
            const float cover = std::clamp(r + 0.5f - d, 0.0f, 1.0f);  // anti-aliased edge, as GL draws it
            std::uint8_t* p = img.at(x, y);
            for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(p[c] + cover * (rgb[size_t(c)] - p[c])));
        }
}

void block(Image& img, int x0, int y0, int w, int h, std::array<std::uint8_t, 3> rgb) {
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x)
            for (int c = 0; c < 3; ++c) img.at(x, y)[c] = rgb[size_t(c)];
}

// A 5x9 seven-segment digit with 1-px strokes, as small as the panel's and labels' digits.
void digit(Image& img, int x0, int y0, int d, std::array<std::uint8_t, 3> rgb) {
    static const int kSegments[10] = {0x3f, 0x06, 0x5b, 0x4f, 0x66, 0x6d, 0x7d, 0x07, 0x7f, 0x6f};  // gfedcba
    const int s = kSegments[d];
    auto h = [&](int y) {
        for (int x = 1; x <= 3; ++x)
            for (int c = 0; c < 3; ++c) img.at(x0 + x, y0 + y)[c] = rgb[size_t(c)];
    };
    auto v = [&](int x, int y) {
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) img.at(x0 + x, y0 + y + k)[c] = rgb[size_t(c)];
    };
    if (s & 0x01) h(0);
    if (s & 0x02) v(4, 1);
    if (s & 0x04) v(4, 5);
    if (s & 0x08) h(8);
    if (s & 0x10) v(0, 5);
    if (s & 0x20) v(0, 1);
    if (s & 0x40) h(4);
}
}  // namespace

TEST(ImageCompareRegressions, TenPixelDiscMissingFails) {
    const Image expected = [] { Image g = golden(); disc(g, 560.0f, 60.0f, 10.0f, {235, 90, 60}); return g; }();
    const CompareResult r = compare(golden(), expected);
    EXPECT_FALSE(r.pass) << r.summary();
    EXPECT_GE(r.largestCluster, 16);
    // and the other way round: a point that appears
    EXPECT_FALSE(compare(expected, golden()).pass);
}

TEST(ImageCompareRegressions, SmallObjectMovedTwoPixelsFails) {
    Image expected = golden(), actual = golden();
    disc(expected, 300.0f, 200.0f, 10.0f, {90, 200, 255});
    disc(actual, 302.0f, 200.0f, 10.0f, {90, 200, 255});
    const CompareResult r = compare(actual, expected);
    EXPECT_FALSE(r.pass) << r.summary();
    // moved by one pixel it is an edge difference the allowance forgives
    Image oneOff = golden();
    disc(oneOff, 301.0f, 200.0f, 10.0f, {90, 200, 255});
    EXPECT_TRUE(compare(oneOff, expected).pass) << compare(oneOff, expected).summary();
}

TEST(ImageCompareRegressions, ThirtyLevelsOnAHundredPixelObjectFails) {
    Image expected = golden(), actual = golden();
    block(expected, 400, 60, 10, 10, {120, 120, 130});
    block(actual, 400, 60, 10, 10, {150, 150, 160});  // 30/255 brighter, under the large-difference limit
    const CompareResult r = compare(actual, expected);
    EXPECT_FALSE(r.pass) << r.summary();
    EXPECT_LE(r.worstAfterAllowance, 32) << "fails by its cluster, not by one strong pixel";
    EXPECT_GE(r.largestCluster, 16);
    EXPECT_LE(r.differing, 100);  // 0.04% of the image: the old 0.1% rule let it through
}

TEST(ImageCompareRegressions, TenLevelsOnAMarkerSphereFails) {
    Image expected = golden(), actual = golden();
    disc(expected, 500.0f, 250.0f, 14.0f, {200, 200, 60});
    disc(actual, 500.0f, 250.0f, 14.0f, {190, 190, 50});
    EXPECT_FALSE(compare(actual, expected).pass) << compare(actual, expected).summary();
}

TEST(ImageCompareRegressions, OneDigitErasedFails) {
    Image expected = golden(), actual = golden();
    for (int k = 0; k < 4; ++k) digit(expected, 520 + 7 * k, 320, (3 + 4 * k) % 10, {220, 220, 220});  // "3719"
    for (int k = 0; k < 4; ++k)
        if (k != 1) digit(actual, 520 + 7 * k, 320, (3 + 4 * k) % 10, {220, 220, 220});  // the "7" erased
    const CompareResult r = compare(actual, expected);
    EXPECT_FALSE(r.pass) << r.summary();
    EXPECT_LT(r.differing, 16) << "a 7 has 7 pixels of stroke: it fails by strength, not size";
    // one digit changed into another fails too: 1 -> 7 adds the top bar only
    Image one = golden(), seven = golden();
    digit(one, 520, 320, 1, {220, 220, 220});
    digit(seven, 520, 320, 7, {220, 220, 220});
    EXPECT_FALSE(compare(one, seven).pass);
}

TEST(ImageCompareRegressions, EdgeNoiseAndFaintSpecksPass) {
    // What a re-run on another backend or llvmpipe build looks like: edges off
    // by a pixel, a few isolated pixels a few levels off.
    Image expected = golden(), actual = golden();
    disc(expected, 580.0f, 120.0f, 20.0f, {240, 240, 240});
    disc(actual, 581.0f, 119.0f, 20.0f, {240, 240, 240});
    for (int i = 0; i < 12; ++i) {
        std::uint8_t* p = actual.at(20 + 45 * i, 30 + 20 * i);
        p[1] = std::uint8_t(std::min(255, p[1] + 12));
    }
    const CompareResult r = compare(actual, expected);
    EXPECT_TRUE(r.pass) << r.summary();
}

TEST(ImageCompareRegressions, MarkClustersCirclesTheFailures) {
    const Image expected = [] { Image g = golden(); disc(g, 560.0f, 60.0f, 10.0f, {235, 90, 60}); return g; }();
    const CompareResult r = compare(golden(), expected);
    ASSERT_FALSE(r.clusters.empty());
    ASSERT_TRUE(r.clusters.front().failing);
    const Image marked = markClusters(golden(), r);
    // the circle passes left of the cluster, on its centre's row
    const Cluster& c = r.clusters.front();
    int red = 0;
    for (int x = c.x0 - 12; x < c.x0; ++x) {
        const std::uint8_t* p = marked.at(x, (c.y0 + c.y1) / 2);
        red += p[0] == 255 && p[1] == 0 && p[2] == 0;
    }
    EXPECT_GT(red, 0);
}

TEST(ImageDiff, AmplifiesBySixteen) {
    Image a = solid(4, 4, 100), b = solid(4, 4, 100);
    b.at(1, 1)[2] = 103;
    const Image d = differenceImage(a, b);
    EXPECT_EQ(d.at(1, 1)[2], 48);
    EXPECT_EQ(d.at(0, 0)[2], 0);
}

TEST(Png, RoundTripWithTextChunks) {
    Image a = solid(7, 5, 0);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) a.at(x, y)[0] = std::uint8_t(30 * x + y);
    const std::string path = std::string(MATHSYNTH_TEST_OUTPUT_DIR) + "/roundtrip.png";
    std::filesystem::create_directories(MATHSYNTH_TEST_OUTPUT_DIR);
    writePng(path, a, {{"demo", "homogeneous"}, {"param.k", "2.5"}});
    const Image b = readPng(path);
    EXPECT_EQ(a.rgba, b.rgba);
    const Metadata meta = readPngText(path);
    ASSERT_EQ(meta.size(), 2u);
    EXPECT_EQ(meta[0], (std::pair<std::string, std::string>{"demo", "homogeneous"}));
    EXPECT_EQ(meta[1].second, "2.5");
}

TEST(Png, MissingFileNamesThePath) {
    try {
        readPng("/nonexistent/file.png");
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/file.png"), std::string::npos);
    }
}

TEST(PatchMedian, IgnoresAnOutlier) {
    Image a = solid(9, 9, 50);
    a.at(4, 4)[0] = 255;
    EXPECT_EQ(patchMedian(a, 4, 4, 1)[0], 50);
}
