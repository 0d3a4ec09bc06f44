// The UI font check (ui/font_file.hpp): the real font passes, each structural
// fault a crafted font could carry is named, and corrupted copies of the real
// font are either refused or turned into an ImGui atlas without a crash.
#include <gtest/gtest.h>

#include <imgui.h>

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
    EXPECT_NE(problem([](auto& d) { put32(d, record(d, "cmap") + 8, std::uint32_t(d.size() - 2)); }).find("'cmap' runs past the end"),
              std::string::npos);
    EXPECT_NE(problem([](auto& d) { put32(d, record(d, "glyf") + 12, 0xFFFFFFF0u); }).find("'glyf' runs past the end"),
              std::string::npos);  // offset + length overflows 32 bits: checked in 64
    EXPECT_NE(problem([](auto& d) { std::memcpy(&d[record(d, "hmtx")], "hmtX", 4); }).find("no 'hmtx' table"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put32(d, tableOf(d, "head") + 12, 0); }).find("magic"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "head") + 50, 7); }).find("loca format"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "maxp") + 4, 0xFFFF); }).find("too short"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "hhea") + 6, 0x7FFF); }).find("ascender"), std::string::npos);
    EXPECT_NE(problem([](auto& d) { put16(d, tableOf(d, "hhea") + 34, 0); }).find("metrics count"), std::string::npos);
    // The last loca entry past the end of glyf.
    EXPECT_NE(problem([](auto& d) {
                  const size_t loca = tableOf(d, "loca"), n = size_t(d[tableOf(d, "maxp") + 4]) << 8 | d[tableOf(d, "maxp") + 5];
                  const bool longFormat = d[tableOf(d, "head") + 51] == 1;
                  if (longFormat) put32(d, loca + 4 * n, 0x7FFFFFFF);
                  else put16(d, loca + 2 * n, 0xFFFF);
              }).find("'loca' table points outside 'glyf'"),
              std::string::npos);
}

TEST(FontFile, GlyphFaultsStbTruetypeWouldAssertOrOverreadOn) {
    const auto font = realFont();
    const size_t head = tableOf(font, "head"), loca = tableOf(font, "loca"), glyf = tableOf(font, "glyf");
    const size_t numGlyphs = size_t(font[tableOf(font, "maxp") + 4]) << 8 | font[tableOf(font, "maxp") + 5];
    const bool longFormat = font[head + 51] == 1;
    auto glyphAt = [&](size_t g) { return glyf + (longFormat ? be32(font, loca + 4 * g) : 2u * (size_t(font[loca + 2 * g]) << 8 | font[loca + 2 * g + 1])); };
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
    EXPECT_NE(edited([&](auto& d) { put16(d, c + 12, unsigned(composite)); }).find("contains itself"), std::string::npos);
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
    EXPECT_NE(message((dir / "text.ttf").string()).find("bad UI font " + (dir / "text.ttf").string()), std::string::npos);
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
    std::printf("font fuzz (in process): %zu copies, %d refused by the check, %d built, %d declined by ImGui, 0 crashes\n",
                mutants.size(), refused, built, declined);
    EXPECT_EQ(refused + built + declined, int(mutants.size()));
    EXPECT_GT(refused, 50) << "every truncation at least should be refused";
}
