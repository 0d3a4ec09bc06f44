// The native catalogue: GNU gettext (glibc), the catalog chosen by gettext's LANGUAGE variable
// under a messages locale that is not "C" (core/language.hpp says why no fr_FR locale is needed).
#include "core/catalog.hpp"

#include <libintl.h>

#include <clocale>
#include <cstdlib>
#include <filesystem>

#include "core/config.hpp"

// glibc's counter of loaded catalogs: bumping it makes gettext forget the
// translations it cached, as the gettext manual says to do after changing LANGUAGE.
extern "C" int _nl_msg_cat_cntr;

namespace ms::i18n::catalog {

namespace {
constexpr const char* kDomain = "mathsynth";

// gettext honours LANGUAGE only when the LC_MESSAGES locale is not C, and glibc 2.39 and later
// (Debian 13) count C.UTF-8 as C too; a fresh minimal Debian has no other locale. So the build
// copies the C.UTF-8 locale data under a name of its own (LOCALE_DIR/runtime/mathsynth.utf8,
// po/CMakeLists.txt), loaded through LOCPATH for LC_MESSAGES only: a locale that is not "C",
// whose one job is to let LANGUAGE choose the catalog. C.UTF-8 itself is the fallback (enough
// before glibc 2.39).
void setMessagesLocale(const std::string& localeDir) {
    // Beside the catalogs (the build tree, MATHSYNTH_LOCALE_DIR), else the program's own (installed:
    // LIBDIR/mathsynth/locale).
    std::error_code ec;
    std::string own = localeDir + "/runtime";
    if (!std::filesystem::is_directory(own + "/mathsynth.utf8", ec)) own = config::ownLocaleDir();
    if (std::filesystem::is_directory(own + "/mathsynth.utf8", ec)) {
        const char* previous = std::getenv("LOCPATH");
        const std::string saved = previous ? previous : "";
        setenv("LOCPATH", own.c_str(), 1);
        const bool ok = std::setlocale(LC_MESSAGES, "mathsynth.utf8") != nullptr;
        if (previous) setenv("LOCPATH", saved.c_str(), 1);
        else unsetenv("LOCPATH");
        if (ok) return;
    }
    if (!std::setlocale(LC_MESSAGES, "C.UTF-8")) std::setlocale(LC_MESSAGES, "C.utf8");
}
}  // namespace

void open(const std::string& localeDir) {
    setMessagesLocale(localeDir);
    bindtextdomain(kDomain, localeDir.c_str());
    bind_textdomain_codeset(kDomain, "UTF-8");
    textdomain(kDomain);
}

void use(Language lang) {
    setenv("LANGUAGE", code(lang), 1);
    ++_nl_msg_cat_cntr;
}

const char* lookup(const char* msgid) { return gettext(msgid); }

}  // namespace ms::i18n::catalog
