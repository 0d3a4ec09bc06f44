// The lecture's steps: going to a preset (animated in a window), Home, --verbose's account
// of a step, the teacher's presets file and Ctrl+S's popup that adds to it.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#include <imgui.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.hpp"
#include "app/preset_file.hpp"
#include "app/preset_step.hpp"
#include "core/errors.hpp"
#include "ui/widgets.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;

namespace ms {

void App::goToPresetNamed(const std::string& name) { goToPreset(presetIndexNamed(params_, name)); }

void App::goToPreset(int index) {
    // From the values on screen now (mid-way through a step, if one is running).
    const std::optional<PresetStep> step = stepToPreset(params_, index);
    if (!step) return;
    preset_ = step->index;
    startStep(step->before);
    context_->setTitle(windowTitle());
}

void App::resetToPreset() {
    if (preset_ >= 0) return goToPreset(preset_);
    const Transitions::Snapshot before = Transitions::snapshot(params_);
    params_.resetAll();
    startStep(before);
}

// A step in a window animates (or not) and highlights; offscreen nothing is drawn over time,
// so a step there stays bare: no highlight that would never fade.
void App::startStep(const Transitions::Snapshot& before) {
    if (!context_->isWindow()) return;
    transitions_.start(params_, before, transitionsOn_);
    reportTransition(false);
}

// --verbose: what a step changed and how (the window tests read it).
void App::reportTransition(bool finished) {
    if (!opt_.verbose) return;
    const std::string name = preset_ >= 0 ? params_.presets()[size_t(preset_)].name : "(none)";
    if (!finished) {
        if (transitions_.moving()) {
            transitionFrames_ = 0;
            return;
        }
        std::printf("%s: %s\n", info_.id, format(_("step to preset '{1}': at once"), {name}).c_str());
    } else {
        std::printf(
            "%s: %s\n", info_.id,
            format(_("step to preset '{1}': animated over {2} frames"), {name, std::to_string(transitionFrames_)})
                .c_str());
        transitionFrames_ = -1;
    }
    std::fflush(stdout);
}

void App::loadPresetsFile() {
    presetsPath_ = opt_.presetsFile.empty() ? defaultPresetsPath(info_.id) : opt_.presetsFile;
    std::error_code ec;
    if (presetsPath_.empty() || !fs::exists(presetsPath_, ec)) {
        if (opt_.presetsFile.empty()) return;  // no default file yet: Ctrl+S creates it
        if (requestedBackend() != "window")
            throw UsageError(
                format(_("presets file {1} does not exist: allowed an existing file (Ctrl+S in a window creates it)"),
                       {presetsPath_}));
        std::fprintf(
            stderr, "%s: %s\n", info_.id,
            format(_("note: presets file {1} does not exist yet; Ctrl+S will create it"), {presetsPath_}).c_str());
        return;
    }
    std::vector<Preset> presets;
    try {
        presets = readPresetsFile(presetsPath_, params_);
    } catch (const std::runtime_error& e) {
        // --presets FILE is the command line's: its mistake is a usage error (exit 2). The default
        // file was found, not named: a typo in it must not close the chapter in front of a class,
        // so the demo opens with its built-in presets and says why, in the window too.
        if (!opt_.presetsFile.empty()) throw;
        params_.resetAll();
        showError(format(_("{1} (the demo opened with its built-in presets; correct the file and open the demo again)"),
                         {e.what()}));
        return;
    }
    for (auto& p : presets) params_.addPreset(p.name, p.title, p.values);
    if (opt_.verbose) std::fprintf(stderr, "%s: %s\n", info_.id, format(_("presets from {1}"), {presetsPath_}).c_str());
}

void App::drawSavePopup() {
    constexpr const char* kId = "###save-preset";
    if (openSavePopup_) {
        ImGui::OpenPopup(kId);
        openSavePopup_ = false;
        focusSaveName_ = true;
    }
    const ImGuiViewport* view = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(view->Pos.x + view->Size.x * 0.5f, view->Pos.y + view->Size.y * 0.5f),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    savePopupShown_ = ImGui::BeginPopupModal((std::string(_("Save as a preset")) + kId).c_str(), nullptr,
                                             ImGuiWindowFlags_AlwaysAutoResize);
    const int key = std::exchange(saveKey_, 0);
    if (!savePopupShown_) return;
    ImGui::TextUnformatted(format(_("Into {1}"), {presetsPath_.empty() ? std::string("?") : presetsPath_}).c_str());
    if (focusSaveName_) ImGui::SetKeyboardFocusHere();
    focusSaveName_ = false;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 16.0f);
    const bool enter = ImGui::InputText(_("name"), saveName_, sizeof saveName_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (!saveError_.empty()) ui::warning(saveError_);
    const bool save = ImGui::Button((std::string(_("Save")) + "##save").c_str()) || enter || key == GLFW_KEY_ENTER;
    ImGui::SameLine();
    if (ImGui::Button((std::string(_("Cancel")) + "##cancel").c_str()) || key == GLFW_KEY_ESCAPE)
        ImGui::CloseCurrentPopup();
    if (save) {
        const std::string name = saveName_;
        saveError_ = presetNameProblem(name, params_.presets());
        if (saveError_.empty() && presetsPath_.empty())
            saveError_ = _("no presets file: set HOME or XDG_CONFIG_HOME, or give --presets FILE");
        if (saveError_.empty()) {
            const Preset preset{name, name, currentValues(params_), ""};
            try {
                // Our own suggestion ("mine N") moves on when another window took it meanwhile.
                const bool suggested = name == nextPresetName(params_.presets());
                const std::string saved = savePreset(presetsPath_, info_.id, preset, params_.presets(), suggested);
                params_.addPreset(saved, saved, preset.values);
                preset_ = int(params_.presets().size()) - 1;
                context_->setTitle(windowTitle());
                std::printf("%s: %s\n", info_.id,
                            format(_("saved preset '{1}' into {2}"), {saved, presetsPath_}).c_str());
                std::fflush(stdout);
                ImGui::CloseCurrentPopup();
            } catch (const RuntimeError& e) {
                saveError_ = e.what();
            }
        }
    }
    ImGui::EndPopup();
}

}  // namespace ms
