// The golden comparator and PNG metadata: the rules the screenshot tests rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "image/image.hpp"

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
    for (int i = 0; i < 11; ++i) b.at(5 + 8 * i, 50)[1] = 200;  // 11 isolated pixels = 0.11%
    CompareResult r = compare(a, b);
    EXPECT_EQ(r.differing, 11);
    EXPECT_FALSE(r.pass);
    b.at(5, 50)[1] = 0;  // 10 pixels = 0.1%: allowed
    r = compare(a, b);
    EXPECT_EQ(r.differing, 10);
    EXPECT_TRUE(r.pass);
    EXPECT_EQ(r.worstX, 13);
    EXPECT_EQ(r.worstY, 50);
}

TEST(ImageCompare, MeanErrorOverOneFails) {
    const Image a = solid(64, 64, 100), b = solid(64, 64, 102);  // 2/255 everywhere on rgb: mean 1.5
    const CompareResult r = compare(a, b);
    EXPECT_EQ(r.differing, 0);
    EXPECT_GT(r.meanAbsError, 1.0);
    EXPECT_FALSE(r.pass);
    EXPECT_NEAR(r.psnr, 10.0 * std::log10(255.0 * 255.0 / 3.0), 1e-6);
}

TEST(ImageCompare, SizeMismatchFails) {
    const CompareResult r = compare(solid(10, 10, 0), solid(10, 11, 0));
    EXPECT_TRUE(r.sizeMismatch);
    EXPECT_FALSE(r.pass);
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
