// The two languages of the suite, French and English, through GNU gettext.
//
// Source strings are English and marked once:
//   _("text")     translated now, where it is displayed (drawUi, errors, --help);
//   N_("text")    only marked, for a string stored and translated later with tr()
//                 (a table of names); the Param API's label(), help(), group() and
//                 addPreset()'s title, and MATHSYNTH_DEMO's title and summary, are
//                 extraction keywords themselves (see po/CMakeLists.txt), so they
//                 need no marker and are translated when shown: the FR | EN switch
//                 changes them live.
// po/mathsynth.pot is extracted from the sources with xgettext (`cmake --build
// build --target pot`); po/fr.po holds the French; CMake compiles it into
// build/locale/fr/LC_MESSAGES/mathsynth.mo, found through an absolute path fixed at
// configure time (MATHSYNTH_LOCALE_DIR overrides it).
//
// Why the process never needs an fr_FR locale: gettext translates only when the
// LC_MESSAGES locale is not "C", and a fresh minimal Debian generates no fr_FR. So
// LC_MESSAGES alone is set to the built-in C.UTF-8 and the catalog is chosen with
// gettext's own LANGUAGE variable; messages are delivered in UTF-8 whatever LC_CTYPE
// says. LC_NUMERIC is never touched: --set values, JSON and PNG metadata stay
// dot-decimal; the French number format (0,25 ; 0,10) is the formatter's job
// (ui::num, ui::tuple, ui::matrix ask decimalSeparator() and listSeparator()).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>

namespace ms::i18n {

enum class Language { English, French };

// "fr" or "en" (the --lang values, the screenshot metadata).
const char* code(Language lang);
// Parses --lang's value; nullopt for anything but fr|en.
std::optional<Language> parse(const std::string& text);
// What gettext would pick from the environment: LANGUAGE (a colon list, honoured
// only when the locale is not C/POSIX, as gettext does), else LC_ALL, LC_MESSAGES,
// LANG; fr or fr_* gives French, anything else English.
Language fromEnvironment();

// Binds the text domain to localeDir (…/fr/LC_MESSAGES/mathsynth.mo) and selects
// `lang`. Throws RuntimeError when French is asked for and its catalog is missing.
void init(Language lang, const std::string& localeDir);
// Switches the language live (the panel's FR | EN switch).
void select(Language lang);
Language current();
bool french();

// gettext, except that "" stays "" (gettext("") is the catalog's header).
const char* tr(const char* msgid);
std::string tr(const std::string& msgid);

// Fills {1}, {2}, ... in a translated pattern (numbered, so that a translation can
// reorder them): format(_("cannot write {1}: {2}"), {path, why}).
std::string format(const std::string& pattern, std::initializer_list<std::string> args);

// The displayed number format: ',' and " ; " (a narrow no-break space before the
// semicolon) in French, '.' and ", " in English.
char decimalSeparator();
const char* listSeparator();
// `v` with `decimals` digits after the separator, for a sentence in the current language
// ("0.98 s", "0,98 s"): durations and sizes in console lines. Machine-read text never uses it.
std::string decimal(double v, int decimals);

// How many columns `utf8` takes in a terminal: one a character, not a byte ("é" is two bytes,
// one column); combining marks and zero-width characters take none, East Asian wide ones two.
// A byte that is not valid UTF-8 counts one (a terminal shows one replacement character).
std::size_t displayWidth(const std::string& utf8);
// `text` then spaces up to `width` columns (by displayWidth): the columns of --list-params
// and --list-presets stay aligned after "défaut" or a teacher's preset "étape 1".
std::string padRight(const std::string& text, std::size_t width);

}  // namespace ms::i18n

#ifndef _
#define _(text) ::ms::i18n::tr(text)
#endif
#define N_(text) text
