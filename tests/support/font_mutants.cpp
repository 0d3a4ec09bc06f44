#include "font_mutants.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>

namespace ms::test {

namespace {
std::uint32_t be32(const std::vector<unsigned char>& d, size_t at) {
    return std::uint32_t(d[at]) << 24 | std::uint32_t(d[at + 1]) << 16 | std::uint32_t(d[at + 2]) << 8 | d[at + 3];
}
struct Span {
    std::string tag;
    size_t begin, length;
};
}  // namespace

std::vector<unsigned char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<FontMutant> fontMutants(const std::vector<unsigned char>& font, int truncations, int flips,
                                    std::uint32_t seed) {
    std::mt19937 rng(seed);
    const size_t numTables = size_t(font[4]) << 8 | font[5];
    std::vector<Span> tables, small;
    for (size_t i = 0; i < numTables; ++i) {
        const size_t rec = 12 + 16 * i;
        Span s{std::string(reinterpret_cast<const char*>(&font[rec]), 4), be32(font, rec + 8), be32(font, rec + 12)};
        tables.push_back(s);
        for (const char* t : {"head", "hhea", "maxp", "cmap", "loca", "hmtx"})
            if (s.tag == t) small.push_back(s);
    }
    std::vector<FontMutant> out;
    // Truncations: inside the header, at each table's start and one byte before its end, then random lengths.
    std::vector<size_t> cuts = {1, 4, 11, 12, 12 + 16 * numTables - 1};
    for (const Span& s : tables) {
        cuts.push_back(s.begin);
        cuts.push_back(s.begin + s.length - 1);
    }
    std::uniform_int_distribution<size_t> anyLength(1, font.size() - 1);
    while (int(cuts.size()) < truncations) cuts.push_back(anyLength(rng));
    cuts.resize(size_t(std::min<int>(truncations, int(cuts.size()))));
    for (const size_t n : cuts)
        out.push_back(
            {"truncated-at-" + std::to_string(n), std::vector<unsigned char>(font.begin(), font.begin() + long(n))});
    // Bit flips.
    std::uniform_int_distribution<int> bits(1, 4), bit(0, 7);
    for (int k = 0; k < flips; ++k) {
        FontMutant m{"", font};
        const int kind = k % 3;
        const int n = bits(rng);
        std::string where = kind == 0 ? "directory" : kind == 1 ? "" : "file";
        const Span s = kind == 1 ? small[std::uniform_int_distribution<size_t>(0, small.size() - 1)(rng)] : Span{};
        if (kind == 1) where = s.tag;
        for (int b = 0; b < n; ++b) {
            size_t at = 0;
            if (kind == 0) at = std::uniform_int_distribution<size_t>(0, 12 + 16 * numTables - 1)(rng);
            else if (kind == 1)
                at = s.begin + std::uniform_int_distribution<size_t>(0, std::min<size_t>(s.length, 4096) - 1)(rng);
            else at = std::uniform_int_distribution<size_t>(0, font.size() - 1)(rng);
            m.bytes[at] ^= (unsigned char)(1u << bit(rng));
        }
        m.name = "flipped-" + std::to_string(n) + "-bits-in-" + where + "-" + std::to_string(k);
        out.push_back(std::move(m));
    }
    return out;
}

}  // namespace ms::test
