// The UI font check (ui/font_file.hpp): the real font passes, each structural
// fault a crafted font could carry is named, and corrupted copies of the real
// font are either refused or turned into an ImGui atlas without a crash.
#include <gtest/gtest.h>

#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "font_mutants.hpp"
#include "ui/font_file.hpp"
#include "test_config.hpp"

using ms::ui::fontProblem;

namespace {

std::vector<unsigned char> realFont() { return ms::test::readBytes(MATHSYNTH_FONT_FILE); }

std::uint32_t be32(const std::vector<unsigned char>& d, size_t at) {
    return std::uint32_t(d[at]) << 24 | std::uint32_t(d[at + 1]) << 16 | std::uint32_t(d[at + 2]) << 8 | d[at + 3];
}
void put16(std::vector<unsigned char>& d, size_t at, unsigned v) {
    d[at] = (unsigned char)(v >> 8);
    d[at + 1] = (unsigned char)v;
}
void put32(std::vector<unsigned char>& d, size_t at, std::uint32_t v) {
    put16(d, at, v >> 16);
    put16(d, at + 2, v & 0xFFFF);
}
// The directory record of `tag` (its offset in the file).
size_t record(const std::vector<unsigned char>& d, const char* tag) {
    const size_t n = size_t(d[4]) << 8 | d[5];
    for (size_t i = 0; i < n; ++i)
        if (std::memcmp(&d[12 + 16 * i], tag, 4) == 0) return 12 + 16 * i;
    return 0;
}
size_t tableOf(const std::vector<unsigned char>& d, const char* tag) { return be32(d, record(d, tag) + 8); }

// What ImGui does with the font at start-up (stb_truetype inside), in this process.
bool buildAtlas(const std::vector<unsigned char>& font) {
    static const ImWchar kRanges[] = {0x0020, 0x03FF, 0x2000, 0x27BF, 0};
    ImGui::CreateContext();
    void* data = IM_ALLOC(font.size());
    std::memcpy(data, font.data(), font.size());
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    const bool ok = ImGui::GetIO().Fonts->AddFontFromMemoryTTF(data, int(font.size()), 16.0f, &cfg, kRanges) &&
                    ImGui::GetIO().Fonts->Build();
    ImGui::DestroyContext();
    return ok;
}

}  // namespace

TEST(FontFile, TheRealFontPasses) {
    const auto font = realFont();
    ASSERT_GT(font.size(), 100000u);
    EXPECT_EQ(fontProblem(font), "");
    EXPECT_TRUE(buildAtlas(font));
}

TEST(FontFile, EachStructuralFaultIsNamed) {
    const auto font = realFont();
    auto problem = [&](auto&& edit) {
        auto copy = font;
        edit(copy);
        return fontProblem(copy);
    };
    EXPECT_NE(fontProblem({}).find("shorter than an sfnt header"), std::string::npos);
    EXPECT_NE(fontProblem(std::vector<unsigned char>(64, 'x')).find("not a TrueType font"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { std::memcpy(d.data(), "ttcf", 4); }).find("collection"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { std::memcpy(d.data(), "OTTO", 4); }).find("CFF"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, 4, 0xFFFF); }).find("table directory runs past"), std::string::npos);
    EXPECT_NE(problem([](auto& d) {
                  put32(d, record(d, "cmap") + 8, std::uint32_t(d.size() - 2));
              }).find("'cmap' runs past the end"),
              std::string::npos);
    EXPECT_NE(problem([](auto& d) { put32(d, record(d, "glyf") + 12, 0xFFFFFFF0u); }).find("'glyf' runs past the end"),
              std::string::npos);  // offset + length overflows 32 bits: checked in 64
    EXPECT_NE(problem([](auto& d) { std::memcpy(&d[record(d, "hmtx")], "hmtX", 4); }).find("no 'hmtx' table"),
              std::string::npos);
    EXPECT_NE(problem([](auto& d) { put32(d, tableOf(d, "head") + 12, 0); }).find("magic"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "head") + 50, 7); }).find("loca format"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "maxp") + 4, 0xFFFF); }).find("too short"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "hhea") + 6, 0x7FFF); }).find("ascender"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "hhea") + 34, 0); }).find("metrics count"), std::string::npos);
    // The last loca entry past the end of glyf.
    EXPECT_NE(problem([](auto& d) {
                  const size_t loca = tableOf(d, "loca"),
                               n = size_t(d[tableOf(d, "maxp") + 4]) << 8 | d[tableOf(d, "maxp") + 5];
                  const bool longFormat = d[tableOf(d, "head") + 51] == 1;
                  if (longFormat)
                      put32(d, loca + 4 * n, 0x7FFFFFFF);
                  else
                      put16(d, loca + 2 * n, 0xFFFF);
              }).find("'loca' table points outside 'glyf'"),
              std::string::npos);
}

TEST(FontFile, GlyphFaultsStbTruetypeWouldAssertOrOverreadOn) {
    const auto font = realFont();
    const size_t head = tableOf(font, "head"), loca = tableOf(font, "loca"), glyf = tableOf(font, "glyf");
    const size_t numGlyphs = size_t(font[tableOf(font, "maxp") + 4]) << 8 | font[tableOf(font, "maxp") + 5];
    const bool longFormat = font[head + 51] == 1;
    auto glyphAt = [&](size_t g) {
        return glyf + (longFormat ? be32(font, loca + 4 * g)
                                  : 2u * (size_t(font[loca + 2 * g]) << 8 | font[loca + 2 * g + 1]));
    };
    auto glyphEnd = [&](size_t g) { return glyphAt(g + 1); };
    // The first composite glyph (numberOfContours == -1).
    size_t composite = 0;
    for (size_t g = 0; g < numGlyphs && !composite; ++g)
        if (glyphEnd(g) > glyphAt(g) && font[glyphAt(g)] == 0xFF && font[glyphAt(g) + 1] == 0xFF) composite = g;
    ASSERT_GT(composite, 0u) << "DejaVu Sans has composite glyphs (accented letters)";
    auto edited = [&](auto&& edit) {
        auto copy = font;
        edit(copy);
        return fontProblem(copy);
    };
    const size_t c = glyphAt(composite);
    EXPECT_NE(edited([&](auto& d) { put16(d, c + 12, unsigned(composite)); }).find("contains itself"),
              std::string::npos);
    EXPECT_NE(edited([&](auto& d) { put16(d, c + 12, 0xFFFE); }).find("does not have"), std::string::npos);
    EXPECT_NE(edited([&](auto& d) { d[c + 11] &= ~2u; }).find("matching points"), std::string::npos);
    EXPECT_NE(edited([&](auto& d) { put16(d, c, 0xFFFE); }).find("negative contour count"), std::string::npos);
    EXPECT_NE(edited([&](auto& d) { put16(d, c + 6, 0x8000); }).find("inverted box"), std::string::npos);
}

TEST(FontFile, ReadingNamesTheFileAndTheFault) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(MATHSYNTH_TEST_OUTPUT_DIR) / "font";
    fs::create_directories(dir);
    auto message = [](const std::string& path) {
        try {
            ms::ui::readFontFile(path);
        } catch (const ms::RuntimeError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    std::ofstream(dir / "text.ttf") << "x\n";
    std::ofstream(dir / "empty.ttf");
    EXPECT_NE(message((dir / "text.ttf").string()).find("bad UI font " + (dir / "text.ttf").string()),
              std::string::npos);
    EXPECT_NE(message((dir / "empty.ttf").string()).find("it is empty"), std::string::npos);
    EXPECT_NE(message(dir.string()).find("it is a folder"), std::string::npos);
    EXPECT_NE(message("/dev/null").find("not a regular file"), std::string::npos);
    EXPECT_NE(message((dir / "missing.ttf").string()).find("UI font not found"), std::string::npos);
    EXPECT_EQ(message(MATHSYNTH_FONT_FILE), "accepted");
}

// In-process fuzz: 300 corrupted copies, each checked and, when accepted, built into an
// atlas as the demo would. A crash or an ImGui assertion kills this test.
TEST(FontFile, CorruptedCopiesAreRefusedOrBuildWithoutACrash) {
    const auto mutants = ms::test::fontMutants(realFont(), 50, 250, 20261216u);
    int refused = 0, built = 0, declined = 0;
    for (const auto& m : mutants) {
        if (!fontProblem(m.bytes).empty()) {
            ++refused;
            continue;
        }
        (buildAtlas(m.bytes) ? built : declined)++;
    }
    std::printf(
        "font fuzz (in process): %zu copies, %d refused by the check, %d built, %d declined by ImGui, 0 crashes\n",
        mutants.size(), refused, built, declined);
    EXPECT_EQ(refused + built + declined, int(mutants.size()));
    EXPECT_GT(refused, 50) << "every truncation at least should be refused";
}

namespace {
// The cmap subtable stb_truetype reads: the last Unicode record (as FontChecker picks it).
size_t chosenSubtable(const std::vector<unsigned char>& d) {
    const size_t cmap = tableOf(d, "cmap");
    const unsigned records = unsigned(d[cmap + 2]) << 8 | d[cmap + 3];
    size_t chosen = 0;
    for (unsigned i = 0; i < records; ++i) {
        const size_t rec = cmap + 4 + 8 * i;
        const unsigned platform = unsigned(d[rec]) << 8 | d[rec + 1], encoding = unsigned(d[rec + 2]) << 8 | d[rec + 3];
        if (platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10))) chosen = cmap + be32(d, rec + 4);
    }
    return chosen;
}
unsigned be16(const std::vector<unsigned char>& d, size_t at) { return unsigned(d[at]) << 8 | d[at + 1]; }

// The real font with printable ASCII unmapped, as in a CJK fallback font such as
// DroidSansFallbackFull: every segment (format 4) or group (format 12) that holds a
// character of U+0021..U+007E is shrunk to its last character, so the file stays well formed.
std::vector<unsigned char> withoutLatin() {
    auto d = realFont();
    const size_t at = chosenSubtable(d);
    if (be16(d, at) == 4) {
        const unsigned seg = be16(d, at + 6) / 2;
        const size_t ends = at + 14, starts = ends + 2 * seg + 2;
        for (unsigned i = 0; i < seg; ++i) {
            const unsigned start = be16(d, starts + 2 * i), end = be16(d, ends + 2 * i);
            if (start <= 0x7E && end >= 0x21 && end != 0xFFFF) {
                put16(d, starts + 2 * i, end);
                // rangeOffset indexes from the segment's start: keep the end's own cell.
                const size_t ranges = starts + 4 * seg;
                const unsigned rangeOffset = be16(d, ranges + 2 * i);
                if (rangeOffset) put16(d, ranges + 2 * i, rangeOffset + 2 * (end - start));
            }
        }
    } else {  // 12
        const std::uint32_t groups = be32(d, at + 12);
        for (std::uint32_t i = 0; i < groups; ++i) {
            const size_t grp = at + 16 + 12 * i;
            const std::uint32_t first = be32(d, grp), last = be32(d, grp + 4);
            if (first <= 0x7E && last >= 0x21) {
                put32(d, grp, last);
                put32(d, grp + 8, be32(d, grp + 8) + (last - first));
            }
        }
    }
    return d;
}
}  // namespace

// Regression: a font with no Latin glyphs was accepted and the panel drew no text.
TEST(FontFile, AFontThatCannotDrawThePanelsCharactersIsRefused) {
    const std::string problem = fontProblem(withoutLatin());
    EXPECT_NE(problem.find("it cannot draw"), std::string::npos) << problem;
    EXPECT_NE(problem.find("('A' U+0041, 'B' U+0042"), std::string::npos) << problem;
    EXPECT_NE(problem.find("…"), std::string::npos) << problem;  // the list is cut
    EXPECT_EQ(problem.find('\n'), std::string::npos);
    namespace fs = std::filesystem;
    const fs::path path = fs::path(MATHSYNTH_TEST_OUTPUT_DIR) / "font" / "no-latin.ttf";
    fs::create_directories(path.parent_path());
    {
        const auto bytes = withoutLatin();
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    try {
        ms::ui::readFontFile(path.string());
        ADD_FAILURE() << "a font without Latin letters was accepted";
    } catch (const ms::RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("bad UI font " + path.string() + ": it cannot draw"), std::string::npos)
            << e.what();
    }
}

// The list of needed characters holds every character the French catalogue and the
// sources' strings use (a translation that adds ≠ must add it to the check).
TEST(FontFile, TheNeededCharactersCoverTheFrenchCatalogue) {
    const auto needed = ms::ui::neededCharacters();
    std::ifstream in(std::string(MATHSYNTH_SOURCE_DIR) + "/po/fr.po");
    std::string po((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(po.size(), 1000u);
    for (size_t i = 0; i < po.size();) {
        const unsigned char c = po[i];
        size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        char32_t cp = len == 1 ? c : c & (0x7F >> len);
        for (size_t k = 1; k < len; ++k) cp = cp << 6 | (po[i + k] & 0x3F);
        if (cp >= 0x20 && cp != 0x7F)
            EXPECT_NE(std::find(needed.begin(), needed.end(), cp), needed.end())
                << "U+" << std::hex << unsigned(cp) << " in po/fr.po";
        i += len;
    }
}
