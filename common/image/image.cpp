#include "image/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"

namespace ms::image {

namespace {

std::uint32_t crc32(const std::uint8_t* data, size_t n, std::uint32_t crc = 0xffffffffu) {
    for (size_t i = 0; i < n; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc;
}

void putBe32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(v >> s));
}

std::uint32_t getBe32(const std::uint8_t* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

// PNG tEXt is Latin-1: keep keywords to 1..79 printable characters.
std::string keyword(const std::string& k) {
    std::string s;
    for (char c : k)
        if (c >= 32 && c < 127) s += c;
    return s.substr(0, 79);
}

// A PNG of the largest frame the suite draws (8192x8192, --size) stays far below this.
constexpr std::uint64_t kMaxPngBytes = 512000000;

std::vector<std::uint8_t> readFile(const std::string& path) {
    const std::string bytes = readRegularFile(path, _("PNG file"), kMaxPngBytes);
    return {bytes.begin(), bytes.end()};
}

}  // namespace

std::vector<std::uint8_t> encodePng(const std::string& path, const Image& img, const Metadata& meta) {
    std::vector<std::uint8_t> png;
    auto sink = [](void* ctx, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
        out->insert(out->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
    };
    if (!stbi_write_png_to_func(sink, &png, img.width, img.height, 4, img.rgba.data(), img.width * 4) ||
        png.size() < 45)
        throw RuntimeError(i18n::format(_("cannot encode PNG for {1}"), {path}));
    // stb writes signature (8) + IHDR (8 + 13 + 4): insert our tEXt chunks after it.
    constexpr size_t kAfterIhdr = 8 + 25;
    std::vector<std::uint8_t> out(png.begin(), png.begin() + kAfterIhdr);
    for (const auto& [k, v] : meta) {
        std::vector<std::uint8_t> chunk = {'t', 'E', 'X', 't'};
        const std::string key = keyword(k);
        chunk.insert(chunk.end(), key.begin(), key.end());
        chunk.push_back(0);
        chunk.insert(chunk.end(), v.begin(), v.end());
        putBe32(out, std::uint32_t(chunk.size() - 4));
        out.insert(out.end(), chunk.begin(), chunk.end());
        putBe32(out, crc32(chunk.data(), chunk.size()) ^ 0xffffffffu);
    }
    out.insert(out.end(), png.begin() + kAfterIhdr, png.end());
    return out;
}

void writePng(const std::string& path, const Image& img, const Metadata& meta) {
    const std::vector<std::uint8_t> bytes = encodePng(path, img, meta);
    writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Image readPng(const std::string& path) {
    const auto bytes = readFile(path);
    int w = 0, h = 0, n = 0;
    // The header first: a small file can claim gigabytes of pixels.
    if (stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n) && (w > kMaxPngSide || h > kMaxPngSide))
        throw RuntimeError(i18n::format(_("PNG file {1} is {2}x{3} pixels: allowed at most {4}x{4}"),
                                        {path, std::to_string(w), std::to_string(h), std::to_string(kMaxPngSide)}));
    unsigned char* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 4);
    if (!data) throw RuntimeError(i18n::format(_("cannot decode {1}: {2}"), {path, stbi_failure_reason()}));
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
    return img;
}

Metadata readPngText(const std::string& path, PngHeader* header) {
    // Chunk by chunk from the file: the pixels (IDAT) are skipped, never read.
    const InputFile file(path, _("PNG file"), std::numeric_limits<std::uint64_t>::max());
    std::uint8_t head[8 + 8 + 13];
    static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (file.readAt(0, head, sizeof head) != sizeof head || std::memcmp(head, kSignature, 8) != 0 ||
        std::memcmp(head + 12, "IHDR", 4) != 0)
        throw NotPng(i18n::format(_("{1} is not a PNG file"), {path}));
    if (header)
        *header = {int(std::min<std::uint32_t>(getBe32(head + 16), 0x7FFFFFFF)),
                   int(std::min<std::uint32_t>(getBe32(head + 20), 0x7FFFFFFF))};
    Metadata meta;
    std::uint64_t p = 8, text = 0;
    std::uint8_t chunk[8];
    while (file.readAt(p, chunk, 8) == 8) {
        const std::uint32_t len = getBe32(chunk);
        if (std::memcmp(chunk + 4, "tEXt", 4) == 0) {
            if (len > kMaxPngTextChunk)
                throw RuntimeError(i18n::format(_("PNG file {1} has a text chunk of {2}: allowed at most {3}"),
                                                {path, byteSize(len), byteSize(kMaxPngTextChunk)}));
            if ((text += len) > kMaxPngText || meta.size() == kMaxPngTextChunks)
                throw RuntimeError(i18n::format(
                    _("PNG file {1} has more text than a screenshot writes: allowed at most {2} chunks, {3} in all"),
                    {path, std::to_string(kMaxPngTextChunks), byteSize(kMaxPngText)}));
            std::string d(len, '\0');
            if (file.readAt(p + 8, d.data(), len) != len) break;  // cut short: what came before stands
            const size_t keyLen = strnlen(d.data(), len);
            meta.emplace_back(d.substr(0, keyLen), keyLen < len ? d.substr(keyLen + 1) : "");
        } else if (std::memcmp(chunk + 4, "IEND", 4) == 0) {
            break;
        }
        p += 12ull + len;
    }
    return meta;
}

CompareResult compare(const Image& a, const Image& e, const CompareOptions& opt) {
    CompareResult r;
    r.options = opt;
    if (a.width != e.width || a.height != e.height || a.rgba.size() != e.rgba.size() ||
        a.rgba.size() != size_t(a.width) * size_t(a.height) * 4) {
        r.sizeMismatch = true;
        r.reasons.push_back("size mismatch");
        return r;
    }
    r.identical = a.rgba == e.rgba;
    // Mean absolute error and PSNR over R, G, B: alpha is always 255 in a
    // screenshot and would dilute a drift by a quarter.
    double sumAbs = 0.0, sumSq = 0.0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) {
            const double d = double(a.rgba[i + c]) - double(e.rgba[i + c]);
            sumAbs += std::fabs(d);
            sumSq += d * d;
        }
    const double n = double(a.rgba.size() / 4 * 3);
    r.meanAbsError = n > 0 ? sumAbs / n : 0.0;
    r.psnr = sumSq == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / (sumSq / n));
    auto maxChannelDiff = [](const std::uint8_t* p, const std::uint8_t* q) {
        int m = 0;
        for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(p[c]) - int(q[c])));
        return m;
    };
    // 1. The 3x3 allowance: what is left of each pixel's difference.
    std::vector<int> left(size_t(a.width) * a.height, 0);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const int direct = maxChannelDiff(a.at(x, y), e.at(x, y));
            if (direct > r.worstDiff) {
                r.worstDiff = direct;
                r.worstX = x;
                r.worstY = y;
            }
            if (direct <= opt.pixelTolerance) continue;
            // Forgive sub-pixel shifts, in both directions, so that a speck in
            // either image counts: a -> neighbourhood of e, e -> neighbourhood of a.
            auto nearest = [&](const Image& from, const Image& to) {
                int best = direct;
                for (int dy = -1; dy <= 1 && best > 0; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
                        best = std::min(best, maxChannelDiff(from.at(x, y), to.at(nx, ny)));
                    }
                return best;
            };
            const int best = std::max(nearest(a, e), nearest(e, a));
            if (best <= opt.pixelTolerance) continue;
            left[size_t(y) * a.width + x] = best;
            ++r.differing;
            r.worstAfterAllowance = std::max(r.worstAfterAllowance, best);
        }
    r.differingFraction = double(r.differing) / (double(a.width) * a.height);
    // 2. 8-connected clusters of differing pixels (an explicit stack: no recursion depth to run out of).
    std::vector<std::uint8_t> seen(left.size(), 0);
    std::vector<int> stack;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const size_t i0 = size_t(y) * a.width + x;
            if (left[i0] == 0 || seen[i0]) continue;
            Cluster c;
            c.x0 = c.x1 = x;
            c.y0 = c.y1 = y;
            seen[i0] = 1;
            stack.assign(1, int(i0));
            while (!stack.empty()) {
                const int i = stack.back();
                stack.pop_back();
                const int px = i % a.width, py = i / a.width;
                ++c.pixels;
                c.x0 = std::min(c.x0, px);
                c.x1 = std::max(c.x1, px);
                c.y0 = std::min(c.y0, py);
                c.y1 = std::max(c.y1, py);
                if (left[size_t(i)] > c.worst) {
                    c.worst = left[size_t(i)];
                    c.worstX = px;
                    c.worstY = py;
                }
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = px + dx, ny = py + dy;
                        if (nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
                        const size_t j = size_t(ny) * a.width + nx;
                        if (left[j] == 0 || seen[j]) continue;
                        seen[j] = 1;
                        stack.push_back(int(j));
                    }
            }
            c.failing = c.pixels >= opt.minClusterPixels || c.worst > opt.largeDifference;
            r.clusters.push_back(c);
        }
    std::stable_sort(r.clusters.begin(), r.clusters.end(),
                     [](const Cluster& p, const Cluster& q) { return p.pixels > q.pixels; });
    if (!r.clusters.empty()) r.largestCluster = r.clusters.front().pixels;
    // 3. The verdict, with every reason it failed.
    std::ostringstream s;
    s.precision(4);
    long bigClusters = 0, strongClusters = 0;
    for (const Cluster& c : r.clusters) {
        bigClusters += c.pixels >= opt.minClusterPixels;
        strongClusters += c.worst > opt.largeDifference;
    }
    if (bigClusters > 0) {
        const Cluster& c = r.clusters.front();
        s << bigClusters << " cluster(s) of " << opt.minClusterPixels << "+ differing pixels (largest " << c.pixels
          << " px around (" << c.x0 << "," << c.y0 << ")-(" << c.x1 << "," << c.y1 << "))";
        r.reasons.push_back(s.str());
        s.str("");
    }
    if (r.worstAfterAllowance > opt.largeDifference) {
        s << strongClusters << " cluster(s) with a pixel off by more than " << opt.largeDifference
          << "/255 after the 3x3 allowance (worst " << r.worstAfterAllowance << "/255)";
        r.reasons.push_back(s.str());
        s.str("");
    }
    if (r.differingFraction > opt.maxDifferingFraction) {
        s << r.differingFraction * 100.0 << "% of pixels differ (limit " << opt.maxDifferingFraction * 100.0 << "%)";
        r.reasons.push_back(s.str());
        s.str("");
    }
    if (r.meanAbsError > opt.maxMeanError) {
        s << "mean abs error " << r.meanAbsError << "/255 over RGB (limit " << opt.maxMeanError << ")";
        r.reasons.push_back(s.str());
    }
    r.pass = r.identical || r.reasons.empty();
    return r;
}

std::string CompareResult::summary() const {
    if (sizeMismatch) return "size mismatch";
    std::ostringstream s;
    s.precision(4);
    if (identical) return "byte-identical (PSNR inf)";
    s << (pass ? "pass: " : "FAIL: ");
    for (const std::string& why : reasons) s << why << "; ";
    s << differing << " differing pixels (" << differingFraction * 100.0 << "%) in " << clusters.size()
      << " cluster(s), largest " << largestCluster << " px (limit " << options.minClusterPixels - 1
      << "), worst after the 3x3 allowance " << worstAfterAllowance << "/255 (limit " << options.largeDifference
      << "), mean abs error " << meanAbsError << "/255 over RGB (limit " << options.maxMeanError << "), PSNR " << psnr
      << " dB, worst pixel (" << worstX << "," << worstY << ") by " << worstDiff << "/255";
    return s.str();
}

Image differenceImage(const Image& a, const Image& e, int gain) {
    Image d;
    d.width = a.width;
    d.height = a.height;
    d.rgba.resize(a.rgba.size());
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c)
            d.rgba[i + c] = std::uint8_t(std::min(255, gain * std::abs(int(a.rgba[i + c]) - int(e.rgba[i + c]))));
        d.rgba[i + 3] = 255;
    }
    return d;
}

Image markClusters(const Image& img, const CompareResult& result) {
    Image out = img;
    auto put = [&](int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        if (x < 0 || y < 0 || x >= out.width || y >= out.height) return;
        std::uint8_t* p = out.at(x, y);
        p[0] = r;
        p[1] = g;
        p[2] = b;
        p[3] = 255;
    };
    // Failing clusters last, so that their red is drawn over the yellow.
    for (int pass = 0; pass < 2; ++pass)
        for (const Cluster& c : result.clusters) {
            if (c.failing != (pass == 1)) continue;
            const double cx = 0.5 * (c.x0 + c.x1), cy = 0.5 * (c.y0 + c.y1);
            const double radius = 0.5 * std::hypot(c.x1 - c.x0 + 1, c.y1 - c.y0 + 1) + 4.0;
            const int steps = std::max(32, int(8.0 * radius));
            for (int k = 0; k < steps; ++k) {
                const double t = 2.0 * 3.14159265358979 * k / steps;
                for (double w = 0.0; w < 2.0; w += 1.0) {  // 2 px thick
                    const int x = int(std::lround(cx + (radius + w) * std::cos(t)));
                    const int y = int(std::lround(cy + (radius + w) * std::sin(t)));
                    if (c.failing) put(x, y, 255, 0, 0);
                    else put(x, y, 255, 220, 0);
                }
            }
        }
    return out;
}

std::array<int, 4> patchMedian(const Image& img, int x, int y, int r) {
    std::array<int, 4> out{};
    for (int c = 0; c < 4; ++c) {
        std::vector<int> v;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                const int px = std::clamp(x + dx, 0, img.width - 1), py = std::clamp(y + dy, 0, img.height - 1);
                v.push_back(img.at(px, py)[c]);
            }
        std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
        out[c] = v[v.size() / 2];
    }
    return out;
}

}  // namespace ms::image
