// The notation test: the slides' symbols that README.md's glossary lists are the ones
// the panels print, in English and in French. Each demo renders the presets tests/docs/notation.txt
// names, offscreen, in each language; its --report's panel_text is the panel's text as drawn.
// Every glossary symbol of the demo must be in it, as a whole symbol, except those listed as
// pending (not printed yet; the test prints whether they show); and
// no old notation listed as absent may be.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "docs_text.hpp"
#include "json_read.hpp"
#include "process.hpp"
#include "test_config.hpp"

namespace fs = std::filesystem;
using namespace ms::test::docs;

namespace {

const char* const kDemos[] = {"homogeneous", "transforms", "projections", "rotations", "lighting", "shading"};

struct NotationData {
    std::map<std::string, std::vector<std::string>> presets;
    std::map<std::string, std::set<std::string>> pending, absent;
};

NotationData readNotationData() {
    NotationData d;
    for (const std::string& line : dataLines(dataFile("notation.txt"))) {
        std::istringstream in(line);
        std::string kind, demo;
        in >> kind >> demo;
        std::string rest;
        std::getline(in, rest);
        rest = collapsed(rest);
        if (demo.empty() || rest.empty())
            throw std::runtime_error("tests/docs/notation.txt: not KIND DEMO ...: " + line);
        if (kind == "presets") {
            std::istringstream names(rest);
            for (std::string p; names >> p;) d.presets[demo].push_back(p);
        } else if (kind == "pending") {
            d.pending[demo].insert(rest);
        } else if (kind == "absent") {
            d.absent[demo].insert(rest);
        } else {
            throw std::runtime_error("tests/docs/notation.txt: unknown kind '" + kind +
                                     "' (allowed: presets, pending, absent)");
        }
    }
    return d;
}

// The panel's text for that preset and language, its lines joined and spaces collapsed.
std::string panelText(const std::string& demo, const std::string& preset, const std::string& lang) {
    const std::string out = ms::test::outputDir("notation/" + demo) + "/" + preset + "." + lang + ".json";
    const ms::test::ProcessResult r =
        ms::test::runProcess({std::string(MATHSYNTH_BIN_DIR) + "/" + demo, "--offscreen", "--size", "960x540", "--lang",
                              lang, "--preset", preset, "--report", out});
    if (r.exitCode != 0)
        throw std::runtime_error(demo + " --preset " + preset + " --lang " + lang + " failed: " + r.err);
    const ms::test::Json report = ms::test::readJsonFile(out);
    std::string text;
    for (const ms::test::Json& line : report["panel_text"].items) text += line.string + "\n";
    return collapsed(text);
}

class Notation : public testing::TestWithParam<const char*> {};

TEST_P(Notation, PanelsPrintTheGlossarySymbols) {
    const std::string demo = GetParam();
    const NotationData data = readNotationData();
    ASSERT_TRUE(data.presets.count(demo)) << "tests/docs/notation.txt has no 'presets " << demo << " ...' line";
    std::vector<std::string> symbols;
    for (const GlossaryRow& row : readGlossary())
        if (row.demo == demo) symbols.insert(symbols.end(), row.symbols.begin(), row.symbols.end());
    ASSERT_FALSE(symbols.empty()) << "README.md's glossary lists no symbol for " << demo;
    const auto pendingOf = data.pending.find(demo);
    const auto absentOf = data.absent.find(demo);
    for (const std::string lang : {"en", "fr"}) {
        std::string text;
        for (const std::string& preset : data.presets.at(demo)) text += panelText(demo, preset, lang) + " ";
        ASSERT_FALSE(text.empty());
        for (const std::string& s : symbols) {
            const bool shown = containsSymbol(text, s);
            if (pendingOf != data.pending.end() && pendingOf->second.count(s)) {
                std::printf("pending %s %s [%s]: %s\n", demo.c_str(), s.c_str(), lang.c_str(),
                            shown ? "now shown: delete its pending line in tests/docs/notation.txt" : "not shown yet");
                continue;
            }
            EXPECT_TRUE(shown) << demo << " [" << lang << "]: the panel does not print the glossary's \"" << s << "\"";
        }
        if (absentOf != data.absent.end())
            for (const std::string& old : absentOf->second)
                EXPECT_EQ(text.find(old), std::string::npos)
                    << demo << " [" << lang << "]: the panel prints \"" << old << "\", not the slides' notation";
    }
}

INSTANTIATE_TEST_SUITE_P(Demos, Notation, testing::ValuesIn(kDemos),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace

// The data itself: the glossary names only the six demos, and every pending line still names a
// glossary symbol (a stale line would silently assert nothing).
TEST(NotationData, GlossaryAndPendingLinesAgree) {
    const std::set<std::string> demos(std::begin(kDemos), std::end(kDemos));
    std::map<std::string, std::set<std::string>> symbols;
    for (const GlossaryRow& row : readGlossary()) {
        EXPECT_TRUE(demos.count(row.demo)) << "README.md's glossary names an unknown demo '" << row.demo << "'";
        EXPECT_FALSE(row.symbols.empty()) << "a glossary row of " << row.demo << " has no `symbol`";
        symbols[row.demo].insert(row.symbols.begin(), row.symbols.end());
    }
    for (const std::string& d : demos) EXPECT_TRUE(symbols.count(d)) << "README.md's glossary has no row for " << d;
    for (const auto& [demo, pending] : readNotationData().pending)
        for (const std::string& s : pending)
            EXPECT_TRUE(symbols[demo].count(s)) << "pending " << demo << " '" << s << "' is not in the glossary";
}

// A whole symbol, not a piece of a word or of a longer symbol.
TEST(NotationData, SymbolsMatchWhole) {
    EXPECT_TRUE(containsSymbol("C_df = C_d · I_d · (n • d)", "d"));
    EXPECT_FALSE(containsSymbol("la direction d'un rayon, dé", "d"));
    EXPECT_FALSE(containsSymbol("C_af = C_d", "C_a"));
    EXPECT_TRUE(containsSymbol("C_af = C_a · I_a", "C_a"));
    EXPECT_FALSE(containsSymbol("éclairé", "r"));
    EXPECT_TRUE(containsSymbol("R_i(α) = [1 0 0 0]", "α"));
    EXPECT_TRUE(containsSymbol("0.038.i − 0.189.j", "i"));
    EXPECT_FALSE(containsSymbol("show_T", "T"));
    EXPECT_TRUE(containsSymbol("q = T·p", "T"));
    EXPECT_FALSE(containsSymbol("", "x"));
}
