#include "ui/panel_cache.hpp"

#include <algorithm>

namespace ms::ui {

glm::ivec2 changedColumns(const PanelTriangles& before, const PanelTriangles& now, size_t band, int width) {
    const std::vector<unsigned>&o = before.bands[band], &n = now.bands[band];
    auto same = [&](size_t i, size_t j) { return before.triangles[o[i]].hash == now.triangles[n[j]].hash; };
    size_t start = 0, endO = o.size(), endN = n.size();
    while (start < endO && start < endN && same(start, start)) ++start;
    while (endO > start && endN > start && same(endO - 1, endN - 1)) --endO, --endN;
    int left = width, right = 0;
    auto cover = [&](const PanelTriangles::Triangle& t) {
        left = std::min(left, t.box.x);
        right = std::max(right, t.box.z + 1);
    };
    for (size_t i = start; i < endO; ++i) cover(before.triangles[o[i]]);
    for (size_t j = start; j < endN; ++j) cover(now.triangles[n[j]]);
    return {std::max(0, left), std::min(width, right)};
}

}  // namespace ms::ui
