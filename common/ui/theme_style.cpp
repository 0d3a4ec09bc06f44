#include "ui/theme_style.hpp"

namespace ms::ui {

namespace {
// ImGui's style is the ImGui context's (one per process); the record it was set from lives
// beside it, so that the panel's own colours never disagree with ImGui's.
const theme::Theme* gCurrent = nullptr;
}  // namespace

const theme::Theme& currentTheme() { return gCurrent ? *gCurrent : theme::get(theme::Id::Dark); }

void applyTheme(const theme::Theme& t, float borderPx) {
    gCurrent = &t;
    ImGuiStyle& style = ImGui::GetStyle();
    if (t.lightBase) ImGui::StyleColorsLight(&style);
    else ImGui::StyleColorsDark(&style);
    ImVec4* c = style.Colors;
    c[ImGuiCol_Text] = imColour(t.text);
    c[ImGuiCol_TextDisabled] = imColour(t.textDisabled);
    c[ImGuiCol_WindowBg] = imColour(t.panelBg);
    c[ImGuiCol_ChildBg] = imColour(t.panelBg, 0.0f);
    c[ImGuiCol_PopupBg] = imColour(t.popupBg);
    c[ImGuiCol_Border] = imColour(t.border, t.frameBorders ? 1.0f : 0.5f);
    c[ImGuiCol_FrameBg] = imColour(t.frameBg);
    c[ImGuiCol_FrameBgHovered] = imColour(t.frameBgHovered);
    c[ImGuiCol_FrameBgActive] = imColour(t.frameBgActive);
    c[ImGuiCol_Button] = imColour(t.button);
    c[ImGuiCol_ButtonHovered] = imColour(t.buttonHovered);
    c[ImGuiCol_ButtonActive] = imColour(t.buttonActive);
    c[ImGuiCol_Header] = imColour(t.header);
    c[ImGuiCol_HeaderHovered] = imColour(t.headerHovered);
    c[ImGuiCol_HeaderActive] = imColour(t.headerActive);
    c[ImGuiCol_TableHeaderBg] = imColour(t.header);
    c[ImGuiCol_SliderGrab] = imColour(t.sliderGrab);
    c[ImGuiCol_SliderGrabActive] = imColour(t.sliderGrab);
    c[ImGuiCol_CheckMark] = imColour(t.checkMark);
    c[ImGuiCol_Separator] = imColour(t.border, t.frameBorders ? 1.0f : 0.5f);
    c[ImGuiCol_PlotLines] = imColour(t.heading);
    style.FrameBorderSize = t.frameBorders ? borderPx : 0.0f;
}

}  // namespace ms::ui
