// The wasm module's C functions, what web/site/mathsynth-api.js calls (its contract:
// docs/web-api.md). Strings cross as UTF-8; a returned string stays valid until the next call.
// Sessions are numbered handles (0: none), so that a page can open and close chapters.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "web/session.hpp"
#include "web/shader_check.hpp"

// web_demos.inc (cmake/Web.cmake): the entries of the chapters that build for the web.
#include "web_demos.inc"

using ms::i18n::format;

namespace {

// The module's state: it lives as long as the page (a wasm module has no other owner).
struct Module {
    std::vector<ms::DemoEntry> entries{MATHSYNTH_WEB_ENTRIES};
    std::map<int, std::unique_ptr<ms::web::Session>> sessions;
    int nextHandle = 1;
    std::string result;  // the last returned string
    std::string error;   // the last ms_open's error
};
Module& module() {
    static Module m;
    return m;
}

const char* give(std::string text) {
    module().result = std::move(text);
    return module().result.c_str();
}

ms::web::Session* session(int handle) {
    auto& all = module().sessions;
    const auto it = all.find(handle);
    return it == all.end() ? nullptr : it->second.get();
}

std::vector<std::string> lines(const char* text) {
    std::vector<std::string> out;
    std::istringstream in(text ? text : "");
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(line);
    return out;
}

}  // namespace

extern "C" {

// Once, before anything else: the catalogues (the preloaded /locale) and the language.
EMSCRIPTEN_KEEPALIVE const char* ms_init(const char* lang) {
    try {
        const auto chosen = ms::i18n::parse(lang ? lang : "");
        ms::i18n::init(chosen.value_or(ms::i18n::Language::English), MATHSYNTH_LOCALE_DIR);
        if (!chosen) return give(format(_("unknown language '{1}': allowed fr|en"), {lang ? lang : ""}));
    } catch (const std::exception& e) {
        return give(e.what());
    }
    return give("");
}

// [{id, title, chapter, summary}] in the current language, in course order.
EMSCRIPTEN_KEEPALIVE const char* ms_chapters() {
    ms::json::Value out = ms::json::Value::array();
    for (const auto& e : module().entries) {
        ms::json::Value c = ms::json::Value::object();
        c["id"] = e.info.id;
        c["title"] = ms::i18n::tr(e.info.title);
        c["chapter"] = e.info.chapter;
        c["summary"] = ms::i18n::tr(e.info.summary);
        out.push(std::move(c));
    }
    return give(out.dump());
}

EMSCRIPTEN_KEEPALIVE const char* ms_language(const char* lang) {
    const auto chosen = ms::i18n::parse(lang ? lang : "");
    if (!chosen) return give(format(_("unknown language '{1}': allowed fr|en"), {lang ? lang : ""}));
    try {
        ms::i18n::select(*chosen);
    } catch (const std::exception& e) {
        return give(e.what());
    }
    for (auto& [handle, s] : module().sessions) s->languageChanged();
    return give("");
}

// A handle (> 0), or 0 with ms_error()'s one line.
EMSCRIPTEN_KEEPALIVE int ms_open(const char* chapter, const char* selector, const char* preset, const char* sets) {
    Module& m = module();
    m.error.clear();
    const std::string id = chapter ? chapter : "";
    const ms::DemoEntry* entry = nullptr;
    std::string ids;
    for (const auto& e : m.entries) {
        ids += std::string(ids.empty() ? "" : "|") + e.info.id;
        if (id == e.info.id) entry = &e;
    }
    if (!entry) {
        m.error = format(_("unknown chapter '{1}': allowed {2}"), {id, ids});
        return 0;
    }
    try {
        auto s =
            std::make_unique<ms::web::Session>(*entry, selector ? selector : "", preset ? preset : "", lines(sets));
        const int handle = m.nextHandle++;
        m.sessions[handle] = std::move(s);
        return handle;
    } catch (const std::exception& e) {
        m.error = e.what();
        return 0;
    }
}

EMSCRIPTEN_KEEPALIVE const char* ms_error() { return give(module().error); }

EMSCRIPTEN_KEEPALIVE void ms_close(int handle) { module().sessions.erase(handle); }

EMSCRIPTEN_KEEPALIVE const char* ms_state(int handle) {
    ms::web::Session* s = session(handle);
    return give(s ? s->state().dump() : "null");
}

EMSCRIPTEN_KEEPALIVE const char* ms_set(int handle, const char* name, const char* text) {
    ms::web::Session* s = session(handle);
    return give(s ? s->set(name ? name : "", text ? text : "") : "closed");
}

// A record action: its preset (non-empty), or NAME=TEXT lines written as one change.
EMSCRIPTEN_KEEPALIVE const char* ms_apply(int handle, const char* preset, const char* assignments) {
    ms::web::Session* s = session(handle);
    if (!s) return give("closed");
    ms::panel::Action action;
    action.preset = preset ? preset : "";
    for (const std::string& line : lines(assignments)) {
        const std::size_t eq = std::min(line.find('='), line.size());  // the API writes NAME=TEXT
        action.set.emplace_back(line.substr(0, eq), eq < line.size() ? line.substr(eq + 1) : "");
    }
    return give(s->apply(action));
}

EMSCRIPTEN_KEEPALIVE const char* ms_preset(int handle, const char* name) {
    ms::web::Session* s = session(handle);
    return give(s ? s->preset(name ? name : "") : "closed");
}

EMSCRIPTEN_KEEPALIVE void ms_step(int handle, int direction) {
    if (auto* s = session(handle)) s->step(direction);
}
EMSCRIPTEN_KEEPALIVE void ms_reset(int handle) {
    if (auto* s = session(handle)) s->reset();
}
EMSCRIPTEN_KEEPALIVE void ms_click(int handle, float x, float y) {
    if (auto* s = session(handle)) s->click({x, y});
}
EMSCRIPTEN_KEEPALIVE void ms_orbit(int handle, float dx, float dy) {
    if (auto* s = session(handle)) s->orbit({dx, dy});
}
EMSCRIPTEN_KEEPALIVE void ms_zoom(int handle, float factor) {
    if (auto* s = session(handle)) s->zoom(factor);
}
EMSCRIPTEN_KEEPALIVE void ms_resize(int handle, int width, int height, float ratio) {
    if (auto* s = session(handle)) s->resize({width, height}, ratio);
}

// One animation frame: 1 when the state changed (the page then reads ms_state), 0 when not,
// -1 when the frame failed (ms_error says why; the chapter stays open, its last picture shown).
EMSCRIPTEN_KEEPALIVE int ms_frame(int handle, double nowMs) {
    ms::web::Session* s = session(handle);
    if (!s) return 0;
    try {
        return s->frame(nowMs) ? 1 : 0;
    } catch (const std::exception& e) {
        module().error = e.what();
        return -1;
    }
}

// The test of every shader of the project compiled as GLSL ES 3.00 on the canvas `selector`
// (web/shader_check.hpp): {"compiled": N, "failed": [{file, error}]}.
EMSCRIPTEN_KEEPALIVE const char* ms_check_shaders(const char* selector) {
    try {
        return give(ms::web::checkAllShaders(selector ? selector : "").dump());
    } catch (const std::exception& e) {
        ms::json::Value failure = ms::json::Value::object();
        failure["error"] = e.what();
        return give(failure.dump());
    }
}

}  // extern "C"
