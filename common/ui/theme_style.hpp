// The theme (core/theme.hpp) given to ImGui: its style colours, and the colours the panel's own
// widgets draw with (headings, notes, warnings, the title, plots) read from the same record.
#pragma once

#include <glm/glm.hpp>
#include <imgui.h>

#include "core/theme.hpp"

namespace ms::ui {

// Sets ImGui's colours (and, for the high-contrast theme, widget outlines `borderPx` wide);
// sizes and layout are left as they are. The record stays current until the next call.
void applyTheme(const theme::Theme& t, float borderPx);
// The theme last applied (dark before any call), for widgets that draw with its colours.
const theme::Theme& currentTheme();

inline ImVec4 imColour(const glm::vec3& c, float alpha = 1.0f) { return ImVec4(c.r, c.g, c.b, alpha); }
inline ImU32 imColour32(const glm::vec3& c, float alpha = 1.0f) {
    return ImGui::ColorConvertFloat4ToU32(imColour(c, alpha));
}

}  // namespace ms::ui
