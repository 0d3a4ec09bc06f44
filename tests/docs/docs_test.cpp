// The chapter pages (docs/NN_topic.md and docs/fr/NN_topic.md, made by ./run docs) against the
// slides' formulas and matrices, listed by hand in tests/docs/slide_formulas.txt: a
// page whose formula block is missing or empty, or lacks one of the slides' lines, fails; so does
// any empty fenced block (what docs/03_projections.md had) and a chapter with no expected lines.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "docs_text.hpp"

namespace fs = std::filesystem;
using namespace ms::test::docs;

namespace {

const char* const kHeadingEn = "## The slides' formulas";
const char* const kHeadingFr = "## Les formules des diapositives";

// chapter (NN_topic) -> the slides' lines its pages must show.
std::map<std::string, std::vector<std::string>> slideFormulas() {
    std::map<std::string, std::vector<std::string>> byChapter;
    for (const std::string& line : dataLines(dataFile("slide_formulas.txt"))) {
        const size_t tab = line.find('\t');
        if (tab == std::string::npos || tab == 0 || tab + 1 >= line.size())
            throw std::runtime_error("tests/docs/slide_formulas.txt: not CHAPTER<TAB>LINE: " + line);
        byChapter[line.substr(0, tab)].push_back(collapsed(line.substr(tab + 1)));
    }
    return byChapter;
}

// The chapters that have a page: docs/NN_topic.md.
std::set<std::string> chapterPages() {
    std::set<std::string> chapters;
    const std::regex page("[0-9][0-9]_[a-z_]+\\.md");
    for (const auto& entry : fs::directory_iterator(sourceRoot() / "docs"))
        if (std::regex_match(entry.path().filename().string(), page)) chapters.insert(entry.path().stem().string());
    return chapters;
}

struct Block {
    bool found = false;
    std::string text;  // the lines between the fences
};

// The fenced block that follows `heading` (only blank lines or prose between them).
Block formulaBlock(const std::string& page, const std::string& heading) {
    Block b;
    std::istringstream in(page);
    bool afterHeading = false, inside = false;
    for (std::string line; std::getline(in, line);) {
        if (inside) {
            if (line.rfind("```", 0) == 0) return b;
            b.text += line + "\n";
        } else if (line == heading) {
            afterHeading = true;
        } else if (afterHeading && line.rfind("```", 0) == 0) {
            inside = b.found = true;
        } else if (afterHeading && line.rfind("#", 0) == 0) {
            return b;  // the next section came before any block
        }
    }
    b.found = b.found && !inside;  // an unclosed block is no block
    return b;
}

// Fenced blocks with nothing but blank lines inside.
int emptyBlocks(const std::string& page) {
    std::istringstream in(page);
    int empty = 0;
    bool inside = false, content = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("```", 0) == 0) {
            if (inside && !content) ++empty;
            inside = !inside;
            content = false;
        } else if (inside && line.find_first_not_of(" \t\r") != std::string::npos) {
            content = true;
        }
    }
    return empty;
}

void checkPages(const fs::path& folder, const std::string& heading) {
    const auto expected = slideFormulas();
    for (const std::string& chapter : chapterPages()) {
        const fs::path path = folder / (chapter + ".md");
        SCOPED_TRACE(path.string());
        const std::string page = readText(path);
        EXPECT_EQ(emptyBlocks(page), 0) << path << " has an empty ``` block";
        const Block block = formulaBlock(page, heading);
        if (!block.found) {
            ADD_FAILURE() << path << " has no \"" << heading << "\" section with a ``` block (run ./run docs)";
            continue;
        }
        EXPECT_FALSE(collapsed(block.text).empty()) << path << ": the formula block is empty";
        const std::string formulas = collapsed(block.text);
        const auto it = expected.find(chapter);
        if (it == expected.end()) {
            ADD_FAILURE() << chapter << " has no line in tests/docs/slide_formulas.txt";
            continue;
        }
        for (const std::string& line : it->second)
            EXPECT_NE(formulas.find(line), std::string::npos)
                << path << ": the formula block lacks the slide's \"" << line << "\"";
    }
}

}  // namespace

TEST(DocsPages, EnglishShowTheSlidesFormulas) { checkPages(sourceRoot() / "docs", kHeadingEn); }

TEST(DocsPages, FrenchShowTheSlidesFormulas) { checkPages(sourceRoot() / "docs" / "fr", kHeadingFr); }

// One source for both languages: the French block is the English one, line for line.
TEST(DocsPages, BothLanguagesShowTheSameFormulas) {
    for (const std::string& chapter : chapterPages()) {
        const Block en = formulaBlock(readText(sourceRoot() / "docs" / (chapter + ".md")), kHeadingEn);
        const Block fr = formulaBlock(readText(sourceRoot() / "docs" / "fr" / (chapter + ".md")), kHeadingFr);
        EXPECT_TRUE(en.found && fr.found) << chapter;
        EXPECT_EQ(en.text, fr.text) << chapter << ": the English and French pages show different formulas";
    }
}

// Every chapter the data lists has its two pages, and the six chapters are all there.
TEST(DocsPages, EveryListedChapterHasItsPages) {
    const std::set<std::string> pages = chapterPages();
    EXPECT_EQ(pages.size(), 6u) << "the course has six chapter pages in docs/";
    for (const auto& [chapter, lines] : slideFormulas()) {
        EXPECT_TRUE(pages.count(chapter))
            << "tests/docs/slide_formulas.txt names " << chapter << ", which has no docs/" << chapter << ".md";
        EXPECT_TRUE(fs::is_regular_file(sourceRoot() / "docs" / "fr" / (chapter + ".md")))
            << chapter << " has no French page";
        EXPECT_FALSE(lines.empty());
    }
}

// The checks themselves, on made-up pages: what the old generator wrote fails.
TEST(DocsPages, TheChecksSeeAnEmptyOrMissingBlock) {
    EXPECT_EQ(emptyBlocks("# t\n\n```\n```\n"), 1);
    EXPECT_EQ(emptyBlocks("```\nM = [1 0; 0 1]\n```\n"), 0);
    EXPECT_FALSE(formulaBlock("# t\n\n## Les formules des diapositives\n\n## Next\n```\nx\n```\n", kHeadingFr).found);
    const Block b = formulaBlock("## The slides' formulas\n\nprose\n\n```\nq = T·p\n```\n", kHeadingEn);
    EXPECT_TRUE(b.found);
    EXPECT_EQ(collapsed(b.text), "q = T·p");
    EXPECT_FALSE(formulaBlock("## The slides' formulas\n\n```\nq = T·p\n", kHeadingEn).found);
}

// README's "Code names" table: one name per quantity from the slider to the uniform. Each row's
// parameter is declared by each of its demos, its C++ name is in their sources (or common/math),
// its uniform is declared in their shaders (or shaders/common) and set from C++; the last
// column's names are no uniform of those demos (rotations' cofactor once was `normalMatrix`).
namespace {
struct CodeNameRow {
    std::vector<std::string> demos, parameter, cpp, uniform, never;
    std::string line;
};

std::vector<std::string> backquoted(const std::string& cell) {
    std::vector<std::string> names;
    for (size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open + 1)) {
        const size_t close = cell.find('`', open + 1);
        if (close == std::string::npos) throw std::runtime_error("README.md code names: an unclosed ` in: " + cell);
        names.push_back(cell.substr(open + 1, close - open - 1));
        open = close;
    }
    return names;
}

std::vector<CodeNameRow> codeNames() {
    std::istringstream in(readText(sourceRoot() / "README.md"));
    std::vector<CodeNameRow> rows;
    bool inSection = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("## ", 0) == 0) inSection = line == "## Code names / Noms dans le code";
        if (!inSection || line.rfind("| `", 0) != 0) continue;
        std::vector<std::string> cells;
        for (size_t at = 1, bar; (bar = line.find('|', at)) != std::string::npos; at = bar + 1)
            cells.push_back(line.substr(at, bar - at));
        if (cells.size() != 6) throw std::runtime_error("README.md code names: not 6 columns: " + line);
        rows.push_back({backquoted(cells[0]), backquoted(cells[2]), backquoted(cells[3]), backquoted(cells[4]),
                        backquoted(cells[5]), line});
    }
    return rows;
}

// The text of every file under `dir` whose name ends with one of `exts`.
std::string filesText(const fs::path& dir, std::initializer_list<const char*> exts) {
    std::string all;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        for (const char* x : exts)
            if (e.is_regular_file() && ext == x) all += readText(e.path()) + "\n";
    }
    return all;
}

// demos/NN_topic for a demo id ("rotations" -> demos/04_rotations).
std::string topicOf(const std::string& demo) {
    for (const auto& e : fs::directory_iterator(sourceRoot() / "demos")) {
        const std::string name = e.path().filename().string();
        if (name.size() > demo.size() + 1 &&
            name.compare(name.size() - demo.size() - 1, std::string::npos, "_" + demo) == 0)
            return name;
    }
    throw std::runtime_error("README.md code names: no demos/NN_" + demo);
}

bool hasWord(const std::string& text, const std::string& word) {
    return std::regex_search(text, std::regex("(^|[^A-Za-z0-9_])" + std::regex_replace(word, std::regex("[.]"), "\\.") +
                                              "($|[^A-Za-z0-9_])"));
}

// `material.shininess` is declared as the field `shininess` of a uniform struct `material`.
bool declaresUniform(const std::string& glsl, const std::string& name) {
    const size_t dot = name.find('.');
    if (dot == std::string::npos)
        return std::regex_search(glsl, std::regex("uniform\\s+\\w+\\s+" + name + "\\s*[;\\[]"));
    return std::regex_search(glsl, std::regex("uniform\\s+\\w+\\s+" + name.substr(0, dot) + "\\s*;")) &&
           std::regex_search(glsl, std::regex("\\n\\s*\\w+\\s+" + name.substr(dot + 1) + "\\s*;"));
}
}  // namespace

TEST(CodeNames, EveryRowIsTheNameTheCodeUses) {
    const std::vector<CodeNameRow> rows = codeNames();
    ASSERT_GE(rows.size(), 5u) << "README.md's \"## Code names / Noms dans le code\" table is missing";
    const std::string common = filesText(sourceRoot() / "common", {".cpp", ".hpp"});
    const std::string commonGlsl = filesText(sourceRoot() / "shaders" / "common", {".glsl", ".vert", ".frag"});
    for (const CodeNameRow& row : rows) {
        ASSERT_FALSE(row.demos.empty()) << row.line;
        for (const std::string& demo : row.demos) {
            const std::string topic = topicOf(demo);
            const std::string cpp = filesText(sourceRoot() / "demos" / topic, {".cpp", ".hpp"});
            const std::string glsl =
                filesText(sourceRoot() / "shaders" / topic, {".glsl", ".vert", ".frag"}) + commonGlsl;
            for (const std::string& p : row.parameter)
                EXPECT_TRUE(std::regex_search(cpp, std::regex("add\\w+\\(\\s*\"" + p + "\"")))
                    << demo << " declares no parameter '" << p << "': " << row.line;
            for (const std::string& c : row.cpp)
                EXPECT_TRUE(hasWord(cpp, c) || hasWord(common, c))
                    << demo << ": no C++ name '" << c << "': " << row.line;
            for (const std::string& u : row.uniform) {
                EXPECT_TRUE(declaresUniform(glsl, u))
                    << demo << "'s shaders declare no uniform '" << u << "': " << row.line;
                EXPECT_TRUE(cpp.find("set(\"" + u + "\"") != std::string::npos ||
                            common.find("set(\"" + u + "\"") != std::string::npos)
                    << "no C++ sets the uniform '" << u << "' for " << demo << ": " << row.line;
            }
            for (const std::string& n : row.never) {
                EXPECT_FALSE(declaresUniform(glsl, n))
                    << demo << "'s shaders still declare the uniform '" << n << "': " << row.line;
                EXPECT_EQ(cpp.find("set(\"" + n + "\""), std::string::npos)
                    << demo << " still sets a uniform '" << n << "': " << row.line;
            }
        }
    }
}

// The check itself sees a wrong name: a cofactor uploaded as normalMatrix, a shininess called alpha.
TEST(CodeNames, TheCheckSeesAForbiddenUniform) {
    EXPECT_TRUE(declaresUniform("uniform mat3 normalMatrix;  // cofactor", "normalMatrix"));
    EXPECT_FALSE(declaresUniform("uniform mat3 cofactor;", "normalMatrix"));
    EXPECT_TRUE(
        declaresUniform("struct Material {\n    float alpha;\n};\nuniform Material material;\n", "material.alpha"));
    EXPECT_FALSE(
        declaresUniform("struct Material {\n    float shininess;\n};\nuniform Material material;\n", "material.alpha"));
    EXPECT_TRUE(hasWord("x = material_.shininess;", "shininess"));
    EXPECT_FALSE(hasWord("x = shininessScale;", "shininess"));
}

// The code's lines stay within .clang-format's ColumnLimit (120), counted in characters as the
// editor shows them (UTF-8 code points: « · — » are one each), in every C++ and GLSL file.
namespace {

size_t codePoints(const std::string& line) {
    size_t n = 0;
    for (unsigned char c : line) n += (c & 0xC0) != 0x80;
    return n;
}

// "path:line" of every line of every C++ and GLSL file for which `wanted(path, line)` is true.
std::vector<std::string> codeLines(const fs::path& root,
                                   const std::function<bool(const fs::path&, const std::string&)>& wanted) {
    std::vector<std::string> found;
    const std::set<std::string> code = {".cpp", ".hpp", ".h", ".glsl"};
    for (const char* dir : {"common", "demos", "exercises", "chooser", "shaders", "tests", "tools"}) {
        if (!fs::is_directory(root / dir)) continue;
        for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
            if (!e.is_regular_file() || !code.count(e.path().extension().string())) continue;
            const fs::path relative = fs::relative(e.path(), root);
            std::ifstream in(e.path());
            std::string line;
            for (int n = 1; std::getline(in, line); ++n)
                if (wanted(relative, line)) found.push_back(relative.string() + ":" + std::to_string(n));
        }
    }
    return found;
}

std::vector<std::string> linesOver(const fs::path& root, size_t limit) {
    return codeLines(root, [&](const fs::path&, const std::string& line) { return codePoints(line) > limit; });
}

}  // namespace

TEST(CodeStyle, EveryLineIsAtMost120Characters) {
    const std::vector<std::string> over = linesOver(sourceRoot(), 120);
    std::string list;
    for (const std::string& where : over) list += "\n  " + where;
    EXPECT_TRUE(over.empty()) << over.size() << " lines over 120 characters (.clang-format's ColumnLimit):" << list;
}

// Every clear of a depth buffer clears its stencil too, though nothing uses the stencil: the
// depth buffers are 24-bit depth packed with 8 bits of stencil, and a depth cleared alone is a
// read, a mask and a write of every pixel that keeps the stencil, where both are one plain fill
// (on llvmpipe, a tenth of a full-screen frame's CPU time: docs/speed.md).
TEST(CodeStyle, EveryDepthClearClearsTheStencilToo) {
    const std::vector<std::string> partial = codeLines(sourceRoot(), [](const fs::path& file, const std::string& line) {
        const size_t code = line.find_first_not_of(" \t");
        return file.filename() != "docs_test.cpp" && code != std::string::npos && line.compare(code, 2, "//") != 0 &&
               line.find("lear") != std::string::npos && line.find("GL_DEPTH_BUFFER_BIT") != std::string::npos &&
               line.find("GL_STENCIL_BUFFER_BIT") == std::string::npos;
    });
    std::string list;
    for (const std::string& where : partial) list += "\n  " + where;
    EXPECT_TRUE(partial.empty()) << partial.size() << " depth clears without GL_STENCIL_BUFFER_BIT:" << list;
}

TEST(CodeStyle, TheCheckCountsCharactersNotBytes) {
    EXPECT_EQ(codePoints("abc"), 3u);
    EXPECT_EQ(codePoints("« α·β — γ »"), 11u);  // 2-byte and 3-byte characters, one each
    EXPECT_EQ(codePoints(std::string(121, 'x')), 121u);
}
