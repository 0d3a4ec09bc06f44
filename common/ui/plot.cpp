#include "ui/plot.hpp"

#include <algorithm>
#include <imgui.h>

#include "ui/widgets.hpp"

namespace ms::ui {

void plot(const char* title, const std::vector<std::vector<float>>& series, const std::vector<glm::vec3>& colors, float yMin,
          float yMax, float t) {
    formula(title);  // wrapped: a long title is never cut by the panel's edge
    const ImVec2 size(ImGui::GetContentRegionAvail().x, ImGui::GetTextLineHeight() * 4.0f);
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(o, ImVec2(o.x + size.x, o.y + size.y), IM_COL32(30, 32, 38, 255));
    auto y = [&](float v) { return o.y + size.y * (1.0f - (std::clamp(v, yMin, yMax) - yMin) / (yMax - yMin)); };
    if (yMin < 0.0f && yMax > 0.0f) draw->AddLine(ImVec2(o.x, y(0.0f)), ImVec2(o.x + size.x, y(0.0f)), IM_COL32(80, 80, 90, 255));
    for (size_t s = 0; s < series.size(); ++s) {
        std::vector<ImVec2> pts;
        for (size_t i = 0; i < series[s].size(); ++i)
            pts.emplace_back(o.x + size.x * float(i) / float(series[s].size() - 1), y(series[s][i]));
        const glm::vec3 c = colors[s % colors.size()];
        draw->AddPolyline(pts.data(), int(pts.size()), IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), 255), 0, 1.5f);
    }
    draw->AddLine(ImVec2(o.x + size.x * t, o.y), ImVec2(o.x + size.x * t, o.y + size.y), IM_COL32(255, 255, 255, 120));
    ImGui::Dummy(size);
}

}  // namespace ms::ui
