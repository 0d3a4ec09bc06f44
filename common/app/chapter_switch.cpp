// Going to another chapter: the panel's chapter menu and Ctrl+PageDown / Ctrl+PageUp.
// Hosted (build/bin/mathsynth --chapter ID), the next demo replaces this one inside the same
// window and GL context: the old demo is destroyed (its GL objects with it), the GL state put
// back to what a demo starts from, the new one declared, given its presets and its last state,
// initialised, and drawn before the next swap, so the screen keeps the last frame until the new
// chapter's first one. A chapter that fails to open leaves the current one where it was.
// Standalone, the program becomes the host (execv, same process) where this window stands.
#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <string>

#include <imgui.h>
#include <imgui_internal.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.hpp"
#include "core/errors.hpp"
#include "gl/gl.hpp"
#include "gl/state.hpp"

using ms::i18n::format;
using ms::i18n::tr;

namespace ms {

// The ImGui state of a chapter's windows (the panel, its children): tree nodes and collapsing
// headers opened or closed, and where each was scrolled. Kept per chapter, so that one
// chapter's choices do not open another's headers, and each finds its panel as it left it.
struct App::UiMemory {
    struct Window {
        ImGuiStorage storage;
        ImVec2 scroll;
    };
    std::map<std::string, Window> windows;
};

namespace {

// What no demo should find bound when its init() or first render() begins: the framework's
// resetState() for the pipeline switches, plus the bindings a demo's init may leave.
void resetGlBindings(glm::ivec2 framebuffer) {
    glUseProgram(0);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    GLint units = 0;
    glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &units);
    for (GLint u = 0; u < std::min(units, 16); ++u) {
        glActiveTexture(GL_TEXTURE0 + GLenum(u));
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindTexture(GL_TEXTURE_BUFFER, 0);
        glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
        glBindTexture(GL_TEXTURE_3D, 0);
        glBindSampler(GLuint(u), 0);
    }
    glActiveTexture(GL_TEXTURE0);
    gl::resetState();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, framebuffer.x, framebuffer.y);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

}  // namespace

void App::chapterMenu() {
    const auto& all = chapters();
    const int here = chapterIndex(info_.id);
    if (all.empty() || here < 0) return;
    auto label = [](const ChapterInfo& c) { return std::string(c.chapter) + "  " + tr(c.title); };
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##chapter", (std::string(_("Chapter")) + "  " + label(all[size_t(here)])).c_str())) {
        for (int i = 0; i < int(all.size()); ++i) {
            const bool present =
                hosted_ ? hostedEntry(all[size_t(i)].id) != nullptr : !chapterBinary(all[size_t(i)].id).empty();
            if (ImGui::Selectable(label(all[size_t(i)]).c_str(), i == here,
                                  present ? 0 : ImGuiSelectableFlags_Disabled) &&
                i != here)
                switchChapter(i);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(all[size_t(i)].summary));
        }
        ImGui::EndCombo();
    }
}

const DemoEntry* App::hostedEntry(const std::string& id) const {
    if (!hosted_) return nullptr;
    for (const DemoEntry& e : *hosted_)
        if (id == e.info.id) return &e;
    return nullptr;
}

void App::switchChapter(int index) {
    const auto& all = chapters();
    if (index < 0 || index >= int(all.size()) || index == chapterIndex(info_.id))
        return;  // no wrap: the course has ends
    if (hosted_) {
        pendingChapter_ = index;  // opened between two frames, never inside one (ImGui's, the demo's)
        return;
    }
    // Standalone: become the host (one program for every chapter from then on), or, where it
    // is not built, the other chapter's own program.
    const std::string host = chapterBinary("mathsynth");
    const std::string path = host.empty() ? chapterBinary(all[size_t(index)].id) : host;
    if (path.empty()) {
        std::fprintf(stderr, "%s: %s\n", info_.id,
                     format(_("note: chapter {1} is not built beside this one ({2}); staying here"),
                            {all[size_t(index)].id, binaryDir()})
                         .c_str());
        return;
    }
    // The next chapter opens as this one is: where the window stands, its size, full screen on
    // its monitor, the UI scale, the language, the theme, lecture mode and the panel's F1 state.
    ExecRequest r{path, {}};
    auto add = [&r](std::initializer_list<std::string> a) { r.args.insert(r.args.end(), a); };
    // The host opens on this chapter, then switches as it would itself: a next chapter that
    // cannot open leaves this one on screen, with the reason, instead of no program at all.
    if (!host.empty()) add({"--chapter", info_.id, "--then", all[size_t(index)].id});
    const glm::ivec2 size = context_->windowedSize();
    add({"--size", std::to_string(size.x) + "x" + std::to_string(size.y)});
    if (const auto pos = context_->windowedPos())
        add({"--window-pos", std::to_string(pos->x) + "," + std::to_string(pos->y)});
    if (context_->fullscreen()) {
        add({"--fullscreen"});
        if (context_->monitorNumber() > 0) add({"--monitor", std::to_string(context_->monitorNumber())});
    }
    if (opt_.uiScale > 0.0f) {
        char scale[32];
        std::snprintf(scale, sizeof scale, "%.3f", double(opt_.uiScale));  // the strict number grammar reads it back
        add({"--ui-scale", scale});
    }
    add({"--lang", i18n::code(i18n::current())});
    add({"--theme", theme::get(theme_).code});
    if (lecture_) add({"--lecture"});
    if (!showPanel_) add({"--panel-hidden"});
    if (opt_.noUi) add({"--no-ui"});
    if (opt_.noTransitions) add({"--no-transitions"});
    if (!opt_.shaderDir.empty()) add({"--shader-dir", opt_.shaderDir});
    if (opt_.verbose) add({"--verbose"});
    if (opt_.glDebug) add({"--gl-debug"});
    execRequest_ = r;
    glfwSetWindowShouldClose(static_cast<GLFWwindow*>(context_->nativeWindow()), GLFW_TRUE);
}

namespace {
// ImGuiStorage's copy, but never of an empty one: ImGui 1.86's ImVector copies with
// memcpy(NULL, NULL, 0), which UBSan reports (./run sanitize).
void copyStorage(ImGuiStorage& to, const ImGuiStorage& from) {
    to.Clear();
    if (from.Data.Size > 0) to.Data = from.Data;
}
}  // namespace

void App::remember(ChapterMemory& memory) {
    memory.values.clear();
    for (const auto& p : params_.all()) memory.values.emplace_back(p->name(), p->valueString());
    memory.preset = preset_ >= 0 ? params_.presets()[size_t(preset_)].name : "";
    if (!memory.ui) memory.ui = std::make_shared<UiMemory>();
    memory.ui->windows.clear();
    for (ImGuiWindow* w : GImGui->Windows) {
        auto& kept = memory.ui->windows[w->Name];
        copyStorage(kept.storage, w->StateStorage);
        kept.scroll = w->Scroll;
    }
}

// The demo of `entry` in place of the current one (already remembered), with `memory`'s state
// when it was shown before. Throws what the demo's start throws (a shader, a presets file).
void App::bringUp(const DemoEntry& entry, const ChapterMemory* memory) {
    // GL objects die while their context is current; what the old demo may have left bound goes too.
    exercise_.reset();
    for (auto& t : diffTarget_) t.reset();
    demo_.reset();
    resetGlBindings(context_->framebufferSize());
    if (target_) target_->bind();
    else glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // The App's per-chapter state starts again, as in a fresh program; the window, the context,
    // the UI layer (scale, fonts), the language, lecture mode and the panel's F1 state stay.
    transitions_ = Transitions();
    transitionFrames_ = -1;
    params_ = Params();
    preset_ = -1;
    derivedSeen_ = DerivedSeen{};
    probeReadout_.clear();
    fromShot_.reset();
    clock_ = 0.0;
    openSavePopup_ = savePopupShown_ = false;
    saveError_.clear();
    info_ = entry.info;
    demo_ = entry.make();
    demo_->host_ = this;
    declare();
    loadPresetsFile();
    if (memory) {
        for (const auto& [name, value] : memory->values) params_.get(name).restoreFromString(value);
        preset_ = memory->preset.empty() ? -1 : params_.presetIndex(memory->preset);
    }
    // The panel's windows: this chapter's own ImGui state, blank on a first visit.
    for (ImGuiWindow* w : GImGui->Windows) {
        w->StateStorage.Clear();
        w->Scroll = ImVec2(0.0f, 0.0f);
        w->ScrollTarget = ImVec2(FLT_MAX, FLT_MAX);
        if (!memory || !memory->ui) continue;
        const auto it = memory->ui->windows.find(w->Name);
        if (it == memory->ui->windows.end()) continue;
        copyStorage(w->StateStorage, it->second.storage);
        w->ScrollTarget = it->second.scroll;  // applied at the window's next Begin, within its limits
        w->ScrollTargetCenterRatio = ImVec2(0.0f, 0.0f);
    }
    ImGui::ClearActiveID();
    demo_->init();
    checkGl("opening chapter " + std::string(info_.id));
    context_->setTitle(windowTitle());
}

bool App::openChapter(int index) {
    const auto& all = chapters();
    if (index < 0 || index >= int(all.size())) return false;
    const DemoEntry* next = hostedEntry(all[size_t(index)].id);
    const DemoEntry* here = hostedEntry(info_.id);
    if (!next || !here) {
        showError(
            format(_("chapter {1} is not part of this program; staying on {2}"), {all[size_t(index)].id, info_.id}));
        return false;
    }
    if (recorder_) stopRecording();  // the clip so far is written, as F9 would
    ChapterMemory& mine = memory_[info_.id];
    remember(mine);
    const auto seen = memory_.find(next->info.id);
    // The first chapter's command line (--preset, --set, --from, --presets, --exercise, --probe)
    // was about that chapter: the others open in their own default state.
    opt_.preset.clear();
    opt_.sets.clear();
    opt_.from.clear();
    opt_.presetsFile.clear();
    opt_.exercise.clear();
    opt_.exerciseImpl.clear();
    opt_.probe.reset();
    notices_.clear();  // what the last chapter met is not the next one's (which may show its own)
    try {
        bringUp(*next, seen == memory_.end() ? nullptr : &seen->second);
        return true;
    } catch (const std::exception& e) {
        const std::string why = e.what();
        // What the driver reported while it failed (its shader's compile log, under --gl-debug)
        // is the error caught here, not one of the chapter coming back.
        if (glDebug_) try {
                glDebug_->check("the chapter that failed");
            } catch (const RuntimeError&) {
            }
        // Back to the chapter that was shown, as it was (its programs are in the shader cache).
        bringUp(*here, &memory_[here->info.id]);  // a failure here too ends the run, with its reason
        showError(format(_("cannot open chapter {1}: {2}; staying on {3}"), {next->info.id, why, info_.id}));
        return false;
    }
}

}  // namespace ms
