// Chapter 1.3 — projections (slides "La projection perspective", "La projection orthographique"),
// and the OpenGL matrices that do the same job.
//
// The seed (image plane (i, j) at distance f from the origin along k; the eye is the origin
// and looks along k):
//   perspective   M = rows [1 0 0 0] [0 1 0 0] [0 0 1 0] [0 0 1/f 0]
//                 (x, y, z, 1) -> (x, y, z, z/f) ≡ (f·x/z, f·y/z, f, 1)
//   orthographic  M = rows [1 0 0 0] [0 1 0 0] [0 0 0 f] [0 0 0 1]
//                 (x, y, z, 1) -> (x, y, f, 1)
//   then "normaliser": divide by w (slide 1.1), which is what makes parallel lines meet.
//
// OpenGL (eye looking along -z, clip coordinates, NDC in [-1, 1]^3). Its planes are written
// near and far, its window left, right, bottom, top: in this chapter f is only the slide's
// image-plane distance, and t only the blend below.
//   glFrustum(left, right, bottom, top, near, far)
//     = rows [2·near/(right-left) 0 (right+left)/(right-left) 0]
//            [0 2·near/(top-bottom) (top+bottom)/(top-bottom) 0]
//            [0 0 -(far+near)/(far-near) -2·far·near/(far-near)] [0 0 -1 0]
//   gluPerspective(fovy, aspect, near, far) = glFrustum with top = near·tan(fovy/2), right = top·aspect
//   glOrtho(left, right, bottom, top, near, far)
//     = rows [2/(right-left) 0 0 -(right+left)/(right-left)] [0 2/(top-bottom) 0 -(top+bottom)/(top-bottom)]
//            [0 0 -2/(far-near) -(far+near)/(far-near)] [0 0 0 1]
//   posNdc = posClip.xyz / posClip.w;  depth in the window = (z_ndc + 1) / 2
//
// Hard cases never give NaN: every result carries a ProjectionCase the demo can explain.
#pragma once

#include <glm/glm.hpp>

namespace ms::math {

// Below this |f| the seed's 1/f is not computed: the image plane passes through the eye.
constexpr float kMinFocal = 1e-4f;

// What happened to a matrix or a point. Ok is the only case with nothing to explain.
enum class ProjectionCase {
    Ok,
    // About a point (or a direction) being projected:
    BehindEye,         // w < 0: divided, but the image is flipped through the eye (not visible)
    OnEyePlane,        // w = 0 for a point: no finite image, it runs off to infinity
    ParallelToImage,   // w = 0 for a direction (parallel to the plane, or orthographic): no vanishing point
    // About the seed's matrices:
    FocalTooSmall,     // |f| < kMinFocal: 1/f is undefined, every image collapses onto the eye
    FocalNegative,     // f < 0: the image plane lies behind the eye
    // About OpenGL's matrices:
    NearNotBeforeFar,  // zNear >= zFar
    NearNotPositive,   // perspective with zNear <= 0 (or zFar <= 0)
    BadFieldOfView,    // fovy outside (0, pi)
    EmptyWindow,       // left = right, bottom = top, or aspect <= 0
    // About anything:
    InvalidInput,      // a NaN or an infinity was given
};

// A case's stable key, for --report and the exercises: "behind_eye". Its name and explanation as
// a person reads them are ui::caseName and ui::explain (ui/math_names.hpp).
const char* caseKey(ProjectionCase c);

// A matrix and what is wrong with it, if anything. When status is not Ok, `matrix` is still
// finite (its documentation says what it holds) so that a demo keeps drawing.
struct FlaggedMatrix {
    glm::mat4 matrix{1.0f};
    ProjectionCase status = ProjectionCase::Ok;
    bool ok() const { return status == ProjectionCase::Ok; }
};

// A point (or direction) taken through a matrix and the division by w.
struct Projected {
    ProjectionCase status = ProjectionCase::Ok;
    glm::vec4 posHomogeneous{0.0f};  // M·p, before the division
    bool divided = false;            // true when posProjected = M·p / w was computed
    glm::vec3 posProjected{0.0f};    // M·p / w (the w coordinate, 1, is dropped)
    glm::vec3 runOffDir{0.0f};       // when w = 0: unit direction of M·p's (x, y, z), or zero
};

// ---- The seed's matrices -------------------------------------------------------------------

// "La projection perspective": plane (i, j) at distance f along k; last row (0, 0, 1/f, 0).
// FocalNegative: the matrix is the seed's, with f < 0. FocalTooSmall (|f| < kMinFocal): the
// matrix is f·M, the same projective transformation (slide 1.1: A ≡ k·A) in the form that
// stays finite, and whose f -> 0 limit sends every point onto the eye.
FlaggedMatrix seedPerspective(float f);

// "La projection orthographique": third row (0, 0, 0, f); every point lands on z = f.
FlaggedMatrix seedOrthographic(float f);

// ---- The division by w ---------------------------------------------------------------------

// "Normaliser": posProjected = posHomogeneous.xyz / w when w > eps (Ok) or w < -eps
// (BehindEye, still divided); |w| <= eps gives OnEyePlane with runOffDir; NaN/inf gives
// InvalidInput.
Projected divideByW(const glm::vec4& posHomogeneous, float eps = 1e-6f);

// q = M·(p, 1), then the division by w.
Projected projectPoint(const glm::mat4& m, const glm::vec3& p);

// The vanishing point of every line p + s·dir (any p): the image of the direction
// (dir, 0), the point at infinity those lines share. ParallelToImage when M·(dir, 0) has
// w = 0 (dir parallel to the image plane, or any dir under an orthographic matrix).
Projected vanishingPoint(const glm::mat4& m, const glm::vec3& dir);

// ---- Between perspective and orthographic --------------------------------------------------

// (1 - t)·persp + t·ortho, t clamped to [0, 1]. For the seed's matrices this is a
// perspective whose eye has moved back along -k by seedBlendEyeBack(f, t), the image plane
// staying at z = f: as t -> 1 the eye goes to infinity and the rays become parallel.
glm::mat4 blendProjection(const glm::mat4& persp, const glm::mat4& ortho, float t);

// How far behind the origin the blended seed matrix puts the eye: t·f / (1 - t).
// Returns false (and leaves *eyeBack alone) at t >= 1: the eye is at infinity.
bool seedBlendEyeBack(float f, float t, float* eyeBack);

// ---- What OpenGL uses ----------------------------------------------------------------------

// glFrustum, written out. Invalid input: identity matrix and the case.
FlaggedMatrix frustumGl(float left, float right, float bottom, float top, float zNear, float zFar);

// gluPerspective / glm::perspective, written out (fovy in radians).
FlaggedMatrix perspectiveGl(float fovyRad, float aspect, float zNear, float zFar);

// glOrtho / glm::ortho, written out.
FlaggedMatrix orthoGl(float left, float right, float bottom, float top, float zNear, float zFar);

// The seed's f and OpenGL's field of view describe the same camera once the picture window
// is fixed: a window of half-height h on the plane at distance f is seen under
// fovy = 2·atan(h / f), and GL's focal term cot(fovy / 2) equals f / h.
float fovyFromFocal(float f, float halfHeight);   // radians; 0 when f <= 0 or h <= 0
float focalFromFovy(float fovyRad);               // cot(fovy / 2); 0 outside (0, pi)

// ---- The picture the demo renders ----------------------------------------------------------

// The seed's eye looks along +k, OpenGL's along -z: a half-turn about j takes one frame to
// the other, (x, y, z) -> (-x, y, -z) (both right-handed, so i points left as seen by the eye).
glm::mat4 seedToGlEye();

// Half-size of the picture window on the plane z = f while blending: the harmonic blend
// 1 / ((1 - t)/perspHalf + t/orthoHalf); at t = 0 or 1 only that end's half-size counts.
// 0 when a half-size that counts is not positive.
float blendHalfExtent(float perspHalf, float orthoHalf, float t);

// One camera described both ways: the seed's plane at f, OpenGL's fovy / aspect / near / far
// and the orthographic window width, and the blend t (0 perspective, 1 orthographic).
struct ProjectionCamera {
    float f = 1.0f;
    float fovyRad = 1.0f;
    float aspect = 1.0f;
    float zNear = 0.1f;
    float zFar = 100.0f;
    float orthoWidth = 4.0f;
    float blend = 0.0f;
};

// The clip matrix for points given in the seed's frame:
//   blendProjection(perspectiveGl / f, orthoGl(width), t) · seedToGlEye().
// Dividing GL's perspective by f changes nothing on its own (A ≡ k·A) but makes the blend the
// seed's: the eye moves back by seedBlendEyeBack(f, t) and the picture is the seed's image on
// z = f divided by the blended half-window (x flipped by the half-turn). Flags: the seed's f
// (while t < 1), perspectiveGl's (while t < 1), orthoGl's (while t > 0), EmptyWindow for a
// width <= 0. A flagged camera gives the identity matrix.
FlaggedMatrix imageViewMatrix(const ProjectionCamera& cam);

// Depth of a point at `distance` in front of the eye (distance = -z_eye), after the division
// by w: z_ndc in [-1, 1] between zNear and zFar; window depth = (z_ndc + 1) / 2.
struct Depth {
    ProjectionCase status = ProjectionCase::Ok;
    bool valid = false;  // ndc and window computed
    float ndc = 0.0f;
    float window = 0.0f;
};
// Perspective: z_ndc = (far + near)/(far - near) - 2·far·near / ((far - near)·distance), non-linear in distance.
Depth depthPerspective(float distance, float zNear, float zFar);
// Orthographic: z_ndc = (2·distance - (far + near)) / (far - near), linear in distance.
Depth depthOrtho(float distance, float zNear, float zFar);

}  // namespace ms::math
