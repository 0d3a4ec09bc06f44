// Chapter 2 — representing rotations. Slides "Les manières de représenter une rotation",
// "Les angles d'Euler ou de Cardan", "Le format axe-angle", "Les quaternions",
// "Les matrices de rotation", "Les rotations : synthèse"; built on the elementary rotations of
// chapter 1.2 ("Les rotations", the R_3x3 block of M = [R 0; 0 1]).
//
//   Euler / Cardan : a triplet of angles about the frame's elementary axes (3 numbers)
//   axis-angle     : an axis u (unit) and an angle θ (3 (4) numbers)
//   quaternion     : Q = w + x.i + y.j + z.k, unit, Q and −Q the same rotation (4 numbers)
//   matrix         : [r11 r12 r13; r21 r22 r23; r31 r32 r33], RᵀR = I, det R = 1 (9 numbers)
//
// Every conversion between the four is written out here; nothing calls a library to do it.
// Angles are in radians (names end in Rad); degrees are converted by the caller.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "math/transforms.hpp"

namespace ms::math {

// ---------------------------------------------------------------- elementary rotations
// The frame (O, i, j, k) of the slides (Axis::I, J, K) and its elementary rotations α about i,
// β about j, γ about k come from chapter 1.2 (math/transforms.hpp, slide "Les rotations").
glm::vec3 axisVector(Axis axis);

// The R_3x3 block of M = [R 0; 0 1] for the elementary rotation about `axis`.
glm::mat3 elementaryRotation(Axis axis, float angleRad);

// Wraps an angle into (−π, π].
float wrapAngleRad(float angleRad);

// ---------------------------------------------------------------- Euler / Cardan angles
// "Différentes conventions": the order of the three axes, and whether each rotation turns
// about the body's moving axes (intrinsic) or the world's fixed axes (extrinsic).
enum class EulerSequence {
    // The slide's letters of "Les rotations" (α about i, β about j, γ about k), in the order applied:
    ZYX,  // the slide's aeronautical Euler angles (« aéronautiques », not its « nautiques »):
          // R_k(γ)·R_j(β)·R_i(α), yaw γ (lacet), pitch β (tangage), roll α (roulis)
    XYZ,  // Cardan angles: R_i(α)·R_j(β)·R_k(γ)
    ZXZ,  // proper Euler angles (beyond the slide): R_k(γ)·R_i(α)·R_k(γ′), precession, nutation, spin
};
enum class EulerFrame { Intrinsic, Extrinsic };

struct EulerConvention {
    EulerSequence sequence = EulerSequence::ZYX;
    EulerFrame frame = EulerFrame::Intrinsic;
};

// The angles are always (e1, e2, e3): en is the n-th rotation applied, about the n-th axis of
// the sequence (Z-Y-X: (γ, β, α)). Intrinsic: R = R_a1(e1)·R_a2(e2)·R_a3(e3). Extrinsic:
// R = R_a3(e3)·R_a2(e2)·R_a1(e1).
std::array<Axis, 3> eulerAxes(EulerSequence sequence);
bool isProperEuler(EulerSequence sequence);        // first axis == third axis (Z-X-Z)
EulerSequence reversedSequence(EulerSequence sequence);  // Z-Y-X <-> X-Y-Z, Z-X-Z <-> Z-X-Z

// Below this, cos e2 (Cardan) or sin e2 (proper Euler) counts as zero: the gimbal lock.
constexpr float kGimbalLockEps = 1e-5f;

// True when the middle angle sits at the lock: e2 = ±90° (Z-Y-X, X-Y-Z), e2 = 0° or 180° (Z-X-Z).
bool atGimbalLock(const glm::vec3& anglesRad, EulerConvention convention);

glm::mat3 eulerToMatrix(const glm::vec3& anglesRad, EulerConvention convention);

// Reading the angles back from a matrix ("ambigüité de certaines configurations").
struct EulerResult {
    glm::vec3 anglesRad{0.0f};  // e1, e3 in (−π, π]; e2 in [−π/2, π/2] (Cardan) or [0, π] (Euler)
    bool gimbalLock = false;    // e1 and e3 turn about one axis: only their sum (or difference)
                                // is fixed; the outer ring's angle is set to 0
    glm::vec3 alternativeRad{0.0f};  // the other triplet with the same matrix (when !gimbalLock)
};
EulerResult matrixToEuler(const glm::mat3& r, EulerConvention convention);

// The same two triplets differ by (π, π − 2·e2, π) (Cardan) or (π, −2·e2, π) (Euler).
glm::vec3 alternativeEuler(const glm::vec3& anglesRad, EulerSequence sequence);

// The three ring axes of a gimbal for this convention, in world coordinates: the axis each
// angle currently turns about. Intrinsic: u1 = a1, u2 = R1·a2, u3 = R1·R2·a3.
// Extrinsic: u1 = R3·R2·a1, u2 = R3·a2, u3 = a3.
std::array<glm::vec3, 3> gimbalAxes(const glm::vec3& anglesRad, EulerConvention convention);

// The Jacobian J of the map from angle rates to angular velocity, ω = J·(e1', e2', e3'):
// its columns are the gimbal axes above.
glm::mat3 eulerRateJacobian(const glm::vec3& anglesRad, EulerConvention convention);

// Singular values of a 3x3 matrix (σ1 ≥ σ2 ≥ σ3 ≥ 0) and its numerical rank.
struct SingularValues {
    glm::vec3 sigma{0.0f};
    int rank = 0;  // how many σ exceed kRankTol·max(σ1, 1)
};
constexpr float kRankTol = 1e-5f;
SingularValues singularValues(const glm::mat3& m);

// ---------------------------------------------------------------- axis-angle
struct AxisAngle {
    glm::vec3 axis{1.0f, 0.0f, 0.0f};  // u, unit length
    float angleRad = 0.0f;             // θ
};

struct AxisAngleResult {
    AxisAngle axisAngle;
    bool axisUndefined = false;  // θ = 0 (mod 2π): every axis gives the identity; axis set to i
    bool halfTurn = false;       // θ = π: (u, π) and (−u, π) are the same rotation
};

// Rodrigues: R = I + sin θ·[u]x + (1 − cos θ)·[u]x². A zero axis gives the identity.
glm::mat3 axisAngleToMatrix(const AxisAngle& axisAngle);
// θ from the trace, u from the antisymmetric part (or, near θ = π, the symmetric part).
AxisAngleResult matrixToAxisAngle(const glm::mat3& r);

// ---------------------------------------------------------------- quaternions
// Q = w + x.i + y.j + z.k is stored in glm::quat(w, x, y, z); every operation is written below.
glm::quat quatMultiply(const glm::quat& a, const glm::quat& b);  // Hamilton product
glm::quat quatConjugate(const glm::quat& q);                     // w − x.i − y.j − z.k
float quatDot(const glm::quat& a, const glm::quat& b);
float quatNorm(const glm::quat& q);
// Q / ‖Q‖; the zero quaternion (no rotation at all) gives the identity 1.
glm::quat quatNormalize(const glm::quat& q);
// v' = Q·(0, v)·Q*  (Q normalized first).
glm::vec3 quatRotate(const glm::quat& q, const glm::vec3& v);

glm::mat3 quatToMatrix(const glm::quat& q);  // Q normalized first
// Shepperd's method: divides by the largest of 4w², 4x², 4y², 4z². Returns w ≥ 0.
glm::quat matrixToQuat(const glm::mat3& r);

// Q = cos(θ/2) + sin(θ/2)·(u_x.i + u_y.j + u_z.k). A zero axis gives 1.
glm::quat axisAngleToQuat(const AxisAngle& axisAngle);
// θ = 2·atan2(‖(x, y, z)‖, w) in [0, 2π]: −Q gives (−u, 2π − θ), the same rotation.
AxisAngleResult quatToAxisAngle(const glm::quat& q);

// The product of the three elementary quaternions, in the matrices' order.
glm::quat eulerToQuat(const glm::vec3& anglesRad, EulerConvention convention);
// Through the matrix entries the angles are read from (see matrixToEuler).
EulerResult quatToEuler(const glm::quat& q, EulerConvention convention);

// Euler <-> axis-angle, through the quaternion and the matrix above.
AxisAngleResult eulerToAxisAngle(const glm::vec3& anglesRad, EulerConvention convention);
EulerResult axisAngleToEuler(const AxisAngle& axisAngle, EulerConvention convention);

// ---------------------------------------------------------------- matrix checks
float determinant3(const glm::mat3& m);         // rule of Sarrus, written out
float orthonormalityError(const glm::mat3& m);  // ‖RᵀR − I‖ (Frobenius norm)

// ---------------------------------------------------------------- interpolation ("continuité")
// The angle of the rotation taking a to b, in [0, π] (Q and −Q give the same answer).
float angleBetweenRad(const glm::quat& a, const glm::quat& b);

// Euler lerp: each angle interpolated on its own, (1 − t)·e0 + t·e1.
glm::vec3 eulerLerp(const glm::vec3& anglesRad0, const glm::vec3& anglesRad1, float t);

struct QuatInterpolation {
    glm::quat q{1.0f, 0.0f, 0.0f, 0.0f};
    bool flipped = false;    // shortest path: Q1 replaced by −Q1 because Q0·Q1 < 0
    bool ambiguous = false;  // long path between Q and −Q: a full turn about no particular axis
};
// slerp(Q0, Q1, t) = [sin((1 − t)Ω)·Q0 + sin(tΩ)·Q1] / sin Ω, cos Ω = Q0·Q1.
QuatInterpolation slerp(const glm::quat& q0, const glm::quat& q1, float t, bool shortestPath);
// nlerp(Q0, Q1, t) = normalize((1 − t)·Q0 + t·Q1).
QuatInterpolation nlerp(const glm::quat& q0, const glm::quat& q1, float t, bool shortestPath);

// Element-wise (1 − t)·A + t·B: not a rotation in between (see determinant3, orthonormalityError).
glm::mat3 matrixLerp(const glm::mat3& a, const glm::mat3& b, float t);

}  // namespace ms::math
