#include "app/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace ms {

glm::vec3 OrbitCamera::eye() const {
    const float yaw = glm::radians(yawDeg), pitch = glm::radians(pitchDeg);
    const glm::vec3 offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target + distance * offset;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspective(glm::radians(fovyDeg), std::max(aspect, 1e-3f), nearPlane, farPlane);
}

void OrbitCamera::orbit(glm::vec2 d) {
    yawDeg = std::fmod(yawDeg - 0.3f * d.x + 540.0f, 360.0f) - 180.0f;
    pitchDeg = std::clamp(pitchDeg + 0.3f * d.y, -89.0f, 89.0f);
}

void OrbitCamera::pan(glm::vec2 d, float viewportHeightPx) {
    const glm::mat4 v = view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
    const float perPx = 2.0f * distance * std::tan(glm::radians(fovyDeg) * 0.5f) / std::max(viewportHeightPx, 1.0f);
    target += (-d.x * right + d.y * up) * perPx;
    target = glm::clamp(target, glm::vec3(-50.0f), glm::vec3(50.0f));
}

void OrbitCamera::zoom(float steps) { distance = std::clamp(distance * std::pow(0.9f, steps), 0.5f, 100.0f); }

}  // namespace ms
