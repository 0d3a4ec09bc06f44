// RGBA8 images: PNG files with tEXt metadata, and the golden-image comparator.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ms::image {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // top-left origin, 4 bytes a pixel
    const std::uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
    std::uint8_t* at(int x, int y) { return &rgba[(size_t(y) * width + x) * 4]; }
};

using Metadata = std::vector<std::pair<std::string, std::string>>;

// Writes a PNG with one tEXt chunk per metadata entry. Throws RuntimeError
// naming the path when it cannot be written.
void writePng(const std::string& path, const Image& img, const Metadata& meta = {});
// Reads a PNG as RGBA8; throws RuntimeError naming the path when it cannot.
Image readPng(const std::string& path);
// The tEXt chunks of a PNG file, in file order.
Metadata readPngText(const std::string& path);

// The suite's golden rule (issue 2): a pixel differs when the smallest
// max-channel difference between it and the 3x3 neighbourhood of the same
// place in the other image exceeds `pixelTolerance` (checked both ways); the images match when
// at most `maxDifferingFraction` of pixels differ and the mean absolute error
// (over all channels, in 0..255) is at most `maxMeanError`.
struct CompareOptions {
    int pixelTolerance = 4;
    double maxDifferingFraction = 0.001;
    double maxMeanError = 1.0;
};

struct CompareResult {
    bool sizeMismatch = false;
    bool identical = false;
    bool pass = false;
    long differing = 0;      // pixels over tolerance
    double differingFraction = 0.0;
    double meanAbsError = 0.0;  // 0..255
    double psnr = 0.0;          // dB; infinity when identical
    int worstX = -1, worstY = -1, worstDiff = 0;  // largest max-channel difference
    std::string summary() const;
};

CompareResult compare(const Image& actual, const Image& expected, const CompareOptions& opt = {});
// |actual - expected| x 16, clamped, opaque.
Image differenceImage(const Image& actual, const Image& expected, int gain = 16);

// Median of each channel over a (2r+1)² patch centred at (x, y).
std::array<int, 4> patchMedian(const Image& img, int x, int y, int r = 2);

}  // namespace ms::image
