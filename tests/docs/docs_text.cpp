#include "docs_text.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/config.hpp"

namespace ms::test::docs {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string collapsed(const std::string& text) {
    std::string out;
    bool space = false;
    for (const char c : text) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            space = true;
            continue;
        }
        if (space && !out.empty()) out += ' ';
        space = false;
        out += c;
    }
    return out;
}

std::vector<std::string> dataLines(const fs::path& path) {
    std::vector<std::string> lines;
    std::istringstream in(readText(path));
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#' && line.find_first_not_of(" \t\r") != std::string::npos)
            lines.push_back(line);
    return lines;
}

fs::path sourceRoot() { return fs::path(MATHSYNTH_SOURCE_DIR); }
fs::path dataFile(const std::string& name) { return sourceRoot() / "tests" / "docs" / name; }

std::vector<GlossaryRow> readGlossary() {
    std::istringstream in(readText(sourceRoot() / "README.md"));
    std::vector<GlossaryRow> rows;
    bool inSection = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("## ", 0) == 0) inSection = line == "## Glossary / Glossaire";
        if (!inSection || line.rfind("| ", 0) != 0 || line.rfind("| demo ", 0) == 0) continue;
        // | demo | `s1` `s2` | English | français |
        const size_t a = line.find('|', 1), b = a == std::string::npos ? a : line.find('|', a + 1);
        if (b == std::string::npos) throw std::runtime_error("README.md glossary: a row without its columns: " + line);
        GlossaryRow row{collapsed(line.substr(1, a - 1)), {}};
        const std::string cell = line.substr(a + 1, b - a - 1);
        for (size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open + 1)) {
            const size_t close = cell.find('`', open + 1);
            if (close == std::string::npos) throw std::runtime_error("README.md glossary: an unclosed ` in: " + line);
            row.symbols.push_back(cell.substr(open + 1, close - open - 1));
            open = close;
        }
        rows.push_back(row);
    }
    return rows;
}

namespace {
// The code point that starts at text[i] (UTF-8), or the one that ends just before it.
char32_t decodeAt(const std::string& s, size_t i) {
    const auto b = [&](size_t k) { return char32_t(static_cast<unsigned char>(s[k])); };
    const char32_t c = b(i);
    if (c < 0x80) return c;
    if ((c >> 5) == 0x6 && i + 1 < s.size()) return ((c & 0x1F) << 6) | (b(i + 1) & 0x3F);
    if ((c >> 4) == 0xE && i + 2 < s.size()) return ((c & 0x0F) << 12) | ((b(i + 1) & 0x3F) << 6) | (b(i + 2) & 0x3F);
    if ((c >> 3) == 0x1E && i + 3 < s.size())
        return ((c & 0x07) << 18) | ((b(i + 1) & 0x3F) << 12) | ((b(i + 2) & 0x3F) << 6) | (b(i + 3) & 0x3F);
    return c;
}
char32_t before(const std::string& s, size_t i) {
    if (i == 0) return U' ';
    size_t k = i - 1;
    while (k > 0 && (static_cast<unsigned char>(s[k]) & 0xC0) == 0x80) --k;
    return decodeAt(s, k);
}
bool wordLike(char32_t c) {
    if (c < 0x80)
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '\'';
    return c == U'’' || (c >= 0xC0 && c <= 0x24F && c != 0xD7 && c != 0xF7);  // Latin letters with accents (not × ÷)
}
}  // namespace

bool containsSymbol(const std::string& text, const std::string& symbol) {
    if (symbol.empty()) return false;
    const bool wordStart = wordLike(decodeAt(symbol, 0)), wordEnd = wordLike(before(symbol, symbol.size()));
    for (size_t at = text.find(symbol); at != std::string::npos; at = text.find(symbol, at + 1)) {
        const size_t end = at + symbol.size();
        const bool startOk = !wordStart || !wordLike(before(text, at));
        const bool endOk = !wordEnd || end >= text.size() || !wordLike(decodeAt(text, end));
        if (startOk && endOk) return true;
    }
    return false;
}

}  // namespace ms::test::docs
