// Reading the docs tests' text files (tests/docs/): whole files, whitespace collapsed, the data
// files' lines, README's glossary table. Shared by docs_test.cpp and notation_test.cpp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ms::test::docs {

// The whole file; throws std::runtime_error naming it when it cannot be read.
std::string readText(const std::filesystem::path& path);
// Runs of spaces, tabs and line breaks become one space; none at either end.
std::string collapsed(const std::string& text);
// The file's lines, without the blank ones and those starting with '#'.
std::vector<std::string> dataLines(const std::filesystem::path& path);
// tests/docs/NAME and the source tree's root.
std::filesystem::path dataFile(const std::string& name);
std::filesystem::path sourceRoot();

// One row of README.md's "## Glossary / Glossaire" table: the demo and its backquoted symbols.
struct GlossaryRow {
    std::string demo;
    std::vector<std::string> symbols;
};
std::vector<GlossaryRow> readGlossary();

// Whether `symbol` occurs in `text` as a whole: where the symbol begins (ends) with a letter,
// digit or '_', the character before (after) it is none of those nor an apostrophe or a letter
// with an accent, so that "d" is not found in "d'un", "dé" or "C_d", nor "C_a" in "C_af".
bool containsSymbol(const std::string& text, const std::string& symbol);

}  // namespace ms::test::docs
