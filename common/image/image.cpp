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

#include "app/errors.hpp"
#include "ui/language.hpp"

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

std::vector<std::uint8_t> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RuntimeError(i18n::format(_("cannot read {1}"), {path}));
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

void writePng(const std::string& path, const Image& img, const Metadata& meta) {
    std::vector<std::uint8_t> png;
    auto sink = [](void* ctx, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
        out->insert(out->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
    };
    if (!stbi_write_png_to_func(sink, &png, img.width, img.height, 4, img.rgba.data(), img.width * 4) || png.size() < 45)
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
    std::ofstream f(path, std::ios::binary);
    if (!f) throw RuntimeError(i18n::format(_("cannot write {1} (folder missing or not writable)"), {path}));
    f.write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size()));
    if (!f) throw RuntimeError(i18n::format(_("cannot write {1} (disk full?)"), {path}));
}

Image readPng(const std::string& path) {
    const auto bytes = readFile(path);
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 4);
    if (!data) throw RuntimeError(i18n::format(_("cannot decode {1}: {2}"), {path, stbi_failure_reason()}));
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
    return img;
}

Metadata readPngText(const std::string& path) {
    const auto b = readFile(path);
    Metadata meta;
    size_t p = 8;
    while (p + 12 <= b.size()) {
        const std::uint32_t len = getBe32(&b[p]);
        if (p + 12 + len > b.size()) break;
        if (std::memcmp(&b[p + 4], "tEXt", 4) == 0) {
            const char* d = reinterpret_cast<const char*>(&b[p + 8]);
            const size_t keyLen = strnlen(d, len);
            meta.emplace_back(std::string(d, keyLen), keyLen < len ? std::string(d + keyLen + 1, len - keyLen - 1) : "");
        }
        p += 12 + len;
    }
    return meta;
}

CompareResult compare(const Image& a, const Image& e, const CompareOptions& opt) {
    CompareResult r;
    if (a.width != e.width || a.height != e.height || a.rgba.size() != e.rgba.size()) {
        r.sizeMismatch = true;
        return r;
    }
    r.identical = a.rgba == e.rgba;
    double sumAbs = 0.0, sumSq = 0.0;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        const double d = double(a.rgba[i]) - double(e.rgba[i]);
        sumAbs += std::fabs(d);
        sumSq += d * d;
    }
    const double n = double(a.rgba.size());
    r.meanAbsError = sumAbs / n;
    r.psnr = sumSq == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / (sumSq / n));
    auto maxChannelDiff = [](const std::uint8_t* p, const std::uint8_t* q) {
        int m = 0;
        for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(p[c]) - int(q[c])));
        return m;
    };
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
                for (int dy = -1; dy <= 1 && best > opt.pixelTolerance; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
                        best = std::min(best, maxChannelDiff(from.at(x, y), to.at(nx, ny)));
                    }
                return best;
            };
            const int best = std::max(nearest(a, e), nearest(e, a));
            if (best > opt.pixelTolerance) ++r.differing;
        }
    r.differingFraction = double(r.differing) / (double(a.width) * a.height);
    r.pass = r.identical || (r.differingFraction <= opt.maxDifferingFraction && r.meanAbsError <= opt.maxMeanError);
    return r;
}

std::string CompareResult::summary() const {
    if (sizeMismatch) return "size mismatch";
    std::ostringstream s;
    s.precision(4);
    if (identical) return "byte-identical (PSNR inf)";
    s << differing << " differing pixels (" << differingFraction * 100.0 << "%, limit 0.1%), mean abs error "
      << meanAbsError << "/255 (limit 1), PSNR " << psnr << " dB, worst pixel (" << worstX << "," << worstY << ") by "
      << worstDiff << "/255";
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
