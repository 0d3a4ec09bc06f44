// The browser's catalogue: the same fr/LC_MESSAGES/mathsynth.mo that gettext reads natively,
// read here into a table (emscripten's musl gettext cannot map the file: its mmap is not implemented there).
// The GNU .mo layout: a magic number (which also gives the byte order), the count N, the
// offsets of two tables of N (length, offset) pairs, the msgids sorted and their translations.
#include "core/catalog.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>

#include "core/errors.hpp"
#include "core/read_file.hpp"

namespace ms::i18n::catalog {

namespace {
constexpr std::uint64_t kMaxCatalogBytes = 16u << 20;  // the French catalogue is ~0.2 MB

struct Catalog {
    std::string dir;
    std::unordered_map<std::string, std::string> french;
    bool frenchRead = false;
    Language lang = Language::English;
};
// The one piece of process state, as gettext's own is process-wide.
Catalog gCatalog;

std::unordered_map<std::string, std::string> readMo(const std::string& path) {
    const std::string data = readRegularFile(path, "catalog", kMaxCatalogBytes);
    auto bad = [&](const char* why) {
        return RuntimeError("translation catalog " + path + ": " + why + " (expected a GNU .mo file)");
    };
    if (data.size() < 28) throw bad("shorter than its header");
    auto u32 = [&](std::size_t at, bool swap) -> std::uint32_t {
        if (at > data.size() || data.size() - at < 4) throw bad("an offset past its end");
        const auto* b = reinterpret_cast<const unsigned char*>(data.data() + at);
        return swap ? (std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3])
                    : (std::uint32_t(b[3]) << 24 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[1]) << 8 | b[0]);
    };
    bool swap = false;
    if (u32(0, false) != 0x950412deu) {
        if (u32(0, true) != 0x950412deu) throw bad("wrong magic number");
        swap = true;
    }
    const std::uint32_t n = u32(8, swap), originals = u32(12, swap), translations = u32(16, swap);
    if (n > data.size() / 16) throw bad("more strings than it can hold");
    auto text = [&](std::uint32_t table, std::uint32_t i) {
        const std::uint32_t length = u32(std::size_t(table) + 8u * i, swap),
                            offset = u32(std::size_t(table) + 8u * i + 4, swap);
        if (offset > data.size() || data.size() - offset < std::size_t(length)) throw bad("a string past its end");
        return data.substr(offset, length);
    };
    std::unordered_map<std::string, std::string> table;
    table.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        std::string msgid = text(originals, i);
        if (msgid.empty()) continue;  // the header
        // A plural entry is "singular\0plural": looked up by its singular, translated by its first form.
        std::string msgstr = text(translations, i);
        if (const auto nul = msgid.find('\0'); nul != std::string::npos) msgid.resize(nul);
        if (const auto nul = msgstr.find('\0'); nul != std::string::npos) msgstr.resize(nul);
        if (!msgstr.empty()) table.emplace(std::move(msgid), std::move(msgstr));
    }
    return table;
}
}  // namespace

void open(const std::string& localeDir) {
    gCatalog.dir = localeDir;
    gCatalog.french.clear();
    gCatalog.frenchRead = false;
}

void use(Language lang) {
    gCatalog.lang = lang;
    if (lang == Language::French && !gCatalog.frenchRead) {
        gCatalog.french =
            readMo((std::filesystem::path(gCatalog.dir) / "fr" / "LC_MESSAGES" / "mathsynth.mo").string());
        gCatalog.frenchRead = true;
    }
}

const char* lookup(const char* msgid) {
    if (gCatalog.lang != Language::French) return msgid;
    const auto it = gCatalog.french.find(msgid);
    return it == gCatalog.french.end() ? msgid : it->second.c_str();
}

}  // namespace ms::i18n::catalog
