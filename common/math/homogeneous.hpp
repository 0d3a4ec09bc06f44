// Chapter 1.1 — homogeneous coordinates (slides "Les coordonnées homogènes",
// "Formalisation", "Des coordonnées homogènes aux coordonnées 3D").
//
//   A = (x_A, y_A, z_A, w_A)
//   A ≡ B  <=>  ∃ k ∈ ℝ : x_A = k.x_B, y_A = k.y_B, z_A = k.z_B, w_A = k.w_B
//   sum: coordinate by coordinate;  scalar product: every coordinate times k
//   3D -> homogeneous: add w = 1
//   homogeneous -> 3D: divide every coordinate by w (if not zero), drop w
#pragma once

#include <glm/glm.hpp>

namespace ms::math {

// Below this |w| a homogeneous point is treated as a point at infinity.
constexpr float kInfinityEps = 1e-6f;

// 3D -> homogeneous: "Ajouter w = 1".
glm::vec4 toHomogeneous(const glm::vec3& p);

// The result of "normaliser puis ôter w".
struct Cartesian {
    bool atInfinity = false;  // w == 0: the vector is a direction, not a point
    glm::vec3 point{0.0f};    // (x/w, y/w, z/w) when !atInfinity
    glm::vec3 direction{0.0f};  // unit (x, y, z) when atInfinity (zero if x=y=z=0)
};

// homogeneous -> 3D. Never divides by (near) zero.
Cartesian toCartesian(const glm::vec4& a, float eps = kInfinityEps);

// Divides every coordinate by w (w must not be zero): (x/w, y/w, z/w, 1).
glm::vec4 normalize(const glm::vec4& a);

// The course's equality: A ≡ B iff A = k·B for some real k (k ≠ 0).
// When true and `k` is given, writes that k. (0,0,0,0) is equal to nothing.
bool homogeneousEqual(const glm::vec4& a, const glm::vec4& b, float tol = 1e-5f, float* k = nullptr);

// "La somme": coordinate by coordinate.
glm::vec4 add(const glm::vec4& a, const glm::vec4& b);

// "La multiplication par un scalaire": every coordinate times k.
glm::vec4 scale(float k, const glm::vec4& a);

// q = T·p, the 4x4 product written out (row i of T dotted with p).
glm::vec4 apply(const glm::mat4& t, const glm::vec4& p);

}  // namespace ms::math
