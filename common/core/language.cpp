#include "core/language.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/catalog.hpp"
#include "core/errors.hpp"

namespace ms::i18n {

namespace {
// The one piece of process state here mirrors gettext's own (process-wide) state.
Language gCurrent = Language::English;

bool isFrench(const std::string& name) {
    return name == "fr" || name.rfind("fr_", 0) == 0 || name.rfind("fr.", 0) == 0 || name.rfind("fr@", 0) == 0;
}
bool isEnglish(const std::string& name) {
    return name == "en" || name.rfind("en_", 0) == 0 || name.rfind("en.", 0) == 0 || name.rfind("en@", 0) == 0;
}

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}
}  // namespace

const char* code(Language lang) { return lang == Language::French ? "fr" : "en"; }

std::optional<Language> parse(const std::string& text) {
    if (text == "fr") return Language::French;
    if (text == "en") return Language::English;
    return std::nullopt;
}

Language fromEnvironment() {
    std::string locale = env("LC_ALL");
    if (locale.empty()) locale = env("LC_MESSAGES");
    if (locale.empty()) locale = env("LANG");
    if (locale.empty() || locale == "C" || locale == "POSIX")
        return Language::English;  // gettext ignores LANGUAGE then
    // LANGUAGE is a priority list: the first entry we have a catalog for wins (English is the source).
    std::istringstream list(env("LANGUAGE"));
    for (std::string entry; std::getline(list, entry, ':');) {
        if (isFrench(entry)) return Language::French;
        if (isEnglish(entry)) return Language::English;
    }
    return isFrench(locale) ? Language::French : Language::English;
}

void init(Language lang, const std::string& localeDir) {
    const std::filesystem::path mo = std::filesystem::path(localeDir) / "fr" / "LC_MESSAGES" / "mathsynth.mo";
    std::error_code ec;
    if (lang == Language::French && !std::filesystem::is_regular_file(mo, ec))
        throw RuntimeError(
            "French catalog not found: " + mo.string() +
            " (build the project, or point MATHSYNTH_LOCALE_DIR at a folder with fr/LC_MESSAGES/mathsynth.mo)");
    catalog::open(localeDir);
    select(lang);
}

void select(Language lang) {
    gCurrent = lang;
    catalog::use(lang);
}

Language current() { return gCurrent; }
bool french() { return gCurrent == Language::French; }

const char* tr(const char* msgid) { return msgid && *msgid ? catalog::lookup(msgid) : ""; }
std::string tr(const std::string& msgid) { return msgid.empty() ? msgid : std::string(catalog::lookup(msgid.c_str())); }

std::string format(const std::string& pattern, std::initializer_list<std::string> args) {
    std::string out;
    for (size_t i = 0; i < pattern.size(); ++i) {
        const size_t close = pattern[i] == '{' ? pattern.find('}', i) : std::string::npos;
        if (close != std::string::npos && close > i + 1 && pattern.find_first_not_of("0123456789", i + 1) == close) {
            const size_t n = std::stoul(pattern.substr(i + 1, close - i - 1));
            if (n >= 1 && n <= args.size()) {
                out += *(args.begin() + (n - 1));
                i = close;
                continue;
            }
        }
        out += pattern[i];
    }
    return out;
}

char decimalSeparator() { return french() ? ',' : '.'; }
const char* listSeparator() { return french() ? "\u202F; " : ", "; }

namespace {
// The columns of code point `c` (wcwidth's rules for the ranges a course's text can hold).
std::size_t columnsOf(char32_t c) {
    if ((c >= 0x0300 && c <= 0x036F) || (c >= 0x200B && c <= 0x200F) || c == 0xFEFF || (c >= 0xFE00 && c <= 0xFE0F))
        return 0;
    if ((c >= 0x1100 && c <= 0x115F) || (c >= 0x2E80 && c <= 0xA4CF) || (c >= 0xAC00 && c <= 0xD7A3) ||
        (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFE30 && c <= 0xFE4F) || (c >= 0xFF00 && c <= 0xFF60) ||
        (c >= 0xFFE0 && c <= 0xFFE6) || (c >= 0x1F300 && c <= 0x1F64F) || (c >= 0x1F900 && c <= 0x1F9FF) ||
        (c >= 0x20000 && c <= 0x3FFFD))
        return 2;
    return 1;
}
}  // namespace

std::size_t displayWidth(const std::string& s) {
    std::size_t width = 0;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char b = static_cast<unsigned char>(s[i]);
        const std::size_t n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
        bool valid = n > 0 && i + n <= s.size();
        char32_t c = n == 1 ? b : n == 2 ? (b & 0x1F) : n == 3 ? (b & 0x0F) : (b & 0x07);
        for (std::size_t k = 1; valid && k < n; ++k) {
            const unsigned char t = static_cast<unsigned char>(s[i + k]);
            valid = (t & 0xC0) == 0x80;
            c = (c << 6) | (t & 0x3F);
        }
        if (!valid) {
            ++width;  // one replacement character
            ++i;
            continue;
        }
        width += b < 0x20 || b == 0x7F ? 0 : columnsOf(c);
        i += n;
    }
    return width;
}

std::string padRight(const std::string& text, std::size_t width) {
    const std::size_t w = displayWidth(text);
    return w >= width ? text : text + std::string(width - w, ' ');
}

std::string decimal(double v, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    for (char* c = text; *c; ++c)
        if (*c == '.') *c = decimalSeparator();
    return text;
}

}  // namespace ms::i18n
