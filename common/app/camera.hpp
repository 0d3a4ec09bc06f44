// An orbit camera around a target point: yaw about the world's up axis (y),
// pitch above the horizon, distance. Its state is bound to parameters
// (camera_yaw, camera_pitch, camera_distance, camera_target) so presets and
// --set can place it, and screenshots record it.
#pragma once

#include <glm/glm.hpp>

namespace ms {

struct OrbitCamera {
    float yawDeg = 30.0f;
    float pitchDeg = 20.0f;
    float distance = 8.0f;
    glm::vec3 target{0.0f};
    float fovyDeg = 45.0f;
    float nearPlane = 0.05f;
    float farPlane = 200.0f;

    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;

    // Mouse: drag to orbit, shift-drag / right-drag to pan, wheel to zoom.
    void orbit(glm::vec2 deltaPx);
    void pan(glm::vec2 deltaPx, float viewportHeightPx);
    void zoom(float wheelSteps);
};

}  // namespace ms
