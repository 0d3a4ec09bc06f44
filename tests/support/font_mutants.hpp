// Corrupted copies of a real font for the font fuzz tests (fixed seed, so every
// run feeds the same files): truncations at every table boundary and at random
// lengths, and copies with 1 to 4 bits flipped, aimed a third each at the sfnt
// header and table directory, at the small tables stb_truetype indexes with
// (head, hhea, maxp, cmap, loca, hmtx), and anywhere in the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ms::test {

struct FontMutant {
    std::string name;  // "truncated-at-1234", "flipped-3-bits-in-cmap-17"
    std::vector<unsigned char> bytes;
};

std::vector<unsigned char> readBytes(const std::string& path);
std::vector<FontMutant> fontMutants(const std::vector<unsigned char>& font, int truncations, int flips,
                                    std::uint32_t seed);

}  // namespace ms::test
