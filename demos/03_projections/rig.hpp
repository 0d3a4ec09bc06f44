// mathsynth 1.3 — Projections, the rig: the demo's parameters (the eye's frame tilted by α, the
// plane at f, OpenGL's fovy, near and far, the rails turned by β), the small formulas that place
// things in it, and the maths derived from them once per frame. projections.cpp fills them;
// scene.cpp and panel.cpp read them.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math/course.hpp"
#include "math/projections.hpp"
#include "math/transforms.hpp"

namespace mm = ms::math;

namespace projections {

constexpr float kGroundY = -1.0f;                     // the ground plane y = -1
constexpr glm::vec3 kProbeColor{1.0f, 0.25f, 0.85f};  // p and its image

// The parameters, and what follows from them alone.
struct Rig {
    float f = 1.0f, blend = 0.0f, fovyDeg = 60.0f, near = 0.1f, far = 40.0f, orthoWidth = 5.0f;
    float tiltDeg = 15.0f, railsYawDeg = 0.0f;
    bool orthographic = false, showDepth = false, showRays = true;
    glm::vec3 probe{0.6f, 0.4f, 4.0f};

    float blendT() const { return orthographic ? 1.0f : blend; }
    // The one place where the parameters' degrees become radians.
    float fovyRad() const { return glm::radians(fovyDeg); }
    float tiltRad() const { return glm::radians(tiltDeg); }
    float railsYawRad() const { return glm::radians(railsYawDeg); }
    // The eye's frame (O, i, j, k), in which the seed writes M, is the world turned by α about i.
    glm::mat4 worldFromEye() const { return mm::course().rotationI(tiltRad()); }
    glm::mat4 eyeFromWorld() const { return glm::transpose(worldFromEye()); }  // a rotation: inverse = transpose
    glm::vec3 toWorld(const glm::vec3& pEye) const { return glm::vec3(worldFromEye() * glm::vec4(pEye, 1.0f)); }
    glm::vec3 toEye(const glm::vec3& pWorld) const { return glm::vec3(eyeFromWorld() * glm::vec4(pWorld, 1.0f)); }
    // The rails' direction d: k turned by β about j (world), then written in the eye's frame.
    glm::vec3 railsDirWorld() const { return glm::vec3(mm::course().rotationJ(railsYawRad()) * glm::vec4(0, 0, 1, 0)); }
    glm::vec3 railsDir() const { return glm::vec3(eyeFromWorld() * glm::vec4(railsDirWorld(), 0.0f)); }
    // The rails turned by β about their start (0, -1, 0.5).
    glm::mat4 railsModel() const {
        const glm::vec3 start(0.0f, kGroundY, 0.5f);
        return glm::translate(glm::mat4(1.0f), start) * mm::course().rotationJ(railsYawRad()) *
               glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -0.5f));
    }
};

// Everything the views and the panel show, derived from the rig and the image view's aspect
// once per frame (Projections::paramsChanged).
struct Maths {
    mm::FlaggedMatrix seedFocal, image, glPerspective, glOrtho;
    glm::mat4 seedM{1.0f};
    mm::Projected probeSeed, probeImage, probeGl, vanishing;
    float imageAspect = 1.0f;

    // What OpenGL uses at t: glOrtho at t = 1, else gluPerspective.
    const mm::FlaggedMatrix& gl(float t) const { return t == 1.0f ? glOrtho : glPerspective; }
};

// The window on the near plane that gluPerspective describes, in OpenGL's own names
// (glFrustum(left, right, bottom, top, near, far)): top = near·tan(fovy/2), right = top·aspect.
// The panel and --report both read it.
struct FrustumWindow {
    float left = 0.0f, right = 0.0f, bottom = 0.0f, top = 0.0f, near = 0.0f, far = 0.0f;
};
inline FrustumWindow frustumWindow(const Rig& rig, const Maths& m) {
    const float top = rig.near * std::tan(0.5f * rig.fovyRad()), right = top * m.imageAspect;
    return {-right, right, -top, top, rig.near, rig.far};
}

}  // namespace projections
