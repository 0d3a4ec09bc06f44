#include "math/projections.hpp"

#include <cmath>
#include <initializer_list>

#include <glm/gtc/constants.hpp>

#include "math/homogeneous.hpp"
#include "math/rows.hpp"

namespace ms::math {

namespace {

bool allFinite(std::initializer_list<float> values) {
    for (float v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

bool allFinite(const glm::vec4& v) { return allFinite({v.x, v.y, v.z, v.w}); }

bool allFinite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        if (!allFinite(m[c])) return false;
    return true;
}

// Unit vector along v, or zero; scaled first so that huge coordinates do not overflow.
glm::vec3 unitDirection(const glm::vec3& v) {
    const float big = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
    if (!(big > 0.0f)) return glm::vec3(0.0f);
    const glm::vec3 s = v / big;
    return s / std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
}

FlaggedMatrix flagged(ProjectionCase status) { return {glm::mat4(1.0f), status}; }

}  // namespace

const char* caseKey(ProjectionCase c) {
    static const char* const kKeys[] = {"ok", "behind_eye", "on_eye_plane", "parallel_to_image",
                                        "focal_too_small", "focal_negative", "near_not_before_far",
                                        "near_not_positive", "bad_field_of_view", "empty_window", "invalid_input"};
    return kKeys[int(c)];
}

// ---- The seed's matrices -------------------------------------------------------------------

FlaggedMatrix seedPerspective(float f) {
    if (!std::isfinite(f)) return flagged(ProjectionCase::InvalidInput);
    if (std::fabs(f) < kMinFocal) {
        // f·M: rows [f 0 0 0] [0 f 0 0] [0 0 f 0] [0 0 1 0]; M ≡ f·M for any f != 0.
        return {mat4FromRows(f, 0.0f, 0.0f, 0.0f,  //
                             0.0f, f, 0.0f, 0.0f,  //
                             0.0f, 0.0f, f, 0.0f,  //
                             0.0f, 0.0f, 1.0f, 0.0f),
                ProjectionCase::FocalTooSmall};
    }
    // Slide "La projection perspective".
    const glm::mat4 m = mat4FromRows(1.0f, 0.0f, 0.0f, 0.0f,  //
                                     0.0f, 1.0f, 0.0f, 0.0f,  //
                                     0.0f, 0.0f, 1.0f, 0.0f,  //
                                     0.0f, 0.0f, 1.0f / f, 0.0f);
    return {m, f < 0.0f ? ProjectionCase::FocalNegative : ProjectionCase::Ok};
}

FlaggedMatrix seedOrthographic(float f) {
    if (!std::isfinite(f)) return flagged(ProjectionCase::InvalidInput);
    // Slide "La projection orthographique".
    return {mat4FromRows(1.0f, 0.0f, 0.0f, 0.0f,  //
                         0.0f, 1.0f, 0.0f, 0.0f,  //
                         0.0f, 0.0f, 0.0f, f,     //
                         0.0f, 0.0f, 0.0f, 1.0f),
            ProjectionCase::Ok};
}

// ---- The division by w ---------------------------------------------------------------------

Projected divideByW(const glm::vec4& posHomogeneous, float eps) {
    Projected r;
    r.posHomogeneous = posHomogeneous;
    if (!allFinite(posHomogeneous)) {
        r.posHomogeneous = glm::vec4(0.0f);
        r.status = ProjectionCase::InvalidInput;
        return r;
    }
    const float w = posHomogeneous.w;
    if (std::fabs(w) <= eps) {
        // Slide 1.1: "divisant par w (si non nul)" — at w = 0 it is a direction.
        r.runOffDir = unitDirection(glm::vec3(posHomogeneous));
        r.status = ProjectionCase::OnEyePlane;
        return r;
    }
    r.posProjected = glm::vec3(posHomogeneous) / w;
    r.divided = allFinite({r.posProjected.x, r.posProjected.y, r.posProjected.z});
    if (!r.divided) {  // |xyz| / |w| overflowed a float
        r.posProjected = glm::vec3(0.0f);
        r.runOffDir = unitDirection(glm::vec3(posHomogeneous));
        r.status = ProjectionCase::OnEyePlane;
        return r;
    }
    r.status = w > 0.0f ? ProjectionCase::Ok : ProjectionCase::BehindEye;
    return r;
}

Projected projectPoint(const glm::mat4& m, const glm::vec3& p) {
    if (!allFinite(m) || !allFinite({p.x, p.y, p.z})) {
        Projected r;
        r.status = ProjectionCase::InvalidInput;
        return r;
    }
    return divideByW(apply(m, toHomogeneous(p)));
}

Projected vanishingPoint(const glm::mat4& m, const glm::vec3& dir) {
    if (!allFinite(m) || !allFinite({dir.x, dir.y, dir.z})) {
        Projected r;
        r.status = ProjectionCase::InvalidInput;
        return r;
    }
    // A direction is the point at infinity (dir, 0); its image is an ordinary point
    // whenever the matrix gives it a w != 0.
    Projected r = divideByW(apply(m, glm::vec4(dir, 0.0f)));
    if (r.status == ProjectionCase::OnEyePlane) r.status = ProjectionCase::ParallelToImage;
    return r;
}

// ---- Between perspective and orthographic --------------------------------------------------

glm::mat4 blendProjection(const glm::mat4& persp, const glm::mat4& ortho, float t) {
    const float s = std::isfinite(t) ? std::fmin(std::fmax(t, 0.0f), 1.0f) : 0.0f;
    glm::mat4 m(0.0f);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            m[col][row] = (1.0f - s) * at(persp, row, col) + s * at(ortho, row, col);
    return m;
}

bool seedBlendEyeBack(float f, float t, float* eyeBack) {
    if (!std::isfinite(f) || !std::isfinite(t) || t >= 1.0f) return false;
    const float s = std::fmax(t, 0.0f);
    // w = (1 - t)·z/f + t = (1 - t)/f · (z + t·f/(1 - t)): a perspective from z = -t·f/(1 - t).
    if (eyeBack) *eyeBack = s * f / (1.0f - s);
    return true;
}

// ---- What OpenGL uses ----------------------------------------------------------------------

FlaggedMatrix frustumGl(float left, float right, float bottom, float top, float zNear, float zFar) {
    if (!allFinite({left, right, bottom, top, zNear, zFar}))
        return flagged(ProjectionCase::InvalidInput);
    if (zNear <= 0.0f || zFar <= 0.0f) return flagged(ProjectionCase::NearNotPositive);
    if (zNear >= zFar) return flagged(ProjectionCase::NearNotBeforeFar);
    if (left == right || bottom == top) return flagged(ProjectionCase::EmptyWindow);
    // OpenGL's names (near, far, left, right, bottom, top): f and t belong to the slide.
    const float near = zNear, far = zFar;
    return {mat4FromRows(2.0f * near / (right - left), 0.0f, (right + left) / (right - left), 0.0f,  //
                         0.0f, 2.0f * near / (top - bottom), (top + bottom) / (top - bottom), 0.0f,  //
                         0.0f, 0.0f, -(far + near) / (far - near), -2.0f * far * near / (far - near),  //
                         0.0f, 0.0f, -1.0f, 0.0f),
            ProjectionCase::Ok};
}

FlaggedMatrix perspectiveGl(float fovyRad, float aspect, float zNear, float zFar) {
    if (!allFinite({fovyRad, aspect, zNear, zFar})) return flagged(ProjectionCase::InvalidInput);
    if (!(fovyRad > 0.0f && fovyRad < glm::pi<float>()))
        return flagged(ProjectionCase::BadFieldOfView);
    if (aspect <= 0.0f) return flagged(ProjectionCase::EmptyWindow);
    if (zNear <= 0.0f || zFar <= 0.0f) return flagged(ProjectionCase::NearNotPositive);
    if (zNear >= zFar) return flagged(ProjectionCase::NearNotBeforeFar);
    // gluPerspective: the symmetric frustum with top = near·tan(fovy/2), right = top·aspect,
    // so 2·near/(right-left) = cot(fovy/2)/aspect and 2·near/(top-bottom) = cot(fovy/2).
    const float cotHalfFovy = focalFromFovy(fovyRad);
    const float near = zNear, far = zFar;
    return {mat4FromRows(cotHalfFovy / aspect, 0.0f, 0.0f, 0.0f,  //
                         0.0f, cotHalfFovy, 0.0f, 0.0f,           //
                         0.0f, 0.0f, -(far + near) / (far - near), -2.0f * far * near / (far - near),  //
                         0.0f, 0.0f, -1.0f, 0.0f),
            ProjectionCase::Ok};
}

FlaggedMatrix orthoGl(float left, float right, float bottom, float top, float zNear, float zFar) {
    if (!allFinite({left, right, bottom, top, zNear, zFar}))
        return flagged(ProjectionCase::InvalidInput);
    if (zNear >= zFar) return flagged(ProjectionCase::NearNotBeforeFar);
    if (left == right || bottom == top) return flagged(ProjectionCase::EmptyWindow);
    const float near = zNear, far = zFar;
    return {mat4FromRows(2.0f / (right - left), 0.0f, 0.0f, -(right + left) / (right - left),  //
                         0.0f, 2.0f / (top - bottom), 0.0f, -(top + bottom) / (top - bottom),  //
                         0.0f, 0.0f, -2.0f / (far - near), -(far + near) / (far - near),  //
                         0.0f, 0.0f, 0.0f, 1.0f),
            ProjectionCase::Ok};
}

float fovyFromFocal(float f, float halfHeight) {
    if (!allFinite({f, halfHeight}) || f <= 0.0f || halfHeight <= 0.0f) return 0.0f;
    return 2.0f * std::atan(halfHeight / f);
}

float focalFromFovy(float fovyRad) {
    if (!std::isfinite(fovyRad) || !(fovyRad > 0.0f && fovyRad < glm::pi<float>())) return 0.0f;
    return 1.0f / std::tan(0.5f * fovyRad);
}

glm::mat4 seedToGlEye() {
    return mat4FromRows(-1.0f, 0.0f, 0.0f, 0.0f,  //
                        0.0f, 1.0f, 0.0f, 0.0f,   //
                        0.0f, 0.0f, -1.0f, 0.0f,  //
                        0.0f, 0.0f, 0.0f, 1.0f);
}

float blendHalfExtent(float perspHalf, float orthoHalf, float t) {
    if (!allFinite({perspHalf, orthoHalf, t})) return 0.0f;
    const float s = std::fmin(std::fmax(t, 0.0f), 1.0f);
    // At an end of the blend only that end's window counts, whatever the other one is.
    if (s == 0.0f) return std::fmax(perspHalf, 0.0f);
    if (s == 1.0f) return std::fmax(orthoHalf, 0.0f);
    if (perspHalf <= 0.0f || orthoHalf <= 0.0f) return 0.0f;
    return 1.0f / ((1.0f - s) / perspHalf + s / orthoHalf);
}

FlaggedMatrix imageViewMatrix(const ProjectionCamera& cam) {
    if (!allFinite({cam.f, cam.fovyRad, cam.aspect, cam.zNear, cam.zFar, cam.orthoWidth, cam.blend}))
        return flagged(ProjectionCase::InvalidInput);
    const float t = std::fmin(std::fmax(cam.blend, 0.0f), 1.0f);
    glm::mat4 persp(0.0f), ortho(0.0f);
    if (t < 1.0f) {
        const FlaggedMatrix seed = seedPerspective(cam.f);
        if (!seed.ok()) return flagged(seed.status);
        const FlaggedMatrix gl = perspectiveGl(cam.fovyRad, cam.aspect, cam.zNear, cam.zFar);
        if (!gl.ok()) return gl;
        persp = gl.matrix * (1.0f / cam.f);
    }
    if (t > 0.0f) {
        if (cam.orthoWidth <= 0.0f || cam.aspect <= 0.0f) return flagged(ProjectionCase::EmptyWindow);
        const float halfW = 0.5f * cam.orthoWidth, halfH = halfW / cam.aspect;
        const FlaggedMatrix gl = orthoGl(-halfW, halfW, -halfH, halfH, cam.zNear, cam.zFar);
        if (!gl.ok()) return gl;
        ortho = gl.matrix;
    }
    return {blendProjection(persp, ortho, t) * seedToGlEye(), ProjectionCase::Ok};
}

Depth depthPerspective(float distance, float zNear, float zFar) {
    Depth d;
    if (!allFinite({distance, zNear, zFar})) {
        d.status = ProjectionCase::InvalidInput;
        return d;
    }
    if (zNear <= 0.0f || zFar <= 0.0f) {
        d.status = ProjectionCase::NearNotPositive;
        return d;
    }
    if (zNear >= zFar) {
        d.status = ProjectionCase::NearNotBeforeFar;
        return d;
    }
    // w = distance: on the eye plane there is nothing to divide by.
    if (std::fabs(distance) <= 1e-6f) {
        d.status = ProjectionCase::OnEyePlane;
        return d;
    }
    const float near = zNear, far = zFar;
    d.ndc = (far + near) / (far - near) - 2.0f * far * near / ((far - near) * distance);
    d.window = 0.5f * (d.ndc + 1.0f);
    d.valid = std::isfinite(d.ndc);
    if (!d.valid) {
        d.ndc = d.window = 0.0f;
        d.status = ProjectionCase::OnEyePlane;
        return d;
    }
    d.status = distance > 0.0f ? ProjectionCase::Ok : ProjectionCase::BehindEye;
    return d;
}

Depth depthOrtho(float distance, float zNear, float zFar) {
    Depth d;
    if (!allFinite({distance, zNear, zFar})) {
        d.status = ProjectionCase::InvalidInput;
        return d;
    }
    if (zNear >= zFar) {
        d.status = ProjectionCase::NearNotBeforeFar;
        return d;
    }
    d.ndc = (2.0f * distance - (zFar + zNear)) / (zFar - zNear);
    d.window = 0.5f * (d.ndc + 1.0f);
    d.valid = std::isfinite(d.ndc);
    if (!d.valid) {
        d.ndc = d.window = 0.0f;
        d.status = ProjectionCase::InvalidInput;
    }
    return d;
}

}  // namespace ms::math
