// Going to another chapter: the panel's chapter menu and Ctrl+PageDown / Ctrl+PageUp close
// this window and start the other demo where this one stands.
#include <cstdio>
#include <initializer_list>
#include <string>

#include <imgui.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.hpp"

using ms::i18n::format;
using ms::i18n::tr;

namespace ms {

void App::chapterMenu() {
    const auto& all = chapters();
    const int here = chapterIndex(info_.id);
    if (all.empty() || here < 0) return;
    auto label = [](const ChapterInfo& c) { return std::string(c.chapter) + "  " + tr(c.title); };
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##chapter", (std::string(_("Chapter")) + "  " + label(all[size_t(here)])).c_str())) {
        for (int i = 0; i < int(all.size()); ++i) {
            const bool present = !chapterBinary(all[size_t(i)].id).empty();
            if (ImGui::Selectable(label(all[size_t(i)]).c_str(), i == here, present ? 0 : ImGuiSelectableFlags_Disabled) && i != here)
                switchChapter(i);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(all[size_t(i)].summary));
        }
        ImGui::EndCombo();
    }
}

void App::switchChapter(int index) {
    const auto& all = chapters();
    if (index < 0 || index >= int(all.size()) || index == chapterIndex(info_.id)) return;  // no wrap: the course has ends
    const std::string path = chapterBinary(all[size_t(index)].id);
    if (path.empty()) {
        std::fprintf(stderr, "%s: %s\n", info_.id,
                     format(_("note: chapter {1} is not built beside this one ({2}); staying here"), {all[size_t(index)].id, binaryDir()}).c_str());
        return;
    }
    // The next chapter opens as this one is: where the window stands, its size, full screen on
    // its monitor, the UI scale, the language, the theme, lecture mode and the panel's F1 state.
    ExecRequest r{path, {}};
    auto add = [&r](std::initializer_list<std::string> a) { r.args.insert(r.args.end(), a); };
    const glm::ivec2 size = context_->windowedSize();
    add({"--size", std::to_string(size.x) + "x" + std::to_string(size.y)});
    if (const auto pos = context_->windowedPos()) add({"--window-pos", std::to_string(pos->x) + "," + std::to_string(pos->y)});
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

}  // namespace ms
