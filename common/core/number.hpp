// The one number grammar of the command line: every flag (--size, --time, ...)
// and every parameter (--set NAME=VALUE, presets) is parsed here, nowhere else.
//
//   integer:  -?[0-9]+                               e.g. 16, -3
//   real:     -?[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?   e.g. 0.5, -2, 1e-3, 2.5E+2
//
// Decimal only: no surrounding spaces, no leading '+', no hex (0x10, 0x1p3), no
// inf or nan, nothing after the number. A real must be finite as a double
// (1e400 is refused); an integer is range-checked as a 64-bit value before it is
// narrowed (4294967297 is out of range, it never wraps to 1).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ms::num {

// Syntax only: nullopt when `text` is not in the grammar (or overflows a double / 64 bits).
std::optional<double> parseReal(std::string_view text);
std::optional<long long> parseInteger(std::string_view text);

// What parsing one value gave: its number, or why it was refused.
enum class Refusal { None, NotANumber, NotAnInteger, OutOfRange };

// Parses and range-checks; the result is refusal-free only when lo <= value <= hi.
Refusal readReal(std::string_view text, double lo, double hi, double& out);
Refusal readFloat(std::string_view text, float lo, float hi, float& out);  // range-checked before the narrowing
Refusal readInteger(std::string_view text, long long lo, long long hi, long long& out);

// The one-line messages these refusals become (central, for translation):
//   bad value 'TEXT' for SUBJECT: REASON; allowed: ALLOWED
// `subject` is e.g. "--size" or "parameter 'segments'".
std::string refusalReason(Refusal r);
std::string badValueMessage(const std::string& text, const std::string& subject, const std::string& reason,
                            const std::string& allowed);
// Throws UsageError with badValueMessage when `r` is not Refusal::None.
void throwIfRefused(Refusal r, const std::string& text, const std::string& subject, const std::string& allowed);

// A command-line tool's whole-number flag (`--seed N`, `--jobs N`): the value, or a UsageError
// "FLAG wants a whole number from LO to HI, not "TEXT"" (the checker and the class table share it).
long long integerFlag(const std::string& flag, const std::string& text, long long lo, long long hi);

// The text of a number a person reads (the panel's formulas, matrices, sliders and colour
// fields, the scene's labels): the same digits as printf's, the language's decimal separator
// ('.' in English, ',' in French), and never a negative zero: a value that rounds to zero is
// "0.000", not "-0.000" (a sign that is not there reads as a sign error on a slide). NaN and
// infinities are the caller's to put in words. Machine-read text (--set, metadata, JSON) never
// comes here: it stays dot-decimal.
std::string displayReal(double v, int decimals);
// The same through a printf format that prints one double ("%.3f", "%.1f°"): what an ImGui
// slider with that format would show, under the same two rules.
std::string displayFormatted(const char* printfFormat, double v);

// How the grammar reads in an error message: "a decimal number such as -1.5 or 2e-3".
const char* realGrammarHint();
const char* integerGrammarHint();

}  // namespace ms::num
