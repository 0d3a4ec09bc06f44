#include "ui/plot.hpp"

#include <algorithm>
#include <imgui.h>

#include "core/colour.hpp"
#include "ui/theme_style.hpp"
#include "ui/widgets.hpp"

namespace ms::ui {

void plot(const char* title, const std::vector<std::vector<float>>& series, const std::vector<glm::vec3>& colors,
          float yMin, float yMax, float t) {
    formula(title);  // wrapped: a long title is never cut by the panel's edge
    const ImVec2 size(ImGui::GetContentRegionAvail().x, ImGui::GetTextLineHeight() * 4.0f);
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const theme::Theme& theme = currentTheme();
    draw->AddRectFilled(o, ImVec2(o.x + size.x, o.y + size.y), imColour32(theme.frameBg));
    auto y = [&](float v) { return o.y + size.y * (1.0f - (std::clamp(v, yMin, yMax) - yMin) / (yMax - yMin)); };
    if (yMin < 0.0f && yMax > 0.0f)
        draw->AddLine(ImVec2(o.x, y(0.0f)), ImVec2(o.x + size.x, y(0.0f)), imColour32(theme.border));
    for (size_t s = 0; s < series.size(); ++s) {
        std::vector<ImVec2> pts;
        for (size_t i = 0; i < series[s].size(); ++i)
            pts.emplace_back(o.x + size.x * float(i) / float(series[s].size() - 1), y(series[s][i]));
        const glm::vec3 c = colors[s % colors.size()];  // a demo's colour: kept visible on the theme's frame
        draw->AddPolyline(pts.data(), int(pts.size()),
                          imColour32(theme.adaptInk ? colour::withContrast(c, theme.frameBg, 3.0) : c), 0, 1.5f);
    }
    draw->AddLine(ImVec2(o.x + size.x * t, o.y), ImVec2(o.x + size.x * t, o.y + size.y),
                  imColour32(theme.text, 120.0f / 255.0f));
    ImGui::Dummy(size);
}

}  // namespace ms::ui
