#include "ui/font_file.hpp"

#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <map>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"
#include "core/config.hpp"

namespace ms::ui {

namespace {

constexpr std::uint64_t kMaxFontBytes = 64ull << 20;

// The characters the UI draws, in both languages: printable ASCII, the French alphabet, and
// every other character of the suite's strings (po/fr.po and the sources; a unit test keeps
// this list and them in step): the Greek letters and the mathematics of the panel.
constexpr char32_t kSpaces[] = {U' ', U'\u00A0', U'\u202F'};
constexpr const char32_t* kNeededBeyondAscii =
    U"\u00A0\u202F«»ÀÂÇÉÈÊËÎÏÔÙÛÜŸàâçéèêëîïôùûüÿŒœ"  // French
    U"ΣΩαβγδθλπσφψω"                                 // Greek, as the slides name things
    U"°±²·×ᵀ–—‖•…′₁₂₃₄←↑→−∞∥≈≠≡≢≤≥▶◀●✓✗";            // the panel's mathematics and marks
constexpr int kMaxCompositeDepth = 8;
constexpr int kMaxGlyphLineHeights = 8;

// What is wrong with a font, thrown inside the checker and caught by fontProblem.
struct Bad {
    std::string what;
};

struct Table {
    std::uint32_t offset = 0, length = 0;
};

class FontChecker {
public:
    explicit FontChecker(const std::vector<unsigned char>& d) : d_(d) {}

    void check() {
        if (d_.size() < 12) throw Bad{"shorter than an sfnt header (12 bytes)"};
        const std::uint32_t version = u32(0);
        if (version == 0x74746366u) throw Bad{"a font collection (.ttc); allowed: a single TrueType font"};
        if (version == 0x4F54544Fu) throw Bad{"a CFF (OpenType 'OTTO') font; allowed: TrueType outlines"};
        if (version != 0x00010000u && version != 0x74727565u) throw Bad{"not a TrueType font (no sfnt header)"};
        const std::uint16_t numTables = u16(4);
        if (numTables == 0) throw Bad{"its table directory is empty"};
        if (12ull + 16ull * numTables > d_.size()) throw Bad{"its table directory runs past the end of the file"};
        for (unsigned i = 0; i < numTables; ++i) {
            const size_t rec = 12 + 16 * size_t(i);
            const std::string tag(reinterpret_cast<const char*>(&d_[rec]), 4);
            Table t{u32(rec + 8), u32(rec + 12)};
            if (std::uint64_t(t.offset) + t.length > d_.size())
                throw Bad{"table '" + tag + "' runs past the end of the file"};
            tables_.emplace(tag, t);  // stb_truetype takes the first of a duplicated tag, so do we
        }
        head_ = need("head", 54);
        if (u32(head_.offset + 12) != 0x5F0F3CF5u) throw Bad{"its 'head' table has no magic number"};
        const std::uint16_t unitsPerEm = u16(head_.offset + 18);
        if (unitsPerEm < 16 || unitsPerEm > 16384) throw Bad{"its units per em are outside 16..16384"};
        locFormat_ = u16(head_.offset + 50);
        if (locFormat_ > 1) throw Bad{"its 'head' table names an unknown loca format"};
        const Table maxp = need("maxp", 6);
        numGlyphs_ = u16(maxp.offset + 4);
        if (numGlyphs_ == 0) throw Bad{"it has no glyphs"};
        const Table hhea = need("hhea", 36);
        lineHeight_ = int(s16(hhea.offset + 4)) - int(s16(hhea.offset + 6));  // ascender - descender
        if (lineHeight_ <= 0) throw Bad{"its ascender is not above its descender"};
        const std::uint16_t longMetrics = u16(hhea.offset + 34);
        if (longMetrics == 0 || longMetrics > numGlyphs_) throw Bad{"its 'hhea' table has a bad metrics count"};
        need("hmtx", 4ull * longMetrics + 2ull * (numGlyphs_ - longMetrics));
        loca_ = need("loca", (numGlyphs_ + 1ull) * (locFormat_ == 0 ? 2 : 4));
        glyf_ = need("glyf", 0);
        checkLoca();
        checkCmap(need("cmap", 4));
        std::vector<int> depth(numGlyphs_, -1);
        for (unsigned g = 0; g < numGlyphs_; ++g) checkGlyph(g, depth, 0);
    }

    // After check(): the characters of neededCharacters() this font cannot draw, found as
    // stb_truetype finds them (stbtt_FindGlyphIndex on the subtable it picks): no glyph,
    // or, for anything but a space, a glyph with no outline.
    std::vector<char32_t> missing(const std::vector<char32_t>& needed) const {
        std::vector<char32_t> out;
        for (const char32_t c : needed) {
            const unsigned g = glyphOf(c);
            const bool space = std::find(std::begin(kSpaces), std::end(kSpaces), c) != std::end(kSpaces);
            if (g == 0 || (!space && locaEntry(g) == locaEntry(g + 1))) out.push_back(c);
        }
        return out;
    }

    // After check(): the height of a capital E (its outline's top above the baseline) for the
    // font loaded 1 px high as ImGui loads it (stbtt_ScaleForPixelHeight: ascender - descender).
    float capPerPx() const {
        const unsigned g = glyphOf(U'E');
        if (g == 0 || locaEntry(g) == locaEntry(g + 1)) return 0.0f;
        return float(s16(glyf_.offset + locaEntry(g) + 8)) / float(lineHeight_);  // the glyph header's yMax
    }

private:
    std::uint8_t u8(std::uint64_t at) const {
        if (at >= d_.size()) throw Bad{"a field lies past the end of the file"};
        return d_[size_t(at)];
    }
    std::uint16_t u16(std::uint64_t at) const { return std::uint16_t(u8(at) << 8 | u8(at + 1)); }
    std::int16_t s16(std::uint64_t at) const { return std::int16_t(u16(at)); }
    std::uint32_t u32(std::uint64_t at) const { return std::uint32_t(u16(at)) << 16 | u16(at + 2); }

    Table need(const char* tag, std::uint64_t minLength) const {
        const auto it = tables_.find(tag);
        if (it == tables_.end()) throw Bad{std::string("it has no '") + tag + "' table"};
        if (it->second.length < minLength) throw Bad{std::string("its '") + tag + "' table is too short"};
        return it->second;
    }

    std::uint64_t locaEntry(unsigned g) const {
        return locFormat_ == 0 ? 2ull * u16(loca_.offset + 2ull * g) : u32(loca_.offset + 4ull * g);
    }

    void checkLoca() const {
        std::uint64_t prev = 0;
        for (unsigned g = 0; g <= numGlyphs_; ++g) {
            const std::uint64_t at = locaEntry(g);
            if (at < prev || at > glyf_.length) throw Bad{"its 'loca' table points outside 'glyf'"};
            prev = at;
        }
    }

    void checkGlyphId(std::uint64_t glyph) const {
        if (glyph >= numGlyphs_) throw Bad{"its 'cmap' maps a character to a glyph it does not have"};
    }

    // The encoding record stb_truetype uses: the last Unicode one (platform 0, or 3 with encoding 1 or 10).
    void checkCmap(const Table cmap) {
        const std::uint16_t records = u16(cmap.offset + 2);
        if (4ull + 8ull * records > cmap.length) throw Bad{"its 'cmap' records run past the table"};
        std::uint64_t chosen = 0;
        for (unsigned i = 0; i < records; ++i) {
            const std::uint64_t rec = cmap.offset + 4ull + 8ull * i;
            const std::uint16_t platform = u16(rec), encoding = u16(rec + 2);
            if (platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10))) {
                chosen = u32(rec + 4);
                if (chosen == 0 || chosen + 4 > cmap.length) throw Bad{"its 'cmap' subtable lies outside the table"};
            }
        }
        if (chosen == 0) throw Bad{"its 'cmap' has no Unicode subtable"};
        const std::uint64_t at = cmap.offset + chosen;
        cmapAt_ = at;
        const std::uint64_t room = cmap.length - chosen;  // bytes from the subtable to the end of cmap
        switch (u16(at)) {
            case 0: {
                const std::uint16_t length = u16(at + 2);
                if (length < 6 || length > room) throw Bad{"its 'cmap' subtable runs past the table"};
                for (unsigned c = 0; c + 6u < length; ++c) checkGlyphId(u8(at + 6 + c));
                return;
            }
            case 4: return checkCmap4(at, room);
            case 6: {
                const std::uint16_t count = u16(at + 8);
                if (10ull + 2ull * count > room) throw Bad{"its 'cmap' subtable runs past the table"};
                for (unsigned c = 0; c < count; ++c) checkGlyphId(u16(at + 10 + 2ull * c));
                return;
            }
            case 12:
            case 13: {
                if (room < 16) throw Bad{"its 'cmap' subtable runs past the table"};
                const std::uint32_t groups = u32(at + 12);
                if (groups > 0x7FFFFFFFu || 16ull + 12ull * groups > room)
                    throw Bad{"its 'cmap' subtable runs past the table"};
                for (std::uint32_t i = 0; i < groups; ++i) {
                    const std::uint64_t grp = at + 16 + 12ull * i;
                    const std::uint32_t first = u32(grp), last = u32(grp + 4), glyph = u32(grp + 8);
                    if (first > last || last > 0x10FFFF) throw Bad{"its 'cmap' has a bad character range"};
                    checkGlyphId(u16(at) == 12 ? std::uint64_t(glyph) + (last - first) : glyph);
                }
                return;
            }
            default:
                throw Bad{
                    "its Unicode 'cmap' subtable has a format stb_truetype cannot read (allowed 0, 4, 6, 12, 13)"};
        }
    }

    // Format 4: segments searched with the header's own search fields, as stb_truetype does.
    void checkCmap4(std::uint64_t at, std::uint64_t room) const {
        if (room < 14) throw Bad{"its 'cmap' subtable runs past the table"};
        const std::uint16_t segX2 = u16(at + 6);
        const unsigned seg = segX2 / 2u;
        if (seg == 0 || segX2 % 2) throw Bad{"its 'cmap' subtable has a bad segment count"};
        const std::uint64_t length = std::min<std::uint64_t>(u16(at + 2), room);
        if (16ull + 8ull * seg > length) throw Bad{"its 'cmap' segments run past the subtable"};
        unsigned power = 1, log2 = 0;
        while (power * 2 <= seg) {
            power *= 2;
            ++log2;
        }
        if (u16(at + 8) != 2 * power || u16(at + 10) != log2 || u16(at + 12) != segX2 - 2 * power)
            throw Bad{"its 'cmap' search fields do not match its segment count"};
        const std::uint64_t ends = at + 14, starts = ends + segX2 + 2, deltas = starts + segX2, ranges = deltas + segX2;
        unsigned prevEnd = 0;
        for (unsigned i = 0; i < seg; ++i) {
            const unsigned end = u16(ends + 2ull * i), start = u16(starts + 2ull * i);
            if (i > 0 && end <= prevEnd) throw Bad{"its 'cmap' segments are not in order"};
            prevEnd = end;
            if (start > end) continue;  // maps nothing
            const std::uint16_t rangeOffset = u16(ranges + 2ull * i);
            for (unsigned c = start; c <= end; ++c) {
                if (rangeOffset == 0) {
                    const unsigned glyph = (c + unsigned(u16(deltas + 2ull * i))) & 0xFFFFu;
                    if (c != 0xFFFF) checkGlyphId(glyph);  // the closing 0xFFFF segment maps by convention
                } else {
                    const std::uint64_t cell = ranges + 2ull * i + rangeOffset + 2ull * (c - start);
                    if (cell + 2 > at + length) throw Bad{"its 'cmap' glyph array runs past the subtable"};
                    checkGlyphId(u16(cell));
                }
            }
        }
        if (prevEnd != 0xFFFF) throw Bad{"its 'cmap' last segment does not end at 0xFFFF"};
    }

    // One glyph's outline, read exactly as stb_truetype reads it, inside its loca extent.
    // depth[g]: -1 unvisited, -2 in progress (a cycle), else the composite depth below g.
    int checkGlyph(unsigned g, std::vector<int>& depth, int level) {
        if (depth[g] >= 0) return depth[g];
        if (depth[g] == -2) throw Bad{"a composite glyph contains itself"};
        if (level > kMaxCompositeDepth) throw Bad{"composite glyphs nest too deep"};
        const std::uint64_t begin = glyf_.offset + locaEntry(g), end = glyf_.offset + locaEntry(g + 1);
        depth[g] = 0;
        if (begin == end) return 0;  // empty (a space)
        auto in = [&](std::uint64_t at, std::uint64_t n) {
            if (at + n > end) throw Bad{"glyph " + std::to_string(g) + "'s outline runs past its extent"};
        };
        in(begin, 10);
        const int contours = s16(begin);
        const int xMin = s16(begin + 2), yMin = s16(begin + 4), xMax = s16(begin + 6), yMax = s16(begin + 8);
        if (xMin > xMax || yMin > yMax) throw Bad{"glyph " + std::to_string(g) + " has an inverted box"};
        if (xMax - xMin > kMaxGlyphLineHeights * lineHeight_ || yMax - yMin > kMaxGlyphLineHeights * lineHeight_)
            throw Bad{"glyph " + std::to_string(g) + " is larger than " + std::to_string(kMaxGlyphLineHeights) +
                      " line heights"};
        if (contours > 0) {
            in(begin + 10, 2ull * contours + 2);
            int prev = -1;
            std::vector<int> starts;
            for (int c = 0; c < contours; ++c) {
                const int endPt = u16(begin + 10 + 2ull * c);
                if (endPt <= prev) throw Bad{"glyph " + std::to_string(g) + "'s contours are not in order"};
                starts.push_back(prev + 1);
                prev = endPt;
            }
            const int points = prev + 1;
            std::uint64_t at = begin + 10 + 2ull * contours;
            at += 2 + u16(at);  // instructions
            std::vector<std::uint8_t> flags(static_cast<size_t>(points));
            for (int i = 0; i < points;) {
                in(at, 1);
                const std::uint8_t f = u8(at++);
                int repeat = 0;
                if (f & 8) {
                    in(at, 1);
                    repeat = u8(at++);
                }
                for (int r = 0; r <= repeat && i < points; ++r) flags[size_t(i++)] = f;
            }
            std::uint64_t coords = 0;
            for (const std::uint8_t f : flags) coords += (f & 2) ? 1 : (f & 16) ? 0 : 2;
            for (const std::uint8_t f : flags) coords += (f & 4) ? 1 : (f & 32) ? 0 : 2;
            in(at, coords);
            // stb_truetype reads the point after an off-curve contour start: the last point
            // must not be a one-point off-curve contour (it would read past its array).
            if (starts.back() == points - 1 && !(flags.back() & 1))
                throw Bad{"glyph " + std::to_string(g) + " ends with a lone off-curve point"};
            return 0;
        }
        if (contours == 0) return 0;
        if (contours != -1) throw Bad{"glyph " + std::to_string(g) + " has a negative contour count other than -1"};
        depth[g] = -2;
        int below = 0;
        std::uint64_t at = begin + 10;
        for (bool more = true; more;) {
            in(at, 4);
            const std::uint16_t f = u16(at), child = u16(at + 2);
            at += 4;
            if (!(f & 2)) throw Bad{"glyph " + std::to_string(g) + " places a component by matching points"};
            at += (f & 1) ? 4 : 2;
            at += (f & 8) ? 2 : (f & 64) ? 4 : (f & 128) ? 8 : 0;
            in(at, 0);
            if (child >= numGlyphs_) throw Bad{"glyph " + std::to_string(g) + " uses a glyph the font does not have"};
            below = std::max(below, 1 + checkGlyph(child, depth, level + 1));
            more = f & 32;
        }
        if (below > kMaxCompositeDepth) throw Bad{"composite glyphs nest too deep"};
        depth[g] = below;
        return below;
    }

    // The glyph of `c` in the checked subtable at cmapAt_, 0 when it has none.
    unsigned glyphOf(char32_t c) const {
        const std::uint64_t at = cmapAt_;
        switch (u16(at)) {
            case 0: return c + 6u < u16(at + 2) ? u8(at + 6 + c) : 0;
            case 4: {
                if (c > 0xFFFF) return 0;
                const unsigned seg = u16(at + 6) / 2u;
                const std::uint64_t ends = at + 14, starts = ends + 2ull * seg + 2, deltas = starts + 2ull * seg,
                                    ranges = deltas + 2ull * seg;
                for (unsigned i = 0; i < seg; ++i) {
                    if (u16(ends + 2ull * i) < c) continue;
                    const unsigned start = u16(starts + 2ull * i);
                    if (start > c) return 0;
                    const std::uint16_t rangeOffset = u16(ranges + 2ull * i);
                    if (rangeOffset == 0) return (c + unsigned(u16(deltas + 2ull * i))) & 0xFFFFu;
                    return u16(ranges + 2ull * i + rangeOffset +
                               2ull * (c - start));  // stb_truetype adds no delta here
                }
                return 0;
            }
            case 6: {
                const unsigned first = u16(at + 6), count = u16(at + 8);
                return c >= first && c < first + count ? u16(at + 10 + 2ull * (c - first)) : 0;
            }
            default: {  // 12, 13
                const std::uint32_t groups = u32(at + 12);
                for (std::uint32_t i = 0; i < groups; ++i) {
                    const std::uint64_t grp = at + 16 + 12ull * i;
                    const std::uint32_t first = u32(grp), last = u32(grp + 4), glyph = u32(grp + 8);
                    if (c >= first && c <= last) return u16(at) == 12 ? unsigned(glyph + (c - first)) : unsigned(glyph);
                }
                return 0;
            }
        }
    }

    const std::vector<unsigned char>& d_;
    std::uint64_t cmapAt_ = 0;
    std::map<std::string, Table> tables_;
    Table head_, loca_, glyf_;
    unsigned numGlyphs_ = 0, locFormat_ = 0;
    int lineHeight_ = 0;
};

std::string utf8(char32_t c) {
    std::string s;
    if (c < 0x80) s += char(c);
    else if (c < 0x800) s += {char(0xC0 | c >> 6), char(0x80 | (c & 0x3F))};
    else if (c < 0x10000) s += {char(0xE0 | c >> 12), char(0x80 | (c >> 6 & 0x3F)), char(0x80 | (c & 0x3F))};
    else
        s += {char(0xF0 | c >> 18), char(0x80 | (c >> 12 & 0x3F)), char(0x80 | (c >> 6 & 0x3F)),
              char(0x80 | (c & 0x3F))};
    return s;
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
    throw RuntimeError(
        i18n::format(_("bad UI font {1}: {2} (allowed: a readable TrueType .ttf file; the default is {3} "
                       "from fonts-dejavu-core; set with MATHSYNTH_FONT)"),
                     {path, why, MATHSYNTH_FONT_FILE}));
}

}  // namespace

std::vector<char32_t> neededCharacters() {
    std::vector<char32_t> needed;
    for (char32_t c = 0x20; c < 0x7F; ++c) needed.push_back(c);
    for (const char32_t* c = kNeededBeyondAscii; *c; ++c) needed.push_back(*c);
    return needed;
}

std::string fontProblem(const std::vector<unsigned char>& data) {
    std::vector<char32_t> missing;
    try {
        FontChecker checker(data);
        checker.check();
        missing = checker.missing(neededCharacters());
    } catch (const Bad& b) {
        return b.what;
    }
    if (missing.empty()) return "";
    // The letters first: a font without Latin says so in its first few names.
    std::stable_partition(missing.begin(), missing.end(),
                          [](char32_t c) { return (c | 0x20) >= U'a' && (c | 0x20) <= U'z'; });
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 12; ++i) {
        char code[16];
        std::snprintf(code, sizeof code, "U+%04X", unsigned(missing[i]));
        list += (i ? ", '" : "'") + utf8(missing[i]) + "' " + code;
    }
    if (missing.size() > 12) list += ", …";
    return i18n::format(_("it cannot draw {1} of the {2} characters the panel uses ({3})"),
                        {std::to_string(missing.size()), std::to_string(neededCharacters().size()), list});
}

float capHeightPerPx(const std::vector<unsigned char>& data) {
    try {
        FontChecker checker(data);
        checker.check();
        return checker.capPerPx();
    } catch (const Bad&) {
        return 0.0f;
    }
}

std::vector<unsigned char> readFontFile(const std::string& path) {
    struct stat st {};
    if (path.empty()) refuse("''", _("the path is empty"));
    if (::stat(path.c_str(), &st) != 0)
        throw RuntimeError(i18n::format(
            _("UI font not found: {1} (install fonts-dejavu-core, or set MATHSYNTH_FONT to a .ttf file)"), {path}));
    if (S_ISDIR(st.st_mode)) refuse(path, _("it is a folder"));
    if (!S_ISREG(st.st_mode)) refuse(path, _("it is not a regular file"));
    if (st.st_size == 0) refuse(path, _("it is empty"));
    if (std::uint64_t(st.st_size) > kMaxFontBytes) refuse(path, "it is larger than 64 MiB");
    const std::string bytes =
        readRegularFile(path, _("UI font"), kMaxFontBytes);  // bounded, even if the file was swapped since stat
    const std::vector<unsigned char> data(bytes.begin(), bytes.end());
    const std::string problem = fontProblem(data);
    if (!problem.empty()) refuse(path, problem);
    return data;
}

}  // namespace ms::ui
