// mathsynth 1.3 — Projections, the rig: the demo's parameters (the eye's frame tilted by α, the
// plane at f, OpenGL's fovy, near and far, the rails turned by β), the small formulas that place
// things in it, and the maths derived from them once per change (rig.cpp, deriveMaths).
// projections.cpp fills them; scene.cpp and panel.cpp read them.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math/course.hpp"
#include "math/projections.hpp"
#include "math/transforms.hpp"

namespace ms::projections {

namespace mm = ms::math;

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

// The window on the near plane that gluPerspective describes, in OpenGL's own names
// (glFrustum(left, right, bottom, top, near, far)): top = near·tan(fovy/2), right = top·aspect.
struct FrustumWindow {
    float left = 0.0f, right = 0.0f, bottom = 0.0f, top = 0.0f, near = 0.0f, far = 0.0f;
};

// Everything the views, the panel, --report and the probe show, derived from the rig and the
// image view's aspect once per change (Projections::paramsChanged); none of them recomputes it.
struct Maths {
    float t = 0.0f;  // the blend: 0 perspective, 1 orthographic
    mm::FlaggedMatrix seedFocal, image, glPerspective, glOrtho;
    glm::mat4 seedM{1.0f};
    mm::Projected probeSeed, probeImage, probeGl, vanishing;
    float imageAspect = 1.0f;
    // The blended seed's eye, eyeBack = t·f/(1 − t) behind the origin: finite while t < 1.
    bool eyeFinite = false;
    float eyeBack = 0.0f;
    float cotHalfFovy = 0.0f, filmHalfH = 0.0f;  // cot(fovy/2) = f / h, h = f·tan(fovy/2)
    FrustumWindow frustum;
    mm::Depth probeDepth;  // z_ndc and the depth of p, as OpenGL's matrix at t gives them
    // In the image view: where the horizontal directions vanish (the horizon), and the rails.
    mm::Projected horizon, vanishingImage;
    glm::mat4 imageInverse{1.0f};  // the image view's matrix inverted (the pixel probe), when image.ok()
    // The outside view's construction: the plane's half window, OpenGL's frustum in the world
    // (the NDC cube's corners, when image.ok()), the rays' points and their images through M.
    float planeHalfW = 0.0f, planeHalfH = 0.0f;
    glm::vec3 frustumCorners[8] = {};
    static constexpr int kRays = 5;  // p, and the top front corners of the first two boxes
    glm::vec3 rayPoints[kRays] = {};
    mm::Projected rayImages[kRays];

    // What OpenGL uses at t: glOrtho at t = 1, else gluPerspective.
    const mm::FlaggedMatrix& gl() const { return t == 1.0f ? glOrtho : glPerspective; }
};

Maths deriveMaths(const Rig& rig, float imageAspect);

}  // namespace ms::projections
