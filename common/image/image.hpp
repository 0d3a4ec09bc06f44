// RGBA8 images: PNG files with tEXt metadata, and the golden-image comparator.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace ms::image {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // top-left origin, 4 bytes a pixel
    const std::uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
    std::uint8_t* at(int x, int y) { return &rgba[(size_t(y) * width + x) * 4]; }
};

using Metadata = std::vector<std::pair<std::string, std::string>>;

// A PNG's bytes, with one tEXt chunk per metadata entry (`path` only names it in errors).
std::vector<std::uint8_t> encodePng(const std::string& path, const Image& img, const Metadata& meta = {});
// Writes that PNG atomically (core/atomic_file: the target is whole or untouched). Throws
// RuntimeError naming the path and the cause when it cannot be written.
void writePng(const std::string& path, const Image& img, const Metadata& meta = {});
// Reads a PNG as RGBA8; throws RuntimeError naming the path when it cannot.
Image readPng(const std::string& path);
// The largest image readPng decodes: --size's limit (a small file can claim gigabytes).
constexpr int kMaxPngSide = 8192;
// What readPngText accepts: more than a screenshot's metadata (about 80 chunks, 4 kB), far
// less than memory.
constexpr std::uint32_t kMaxPngTextChunk = 64000;
constexpr std::uint64_t kMaxPngText = 1000000;
constexpr std::size_t kMaxPngTextChunks = 4096;

// readPngText's refusal of a file that has no PNG signature and header.
struct NotPng : RuntimeError {
    using RuntimeError::RuntimeError;
};
struct PngHeader {
    int width = 0, height = 0;  // as IHDR says, before any pixel is decoded
};
// The tEXt chunks of a PNG file, in file order, read chunk by chunk (the pixels are
// skipped); `header`, when given, gets the image's size from IHDR. Throws RuntimeError
// naming the file when it is not a regular file, not a PNG, or carries more text than the
// caps above.
Metadata readPngText(const std::string& path, PngHeader* header = nullptr);

// The suite's golden rule, made to see small objects (a point, a digit, an arrow).
//  1. The 3x3 edge allowance: a pixel differs when the smallest max-channel
//     difference between it and the 3x3 neighbourhood of the same place in the
//     other image exceeds `pixelTolerance`, checked both ways (so a speck in
//     either image counts) — this forgives a one-pixel shift of an edge.
//  2. Differing pixels are grouped into 8-connected clusters; a cluster of
//     `minClusterPixels` or more fails (a missing point, a moved marker).
//  3. Any pixel whose difference after the allowance exceeds `largeDifference`
//     fails, however small its cluster (an erased digit, a thin line moved).
//  4. At most `maxDifferingFraction` of all pixels may differ, and the mean
//     absolute error over R, G and B (0..255) may be at most `maxMeanError`
//     (a uniform drift of the whole image).
// docs/testing.md ("Labels", `render`) has the figures these limits were set from.
struct CompareOptions {
    int pixelTolerance = 4;
    int minClusterPixels = 16;
    int largeDifference = 32;
    double maxDifferingFraction = 0.001;
    double maxMeanError = 0.5;
};

// A connected group of differing pixels, with its bounding box.
struct Cluster {
    int pixels = 0;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive bounds
    int worst = 0;                       // largest difference after the allowance
    int worstX = 0, worstY = 0;
    bool failing = false;                // too big, or a pixel beyond largeDifference
};

struct CompareResult {
    bool sizeMismatch = false;
    bool identical = false;
    bool pass = false;
    long differing = 0;      // pixels over tolerance after the allowance
    double differingFraction = 0.0;
    double meanAbsError = 0.0;  // over R, G, B; 0..255
    double psnr = 0.0;          // dB over R, G, B; infinity when identical
    int worstX = -1, worstY = -1, worstDiff = 0;  // largest direct max-channel difference
    int worstAfterAllowance = 0;                  // largest difference that the 3x3 allowance did not forgive
    int largestCluster = 0;                       // pixels in the biggest cluster
    std::vector<Cluster> clusters;                // every cluster, largest first
    CompareOptions options;                       // the limits it was judged by
    std::vector<std::string> reasons;             // why it failed, one line each (empty when it passes)
    std::string summary() const;
};

CompareResult compare(const Image& actual, const Image& expected, const CompareOptions& opt = {});
// |actual - expected| x 16, clamped, opaque.
Image differenceImage(const Image& actual, const Image& expected, int gain = 16);
// A copy of `img` with a red circle around each failing cluster of `result`
// (and a yellow one around the others), for the failure report.
Image markClusters(const Image& img, const CompareResult& result);

// Median of each channel over a (2r+1)² patch centred at (x, y).
std::array<int, 4> patchMedian(const Image& img, int x, int y, int r = 2);

}  // namespace ms::image
