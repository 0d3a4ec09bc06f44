#include "app/pane.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace ms {

Pane makePane(const glm::ivec4& area, glm::ivec2 framebuffer, const OrbitCamera& camera, int cols, int rows, int index,
              Fit fit) {
    cols = std::max(cols, 1);
    rows = std::max(rows, 1);
    Pane p;
    p.index = index;
    const int w = std::max(area.z / cols, 1), h = std::max(area.w / rows, 1);
    const int col = index % cols, row = index / cols;
    p.viewport = {area.x + col * w, area.y + (rows - 1 - row) * h, w, h};
    p.rect = {p.viewport.x, framebuffer.y - p.viewport.y - h, w, h};
    p.aspect = float(w) / float(h);
    if (fit == Fit::Narrow && p.aspect < 1.0f) {
        const float fovy = 2.0f * std::atan(std::tan(glm::radians(camera.fovyDeg) * 0.5f) / p.aspect);
        p.proj = glm::perspective(fovy, p.aspect, camera.nearPlane, camera.farPlane);
    } else {
        p.proj = camera.projection(p.aspect);
    }
    return p;
}

}  // namespace ms
