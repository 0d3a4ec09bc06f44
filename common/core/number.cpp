#include "core/number.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cfloat>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"

namespace ms::num {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Length of the run of digits starting at `i`.
size_t digits(std::string_view s, size_t i) {
    size_t n = 0;
    while (i + n < s.size() && isDigit(s[i + n])) ++n;
    return n;
}

// The grammar (syntax only): a string in it whose value does not fit is
// "out of range", not "not a number".
bool looksLikeReal(std::string_view s) {
    size_t i = 0;
    if (i < s.size() && s[i] == '-') ++i;
    size_t n = digits(s, i);
    if (n == 0) return false;
    i += n;
    if (i < s.size() && s[i] == '.') {
        n = digits(s, i + 1);
        if (n == 0) return false;
        i += 1 + n;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        n = digits(s, i);
        if (n == 0) return false;
        i += n;
    }
    return i == s.size();
}
bool looksLikeInteger(std::string_view s) {
    const size_t i = !s.empty() && s[0] == '-' ? 1 : 0;
    const size_t n = digits(s, i);
    return n > 0 && i + n == s.size();
}
}  // namespace

std::optional<long long> parseInteger(std::string_view s) {
    size_t i = 0;
    if (!looksLikeInteger(s)) return std::nullopt;
    const bool negative = s[0] == '-';
    if (negative) ++i;
    // Accumulate as a negative number: its range holds LLONG_MIN too.
    long long v = 0;
    for (; i < s.size(); ++i) {
        const int d = s[i] - '0';
        if (v < (std::numeric_limits<long long>::min() + d) / 10) return std::nullopt;
        v = v * 10 - d;
    }
    if (!negative) {
        if (v == std::numeric_limits<long long>::min()) return std::nullopt;
        v = -v;
    }
    return v;
}

std::optional<double> parseReal(std::string_view s) {
    if (!looksLikeReal(s)) return std::nullopt;
    // The syntax is checked; from_chars only converts, and unlike strtod it ignores
    // the locale (a French LC_NUMERIC would otherwise want "0,5").
    double d = 0.0;
#if defined(__cpp_lib_to_chars)
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(d)) return std::nullopt;  // 1e400
#else
    // The browser's libc++ (emscripten's) has no floating from_chars; its libc (musl) reads
    // the decimal point whatever the locale, so strtod converts as from_chars would.
    const std::string text(s);
    char* end = nullptr;
    d = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(d)) return std::nullopt;  // 1e400
#endif
    return d;
}

Refusal readReal(std::string_view text, double lo, double hi, double& out) {
    const auto v = parseReal(text);
    if (!v) return looksLikeReal(text) ? Refusal::OutOfRange : Refusal::NotANumber;
    if (*v < lo || *v > hi) return Refusal::OutOfRange;
    out = *v;
    return Refusal::None;
}

Refusal readFloat(std::string_view text, float lo, float hi, float& out) {
    double d = 0.0;
    const Refusal r = readReal(text, -DBL_MAX, DBL_MAX, d);
    if (r != Refusal::None) return r;
    if (std::fabs(d) > double(FLT_MAX)) return Refusal::OutOfRange;  // a float cannot hold it
    // Compared as floats: "0.1" is allowed by a declared minimum of 0.1f.
    const float f = float(d);
    if (f < lo || f > hi) return Refusal::OutOfRange;
    out = f;
    return Refusal::None;
}

Refusal readInteger(std::string_view text, long long lo, long long hi, long long& out) {
    const auto v = parseInteger(text);
    if (!v) return looksLikeInteger(text) ? Refusal::OutOfRange : Refusal::NotAnInteger;
    if (*v < lo || *v > hi) return Refusal::OutOfRange;
    out = *v;
    return Refusal::None;
}

const char* realGrammarHint() { return _("a decimal number such as 0.5, -2 or 1e-3"); }
const char* integerGrammarHint() { return _("a decimal integer such as 16"); }

std::string refusalReason(Refusal r) {
    switch (r) {
        case Refusal::None: return "";
        case Refusal::NotANumber: return i18n::format(_("not a number ({1})"), {realGrammarHint()});
        case Refusal::NotAnInteger: return i18n::format(_("not an integer ({1})"), {integerGrammarHint()});
        case Refusal::OutOfRange: return _("out of range");
    }
    return "";
}

std::string badValueMessage(const std::string& text, const std::string& subject, const std::string& reason,
                            const std::string& allowed) {
    return i18n::format(_("bad value '{1}' for {2}: {3}; allowed: {4}"), {excerpt(text), subject, reason, allowed});
}

void throwIfRefused(Refusal r, const std::string& text, const std::string& subject, const std::string& allowed) {
    if (r != Refusal::None) throw UsageError(badValueMessage(text, subject, refusalReason(r), allowed));
}

namespace {
// "-0.000" → "0.000", "-0" → "0", "x = -0.00 m" → "x = 0.00 m": a minus sign followed by a
// number whose digits are all zeros goes; "-0.001" and "-10" keep theirs.
void dropNegativeZeros(std::string& s) {
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '-' || (i > 0 && isDigit(s[i - 1])) || i + 1 >= s.size() || !(isDigit(s[i + 1]) || s[i + 1] == '.'))
            continue;
        size_t end = i + 1;
        bool zero = true;
        for (; end < s.size() && (isDigit(s[end]) || s[end] == '.'); ++end)
            zero = zero && (s[end] == '0' || s[end] == '.');
        // An exponent makes it another number ("-0e5" stays as printed: no format here writes one).
        if (zero && (end >= s.size() || (s[end] != 'e' && s[end] != 'E'))) s.erase(i, 1);
    }
}
}  // namespace

std::string displayFormatted(const char* printfFormat, double v) {
    char buf[96];
    const int n = std::snprintf(buf, sizeof buf, printfFormat, v);
    std::string s = n < 0 ? std::string() : std::string(buf, std::min<size_t>(size_t(n), sizeof buf - 1));
    dropNegativeZeros(s);
    // The displayed separator is the language's, never the process's LC_NUMERIC (which stays "C").
    for (char& c : s)
        if (c == '.') c = i18n::decimalSeparator();
    return s;
}

std::string displayReal(double v, int decimals) {
    char format[16];
    std::snprintf(format, sizeof format, "%%.%df", std::clamp(decimals, 0, 17));
    return displayFormatted(format, v);
}

long long integerFlag(const std::string& flag, const std::string& text, long long lo, long long hi) {
    const std::optional<long long> n = parseInteger(text);
    if (!n || *n < lo || *n > hi)
        throw UsageError(i18n::format(_("{1} wants a whole number from {2} to {3}, not \"{4}\""),
                                      {flag, std::to_string(lo), std::to_string(hi), text}));
    return *n;
}

}  // namespace ms::num
