// A small multi-series plot for the panel: curves over t in [0, 1] and a marker at `t`.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace ms::ui {

// `series[s][i]` is curve s at t = i / (n − 1), clamped to [yMin, yMax]; colours cycle.
void plot(const char* title, const std::vector<std::vector<float>>& series, const std::vector<glm::vec3>& colors,
          float yMin, float yMax, float t);

}  // namespace ms::ui
