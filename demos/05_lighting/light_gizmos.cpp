#include "light_gizmos.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace ms::gl {

void drawLight(Gizmos& g, const math::Light& l, const glm::vec3& c) {
    const glm::vec3 axis = glm::length(l.direction) > 0.0f ? glm::normalize(l.direction) : glm::vec3(0.0f);
    if (l.type == math::LightType::Point) g.point(l.position, c, 0.08f);
    if (l.type == math::LightType::Directional) g.arrow(-2.6f * axis, -1.5f * axis, c, 0.03f);
    if (l.type != math::LightType::Spot || axis == glm::vec3(0.0f)) return;
    g.point(l.position, c, 0.06f);
    const glm::vec3 u =
        glm::normalize(glm::cross(axis, std::fabs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 w = glm::cross(axis, u);
    const float rim = std::tan(glm::radians(std::min(l.spotCutoffDeg, 80.0f)));
    glm::vec3 prev{0.0f};
    for (int k = 0; k <= 24; ++k) {
        const float a = 2.0f * glm::pi<float>() * float(k) / 24.0f;
        const glm::vec3 q = l.position + axis + rim * (std::cos(a) * u + std::sin(a) * w);
        if (k > 0) g.line(prev, q, c);
        if (k % 6 == 0) g.line(l.position, q, c);  // four generatrices from the apex
        prev = q;
    }
}

}  // namespace ms::gl
