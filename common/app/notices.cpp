// Errors a run survives (a typo in the default presets file, a chapter that could not open):
// one line on the terminal, and a banner over the top of the scene, large enough to be read
// from the back of a lecture hall, until it is dismissed (its × or a click on it). The
// terminal line alone is not enough there: nobody in the hall reads the terminal.
#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/app.hpp"

using ms::i18n::format;

namespace ms {

void App::showError(const std::string& message) {
    std::fprintf(stderr, "%s: %s\n", info_.id, format(_("error: {1}"), {message}).c_str());
    std::fflush(stderr);
    notices_.push_back(message);
}

// White on dark red, about 10:1 over the scene (WCAG AAA asks 7:1), in every theme: an error is
// not a theme's colour. The text is the caption font's (lecture-sized), at 0.8 of a title.
void App::drawNotices() {
    if (notices_.empty()) return;
    const float s = ImGui::GetIO().DisplayFramebufferScale.x;
    const ImGuiViewport* view = ImGui::GetMainViewport();
    const float left = view->Pos.x + panelWidth_ / s, width = std::max(80.0f, view->Size.x - panelWidth_ / s);
    ImFont* font = ui_->captionFont();  // null only offscreen without a notice at start-up
    const float size = 0.8f * ui::UiLayer::kCaptionFontPx * ui_->scale();
    const float margin = 0.4f * size;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
    float y = view->Pos.y + margin;
    for (size_t i = 0; i < notices_.size();) {
        const float w = width - 2.0f * margin;
        ImGui::SetNextWindowPos(ImVec2(left + margin, y));
        ImGui::SetNextWindowSizeConstraints(ImVec2(w, 0.0f), ImVec2(w, view->Size.y));
        ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(140, 16, 16, 240));
        ImGui::PushStyleColor(ImGuiCol_Border, IM_COL32(255, 255, 255, 255));
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 255, 255, 255));
        ImGui::PushStyleColor(ImGuiCol_Button, IM_COL32(0, 0, 0, 0));
        ImGui::PushStyleColor(ImGuiCol_ButtonHovered, IM_COL32(255, 255, 255, 60));
        ImGui::PushStyleColor(ImGuiCol_ButtonActive, IM_COL32(255, 255, 255, 110));
        ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(margin, 0.6f * margin));
        ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, std::max(1.0f, 0.08f * margin));
        ImGui::Begin(("##notice" + std::to_string(i)).c_str(), nullptr, flags);
        if (font) ImGui::PushFont(font);
        ImGui::SetWindowFontScale(font ? 0.8f : size / ImGui::GetFontSize());
        const std::string close = "\u00D7##dismiss";
        const float closeWidth = ImGui::CalcTextSize("\u00D7").x + 2.0f * ImGui::GetStyle().FramePadding.x;
        ImGui::PushTextWrapPos(w - 2.0f * margin - closeWidth - ImGui::GetStyle().ItemSpacing.x);
        ImGui::TextUnformatted(notices_[i].c_str());
        ImGui::PopTextWrapPos();
        ImGui::SameLine(w - margin - closeWidth);
        bool dismiss = ImGui::Button(close.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", _("Dismiss"));
        dismiss = dismiss || (ImGui::IsWindowHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left));
        y += ImGui::GetWindowHeight() + 0.5f * margin;
        if (font) ImGui::PopFont();
        ImGui::End();
        ImGui::PopStyleVar(2);
        ImGui::PopStyleColor(6);
        if (dismiss) notices_.erase(notices_.begin() + long(i));
        else ++i;
    }
}

}  // namespace ms
