// mathsynth 1.3 — Projections, the maths derived once per change: the seed's matrices and p through
// them, what OpenGL uses (its matrices, the frustum's window, the depth), the vanishing points,
// and the outside view's construction, from the rig and the image view's aspect.
#include <cmath>

#include "rig.hpp"

namespace ms::projections {

Maths deriveMaths(const Rig& rig, float imageAspect) {
    Maths m;
    const float t = m.t = rig.blendT();
    m.seedFocal = mm::seedPerspective(rig.f);  // its status; the matrices from the course's table
    m.seedFocal.matrix = mm::course().seedPerspective(rig.f);
    m.seedM = mm::blendProjection(m.seedFocal.matrix, mm::course().seedOrthographic(rig.f), t);
    m.probeSeed = mm::projectPoint(m.seedM, rig.probe);
    m.vanishing = mm::vanishingPointInCourse(m.seedM, rig.railsDir());
    m.eyeFinite = mm::seedBlendEyeBack(rig.f, t, &m.eyeBack);
    m.image = mm::imageViewMatrix({rig.f, rig.fovyRad(), imageAspect, rig.near, rig.far, rig.orthoWidth, t});
    m.probeImage = mm::projectPoint(m.image.matrix, rig.probe);
    // What OpenGL itself computes for p (without the 1/f the image view uses for the blend).
    m.glPerspective = mm::perspectiveGl(rig.fovyRad(), imageAspect, rig.near, rig.far);
    const float halfW = 0.5f * rig.orthoWidth, halfH = halfW / imageAspect;
    m.glOrtho = mm::orthoGl(-halfW, halfW, -halfH, halfH, rig.near, rig.far);
    m.probeGl = mm::projectPoint(m.gl().matrix * mm::seedToGlEye(), rig.probe);
    m.imageAspect = imageAspect;
    m.cotHalfFovy = mm::focalFromFovy(rig.fovyRad());
    m.filmHalfH = rig.f * std::tan(0.5f * rig.fovyRad());
    const float top = rig.near * std::tan(0.5f * rig.fovyRad()), right = top * imageAspect;
    m.frustum = {-right, right, -top, top, rig.near, rig.far};
    m.probeDepth = t == 1.0f ? mm::depthOrtho(rig.probe.z, rig.near, rig.far)
                             : mm::depthPerspective(rig.probe.z, rig.near, rig.far);
    m.horizon = mm::vanishingPointInCourse(m.image.matrix, rig.toEye({0.0f, 0.0f, 1.0f}));
    m.vanishingImage = mm::vanishingPointInCourse(m.image.matrix, rig.railsDir());

    // The outside view: the image plane z = f, its picture window the size the image view shows.
    const float perspHalfH = std::fabs(rig.f) * std::tan(0.5f * rig.fovyRad());
    m.planeHalfH = mm::blendHalfExtent(perspHalfH, 0.5f * rig.orthoWidth / imageAspect, t);
    m.planeHalfW = mm::blendHalfExtent(perspHalfH * imageAspect, 0.5f * rig.orthoWidth, t);
    // OpenGL's frustum: the NDC cube's corners taken back to the world through (M·eyeFromWorld)⁻¹.
    if (m.image.ok()) {
        m.imageInverse = glm::inverse(m.image.matrix);
        const glm::mat4 inv = glm::inverse(m.image.matrix * rig.eyeFromWorld());
        for (int i = 0; i < 8; ++i)
            m.frustumCorners[i] =
                mm::divideByW(inv * glm::vec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1)).posProjected;
    }
    // Rays to the eye: the probe, and the top front corners of the first two boxes.
    const glm::vec3 points[Maths::kRays] = {rig.probe, rig.toEye({-1.55f, 0.6f, 2.65f}),
                                            rig.toEye({-2.25f, 0.6f, 2.65f}), rig.toEye({1.55f, 0.6f, 2.65f}),
                                            rig.toEye({2.25f, 0.6f, 2.65f})};
    for (int i = 0; i < Maths::kRays; ++i) {
        m.rayPoints[i] = points[i];
        m.rayImages[i] = mm::projectPoint(m.seedM, points[i]);
    }
    return m;
}

}  // namespace ms::projections
