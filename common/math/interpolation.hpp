// Chapter 3.3 — colour interpolation (slides "L'interpolation de couleurs",
// "flat shading", "Gouraud shading", "Phong shading").
//
// "Une carte graphique manipule des géométries discrètes (surfaces maillées par
// des triangles) : comment fait-elle pour déterminer la couleur en tout point
// d'un triangle ? Elle réalise une interpolation entre les sommets du triangle."
//
//   barycentric:  P = λ1·A + λ2·B + λ3·C,  λ1 + λ2 + λ3 = 1
//                 λ1 = area(P,B,C) / area(A,B,C), λ2 = area(A,P,C) / area(A,B,C),
//                 λ3 = area(A,B,P) / area(A,B,C)             (signed areas)
//   flat:         C_triangle = (C1 + C2 + C3) / 3             "la couleur moyenne des 3 sommets"
//   Gouraud:      C(P) = λ1·C1 + λ2·C2 + λ3·C3                 colours lit at the vertices
//   Phong:        n(P) = normalize(λ1·n1 + λ2·n2 + λ3·n3)      normals (and colours)
//                 C(P) = lighting(P, n(P))                     interpolated, lit per point
//   perspective-correct (λ measured on screen, w_i the clip-space w of vertex i):
//                 λi' = (λi / wi) / (λ1/w1 + λ2/w2 + λ3/w3)
//
// OpenGL's other "flat" meanings, which students meet in practice:
//   provoking vertex: the `flat` qualifier keeps one vertex's value (by default
//                     the last one, GL_LAST_VERTEX_CONVENTION);
//   face normal:      lighting with n = normalize((B - A) x (C - A)).
//
// The lighting model itself lives in math/lighting.hpp; here it is a parameter
// (VertexShade), so that each shading mode says only *where* lighting happens.
#pragma once

#include <array>
#include <functional>
#include <glm/glm.hpp>

namespace ms::math {

// Below this relative area a triangle is treated as degenerate (a segment or a point).
constexpr float kDegenerateEps = 1e-7f;
// Below this value a clip-space w (or Σ λi/wi) cannot be divided by.
constexpr float kMinClipW = 1e-6f;
constexpr float kThird = 1.0f / 3.0f;

// Why a set of barycentric coordinates could not be computed as asked.
enum class BaryStatus {
    Ok,
    DegenerateTriangle,  // zero area: λ are set to (1/3, 1/3, 1/3), the centroid's
    VertexBehindEye,     // some w <= 0: perspective correction is undefined, λ left as on screen
};

// Barycentric coordinates (λ1, λ2, λ3) of a point with respect to a triangle (A, B, C).
struct Barycentric {
    glm::vec3 lambda{kThird};
    BaryStatus status = BaryStatus::Ok;
    bool ok() const { return status == BaryStatus::Ok; }
};

// The reason a person reads for a status: ui::describe (ui/math_names.hpp).

// Twice the signed area of the 2D triangle (a, b, c): positive when counter-clockwise.
float signedArea2(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c);

// Barycentric coordinates of p in the screen (2D) triangle (a, b, c), by ratios of signed areas.
// p may be outside the triangle: some λ are then negative.
Barycentric barycentric(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c);

// Barycentric coordinates of p in the 3D triangle (a, b, c). p is first projected
// orthogonally onto the triangle's plane (the areas are measured in that plane).
Barycentric barycentric(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// True when p lies in the triangle, edges included (all λ >= -tol), and the triangle is not degenerate.
bool inside(const Barycentric& bary, float tol = 1e-6f);

// Σ λi·vi: the interpolated value (colour, normal, position, scalar).
float interpolate(const glm::vec3& lambda, float v1, float v2, float v3);
glm::vec2 interpolate(const glm::vec3& lambda, const glm::vec2& v1, const glm::vec2& v2, const glm::vec2& v3);
glm::vec3 interpolate(const glm::vec3& lambda, const glm::vec3& v1, const glm::vec3& v2, const glm::vec3& v3);

// Screen-linear λ -> perspective-correct λ' (see header), given the clip-space w of each vertex.
// The result is the 3D barycentric coordinates of the surface point seen at that pixel.
Barycentric perspectiveCorrect(const glm::vec3& lambdaScreen, const glm::vec3& wClip);

// ---------------------------------------------------------------------------------------------
// The shading modes: where the lighting is evaluated and what is interpolated.

enum class ShadingMode {
    FlatMean,        // course: triangle colour = mean of its 3 vertex colours
    Gouraud,         // course: lit at the vertices, colours interpolated
    Phong,           // course: normals (and colours) interpolated, lit per fragment
    FlatProvoking,   // OpenGL `flat`: the provoking (last) vertex's lit colour
    FlatFaceNormal,  // lit per fragment with the triangle's face normal
};
constexpr int kShadingModeCount = 5;

// A mode's name as a person reads it ("flat (mean)", "Gouraud", ...): ui::shadingModeName
// (ui/math_names.hpp).

// What the rasterizer knows at a vertex: position, unit normal, intrinsic colour.
struct ShadedVertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 color{1.0f};
};
using Triangle = std::array<ShadedVertex, 3>;

// The lighting model, evaluated at one point: (position, unit normal, intrinsic colour) -> colour.
using VertexShade = std::function<glm::vec3(const glm::vec3& position, const glm::vec3& normal,
                                            const glm::vec3& color)>;

// Flat shading as the course defines it: (C1 + C2 + C3) / 3.
glm::vec3 flatMean(const glm::vec3& c1, const glm::vec3& c2, const glm::vec3& c3);

// OpenGL's `flat` qualifier under the default GL_LAST_VERTEX_CONVENTION: the third vertex's value.
glm::vec3 provokingVertex(const glm::vec3& c1, const glm::vec3& c2, const glm::vec3& c3);

// Unit face normal normalize((b - a) x (c - a)), front face counter-clockwise.
struct FaceNormal {
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    bool degenerate = false;  // zero-area triangle: normal left as (0, 0, 1)
};
FaceNormal faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// Phong's interpolated normal normalize(Σ λi·ni). When the sum vanishes (opposite
// normals), `fallback` is returned and `degenerate` is set.
struct InterpolatedNormal {
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    bool degenerate = false;
};
InterpolatedNormal interpolateNormal(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2,
                                     const glm::vec3& n3, const glm::vec3& fallback);

// Colour of the point of barycentric coordinates `lambda` (3D, i.e. already perspective-
// corrected) in triangle `tri`, under `mode`, with lighting model `shade`.
glm::vec3 shadePoint(ShadingMode mode, const Triangle& tri, const glm::vec3& lambda, const VertexShade& shade);

}  // namespace ms::math
