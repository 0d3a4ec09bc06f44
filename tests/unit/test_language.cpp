// French and English: the language chosen as gettext would, the French catalog
// looked up through gettext, the displayed number format, and every displayed
// string (each msgid and msgstr of po/fr.po) within the UI font's loaded glyphs.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "ui/ui_layer.hpp"
#include "ui/widgets.hpp"
#include "test_config.hpp"

using namespace ms;
using i18n::Language;

namespace {

// Sets the four variables gettext reads ("" unsets), restoring them afterwards.
class Env {
public:
    Env(const char* language, const char* lcAll, const char* lcMessages, const char* lang) {
        const char* values[] = {language, lcAll, lcMessages, lang};
        for (int i = 0; i < 4; ++i) {
            const char* old = std::getenv(kNames[i]);
            saved_[i] = old ? std::optional<std::string>(old) : std::nullopt;
            if (*values[i]) setenv(kNames[i], values[i], 1);
            else unsetenv(kNames[i]);
        }
    }
    ~Env() {
        for (int i = 0; i < 4; ++i) {
            if (saved_[i]) setenv(kNames[i], saved_[i]->c_str(), 1);
            else unsetenv(kNames[i]);
        }
    }

private:
    static constexpr const char* kNames[4] = {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"};
    std::optional<std::string> saved_[4];
};

// Selects a language for one test and goes back to English after it.
struct Speak {
    explicit Speak(Language l) { i18n::init(l, MATHSYNTH_LOCALE_DIR); }
    ~Speak() { i18n::select(Language::English); }
};

// The strings of a .po file, msgids and msgstrs alike, C escapes undone.
std::vector<std::string> poStrings(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    std::string line, current;
    bool open = false;
    auto unquote = [](const std::string& q) {
        std::string s;
        for (size_t i = 1; i + 1 < q.size(); ++i) {
            if (q[i] == '\\' && i + 2 < q.size()) {
                const char e = q[++i];
                s += e == 'n' ? '\n' : e == 't' ? '\t' : e;
            } else {
                s += q[i];
            }
        }
        return s;
    };
    auto flush = [&]() {
        if (open && !current.empty()) out.push_back(current);
        current.clear();
        open = false;
    };
    while (std::getline(in, line)) {
        if (line.rfind("msgid ", 0) == 0 || line.rfind("msgstr ", 0) == 0) {
            flush();
            open = true;
            current = unquote(line.substr(line.find('"')));
        } else if (open && !line.empty() && line[0] == '"') {
            current += unquote(line);
        } else {
            flush();
        }
    }
    flush();
    return out;
}

// UTF-8 to code points; 0xFFFD for a malformed sequence.
std::vector<unsigned> codePoints(const std::string& s) {
    std::vector<unsigned> cps;
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (n == 0 || i + size_t(n) > s.size()) {
            cps.push_back(0xFFFD);
            ++i;
            continue;
        }
        unsigned cp = n == 1 ? c : c & (0xFF >> (n + 1));
        for (int k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + size_t(k)]) & 0x3F);
        cps.push_back(cp);
        i += size_t(n);
    }
    return cps;
}

}  // namespace

TEST(Language, FromTheEnvironmentAsGettextDoes) {
    EXPECT_EQ((Env("", "", "", "fr_FR.UTF-8"), i18n::fromEnvironment()), Language::French);
    EXPECT_EQ((Env("", "", "", "fr_CA.UTF-8"), i18n::fromEnvironment()), Language::French);
    EXPECT_EQ((Env("", "", "", "en_GB.UTF-8"), i18n::fromEnvironment()), Language::English);
    EXPECT_EQ((Env("", "", "", "de_DE.UTF-8"), i18n::fromEnvironment()), Language::English);
    EXPECT_EQ((Env("", "", "", ""), i18n::fromEnvironment()), Language::English);
    // LC_ALL wins over LC_MESSAGES, which wins over LANG.
    EXPECT_EQ((Env("", "en_US.UTF-8", "fr_FR.UTF-8", "fr_FR.UTF-8"), i18n::fromEnvironment()), Language::English);
    EXPECT_EQ((Env("", "", "fr_FR.UTF-8", "en_US.UTF-8"), i18n::fromEnvironment()), Language::French);
    // LANGUAGE is a priority list, first over the others...
    EXPECT_EQ((Env("fr:en", "", "", "en_US.UTF-8"), i18n::fromEnvironment()), Language::French);
    EXPECT_EQ((Env("de:fr", "", "", "en_US.UTF-8"), i18n::fromEnvironment()), Language::French);
    EXPECT_EQ((Env("en", "", "", "fr_FR.UTF-8"), i18n::fromEnvironment()), Language::English);
    // ...but gettext ignores it when the locale is C.
    EXPECT_EQ((Env("fr", "", "", "C"), i18n::fromEnvironment()), Language::English);
    EXPECT_EQ((Env("fr", "", "", ""), i18n::fromEnvironment()), Language::English);
    EXPECT_EQ((Env("fr", "", "", "C.UTF-8"), i18n::fromEnvironment()), Language::French);
}

TEST(Language, ParsesOnlyFrAndEn) {
    EXPECT_EQ(i18n::parse("fr"), Language::French);
    EXPECT_EQ(i18n::parse("en"), Language::English);
    EXPECT_FALSE(i18n::parse("FR"));
    EXPECT_FALSE(i18n::parse("fr_FR"));
    EXPECT_FALSE(i18n::parse(""));
}

TEST(Language, GettextFindsTheFrenchCatalogWithoutAnFrenchLocale) {
    // This process never calls setlocale for fr_FR (the test machine has none generated).
    Speak fr(Language::French);
    EXPECT_STREQ(_("Mathematics"), "Mathématiques");
    EXPECT_EQ(i18n::tr(std::string("Parameters")), "Paramètres");
    EXPECT_STREQ(_(""), "");
    i18n::select(Language::English);  // live, as the panel's switch does
    EXPECT_STREQ(_("Mathematics"), "Mathematics");
    i18n::select(Language::French);
    EXPECT_STREQ(_("Mathematics"), "Mathématiques");
}

TEST(Language, TheCourseTermsAreTheSlides) {
    Speak fr(Language::French);
    EXPECT_STREQ(_("Homogeneous coordinates"), "Coordonnées homogènes");
    EXPECT_STREQ(_("homothety"), "homothétie");
    EXPECT_STREQ(_("anisotropic dilation"), "dilatation anisotropique");
    EXPECT_STREQ(_("The illumination model"), "Calcul d'illumination");
    EXPECT_STREQ(_("Euler / Cardan angles"), "Les angles d'Euler ou de Cardan");
    EXPECT_STREQ(_("Axis-angle"), "Le format axe-angle");
    EXPECT_STREQ(_("Rotation matrix"), "Les matrices de rotation");
    EXPECT_STREQ(_("point"), "ponctuelle");
    EXPECT_STREQ(_("directional"), "directionnelle");
    EXPECT_STREQ(_("α, the object's shininess (« brillance de l'objet »)"), "α, «\u202fbrillance de l'objet\u202f»");
    // Chapter 3.2's groupings and its « source » (lighting's panel and parameter labels).
    EXPECT_STREQ(_("Common properties (object and light source)"), "Propriétés communes (objet et source de lumière)");
    EXPECT_STREQ(_("Intrinsic to the objects"), "Propriétés intrinsèques aux objets");
    EXPECT_STREQ(_("Properties of the surrounding light"), "Propriétés propres à la lumière environnante");
    EXPECT_STREQ(_("light 1: type"), "source 1\u202f: type");
    EXPECT_STREQ(_("light 4: I_a"), "source 4\u202f: I_a");
}

TEST(Language, AMissingCatalogIsAnError) {
    EXPECT_THROW(i18n::init(Language::French, "/nonexistent/locale"), RuntimeError);
    EXPECT_NO_THROW(i18n::init(Language::English, "/nonexistent/locale"));  // English is the source
    i18n::init(Language::English, MATHSYNTH_LOCALE_DIR);
}

TEST(Language, FormatFillsNumberedPlaceholders) {
    EXPECT_EQ(i18n::format("{2} then {1}", {"a", "b"}), "b then a");
    EXPECT_EQ(i18n::format("{1}{1} {3} {x} {}", {"z", "y"}), "zz {3} {x} {}");
}

TEST(Language, NumbersAsFrenchMathematicsWritesThem) {
    EXPECT_EQ(ui::num(0.25f), "0.25");
    EXPECT_EQ(ui::tuple(glm::vec3(0.25f, 0.1f, 0.1f)), "(0.25, 0.10, 0.10)");
    {
        Speak fr(Language::French);
        EXPECT_EQ(ui::num(0.25f), "0,25");
        EXPECT_EQ(ui::num(-0.001f), "0,00");  // no "-0,00"
        EXPECT_EQ(ui::tuple(glm::vec3(0.25f, 0.1f, 0.1f)), "(0,25\u202F; 0,10\u202F; 0,10)");
        EXPECT_EQ(ui::tuple(glm::vec4(1, 2, 3, 1), 0), "(1, 2, 3, 1)");  // integers: the slides' commas
        EXPECT_EQ(ui::list({"1,5", "2"}), "(1,5\u202F; 2)");
    }
    EXPECT_EQ(ui::num(0.25f), "0.25");
}

// --list-presets and --list-params pad by the columns a terminal shows, not by bytes.
TEST(Language, DisplayWidthCountsCharactersNotBytes) {
    EXPECT_EQ(i18n::displayWidth("etape"), 5u);
    EXPECT_EQ(i18n::displayWidth("étape"), 5u);          // é: two bytes, one column
    EXPECT_EQ(i18n::displayWidth("ÉÇÀœ→∞"), 6u);         // two- and three-byte sequences
    EXPECT_EQ(i18n::displayWidth("e\u0301tape"), 5u);   // a combining accent takes no column
    EXPECT_EQ(i18n::displayWidth("\xC3"), 1u);           // a cut sequence: one replacement character
    EXPECT_EQ(i18n::padRight("défaut", 8), "défaut  ");
    EXPECT_EQ(i18n::padRight("défaut", 3), "défaut");
}

TEST(Language, EveryDisplayedStringIsInTheFontsGlyphs) {
    const std::vector<std::string> strings = poStrings(std::string(MATHSYNTH_SOURCE_DIR) + "/po/fr.po");
    ASSERT_GT(strings.size(), 400u);
    ImFontAtlas atlas;
    ImFont* font = atlas.AddFontFromFileTTF(MATHSYNTH_FONT_FILE, 16.0f, nullptr, ui::glyphRanges());
    ASSERT_NE(font, nullptr);
    ASSERT_TRUE(atlas.Build());
    int checked = 0;
    for (const std::string& s : strings) {
        if (s.rfind("Project-Id-Version", 0) == 0) continue;  // the catalog's header
        for (const unsigned cp : codePoints(s)) {
            if (cp == '\n') continue;
            ++checked;
            // In the loaded ranges and drawn by the font: ImGui would draw '?' otherwise.
            const ImFontGlyph* g = cp <= 0xFFFF ? font->FindGlyphNoFallback(ImWchar(cp)) : nullptr;
            EXPECT_NE(g, nullptr) << "U+" << std::hex << std::uppercase << cp << " in \"" << s
                                  << "\" is not in the UI font's glyphs";
        }
    }
    EXPECT_GT(checked, 10000);
    for (const unsigned cp :
         {0xE9u, 0xE8u, 0xEAu, 0xE0u, 0xE7u, 0xF9u, 0xEEu, 0xF4u, 0x153u, 0x152u, 0xABu, 0xBBu, 0x202Fu, 0xA0u})
        EXPECT_NE(font->FindGlyphNoFallback(ImWchar(cp)), nullptr) << "U+" << std::hex << cp;
}
