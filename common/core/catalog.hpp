// Where the translations come from, behind core/language.cpp: natively GNU gettext (glibc,
// core/catalog_gettext.cpp), in the browser the project's own reader of the same .mo file
// (core/catalog_mo.cpp: musl's gettext in emscripten cannot map a file). Private to core.
#pragma once

#include <string>

#include "core/language.hpp"

namespace ms::i18n::catalog {

// Binds the catalogs of localeDir (…/fr/LC_MESSAGES/mathsynth.mo).
void open(const std::string& localeDir);
// The language lookup() answers in from now on.
void use(Language lang);
// The translation of `msgid` (not empty) in the language in use, or msgid itself.
const char* lookup(const char* msgid);

}  // namespace ms::i18n::catalog
