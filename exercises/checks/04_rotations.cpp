// Checks of chapter 2's exercises: Euler Z-Y-X -> matrix, axis-angle -> quaternion,
// quaternion -> matrix, slerp. Rotations are compared by what they do to vectors (Q and −Q
// alike), with RᵀR = I, det R = 1 and |Q| = 1 among the compared values.
#include <cmath>

#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/rotations.hpp"
#include "math/rows.hpp"

namespace ms::exercise {
namespace {

using math::Axis;
using Euler = glm::mat3(const glm::vec3&);
using AxisToQuat = glm::quat(const math::AxisAngle&);
using QuatToMat = glm::mat3(const glm::quat&);
using Slerp = glm::quat(const glm::quat&, const glm::quat&, float);
constexpr float kPi = 3.14159265358979f;
const math::EulerConvention kZyx{math::EulerSequence::ZYX, math::EulerFrame::Intrinsic};

glm::mat3 refEuler(const glm::vec3& a) { return math::eulerToMatrix(a, kZyx); }
glm::quat refAxisToQuat(const math::AxisAngle& aa) { return math::axisAngleToQuat(aa); }
glm::mat3 refQuatToMat(const glm::quat& q) { return math::quatToMatrix(q); }
glm::quat refSlerp(const glm::quat& a, const glm::quat& b, float t) { return math::slerp(a, b, t, true).q; }

// ---- the known mistakes, once each
glm::mat3 eulerReversed(const glm::vec3& a) {  // R_i(α)·R_j(β)·R_k(γ)
    return math::elementaryRotation(Axis::I, a.z) * math::elementaryRotation(Axis::J, a.y) *
           math::elementaryRotation(Axis::K, a.x);
}
glm::mat3 eulerTransposed(const glm::vec3& a) { return glm::transpose(math::eulerToMatrix(a, kZyx)); }
glm::mat3 eulerDegrees(const glm::vec3& a) { return math::eulerToMatrix(a * (kPi / 180.0f), kZyx); }
glm::quat axisToQuatFullAngle(const math::AxisAngle& aa) {  // cos θ + sin θ·u
    glm::vec3 v = std::sin(aa.angleRad) * aa.axis;
    return glm::quat(std::cos(aa.angleRad), v.x, v.y, v.z);
}
glm::quat axisToQuatSwapped(const math::AxisAngle& aa) {  // sin(θ/2) + cos(θ/2)·u
    glm::vec3 v = std::cos(aa.angleRad / 2) * aa.axis;
    return glm::quat(std::sin(aa.angleRad / 2), v.x, v.y, v.z);
}
glm::mat3 quatToMatTransposed(const glm::quat& q) { return glm::transpose(math::quatToMatrix(q)); }
glm::mat3 quatToMatNotNormalised(const glm::quat& q) {  // the unit formula on a non-unit Q
    float w = q.w, x = q.x, y = q.y, z = q.z;
    return math::mat3FromRows(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
                              2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),  //
                              2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
}
glm::mat3 quatToMatNoTwo(const glm::quat& q) {  // the factor 2 forgotten
    glm::quat u = math::quatNormalize(q);
    float w = u.w, x = u.x, y = u.y, z = u.z;
    return math::mat3FromRows(1 - (y * y + z * z), x * y - w * z, x * z + w * y,  //
                              x * y + w * z, 1 - (x * x + z * z), y * z - w * x,  //
                              x * z - w * y, y * z + w * x, 1 - (x * x + y * y));
}
glm::quat slerpNoFallback(const glm::quat& a, const glm::quat& b, float t) {  // sin Ω divides even when Ω = 0
    glm::quat c = b;
    float d = math::quatDot(a, b);
    if (d < 0) { c = -b; d = -d; }
    float omega = std::acos(d);
    float s0 = std::sin((1 - t) * omega), s1 = std::sin(t * omega), s = std::sin(omega);
    return glm::quat((s0 * a.w + s1 * c.w) / s, (s0 * a.x + s1 * c.x) / s, (s0 * a.y + s1 * c.y) / s,
                     (s0 * a.z + s1 * c.z) / s);
}
glm::quat slerpLongPath(const glm::quat& a, const glm::quat& b, float t) { return math::slerp(a, b, t, false).q; }
glm::quat slerpNlerp(const glm::quat& a, const glm::quat& b, float t) { return math::nlerp(a, b, t, true).q; }
glm::quat slerpBackwards(const glm::quat& a, const glm::quat& b, float t) { return math::slerp(a, b, 1 - t, true).q; }

glm::quat randomQuat(Rng& rng) {
    glm::vec3 u = rng.unit();
    return math::axisAngleToQuat({u, rng.nice(-3.0f, 3.0f)});
}

std::vector<Case> eulerCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<glm::vec3> angles = {{0, 0, 0}, {kPi / 2, 0, 0}, {0, kPi / 2, 0}, {0, 0, kPi / 2},
                                     {0.3f, kPi / 2, 0.5f} /* gimbal lock */, {1.0f, -kPi / 2, -0.4f}};
    for (int i = 0; i < 5; ++i) angles.push_back({rng.nice(-3, 3), rng.nice(-1.5f, 1.5f), rng.nice(-3, 3)});
    std::vector<Case> cases;
    for (const glm::vec3& a : angles)
        cases.push_back({"eulerZyxToMatrix((γ, β, α) = " + fmt(a) + " rad)", "(γ, β, α) = " + fmt(a) + " rad",
                         [a](const Impl& impl) { return rotationActing(fnOf<Euler>(impl)(a)); }});
    return cases;
}

std::vector<Case> axisCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<math::AxisAngle> in = {
        {{0, 0, 1}, kPi / 2}, {{1, 0, 0}, 0.0f}, {{0, 1, 0}, kPi}, {{0, 0, 1}, 2 * kPi}, {{1, 0, 0}, -kPi / 3}};
    for (int i = 0; i < 5; ++i) in.push_back({rng.unit(), rng.nice(-3, 3)});
    std::vector<Case> cases;
    for (const math::AxisAngle& aa : in)
        cases.push_back({"axisAngleToQuat(u = " + fmt(aa.axis) + ", θ = " + fmt(aa.angleRad) + ")",
                         "u = " + fmt(aa.axis) + ", θ = " + fmt(aa.angleRad) + " rad",
                         [aa](const Impl& impl) { return quatActing(fnOf<AxisToQuat>(impl)(aa)); }});
    return cases;
}

std::vector<Case> quatCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<glm::quat> in = {glm::quat(1, 0, 0, 0), math::axisAngleToQuat({{0, 0, 1}, kPi / 2})};
    for (int i = 0; i < 4; ++i) in.push_back(randomQuat(rng));
    glm::quat q = randomQuat(rng);
    in.push_back(-q);                                           // −Q: the same rotation
    in.push_back(glm::quat(2 * q.w, 2 * q.x, 2 * q.y, 2 * q.z));  // not unit
    std::vector<Case> cases;
    for (const glm::quat& x : in)
        cases.push_back({"quatToMatrix(Q = " + fmt(x) + ")", "Q = " + fmt(x),
                         [x](const Impl& impl) { return rotationActing(fnOf<QuatToMat>(impl)(x)); }});
    return cases;
}

std::vector<Case> slerpCases(std::uint32_t seed) {
    Rng rng(seed);
    struct In { glm::quat a, b; float t; };
    glm::quat z90 = math::axisAngleToQuat({{0, 0, 1}, kPi / 2});
    glm::quat id(1, 0, 0, 0);
    std::vector<In> in = {{id, z90, 0.0f}, {id, z90, 1.0f}, {id, z90, 0.25f},
                          {id, -z90, 0.25f} /* Q0·Q1 < 0: the shortest path needs −Q1 */,
                          {z90, math::axisAngleToQuat({{0, 0, 1}, kPi / 2 + 1e-4f}), 0.5f} /* Ω ≈ 0 */,
                          {id, id, 0.5f} /* Q0 = Q1: Ω = 0, sin Ω = 0 */};
    for (int i = 0; i < 5; ++i) in.push_back({randomQuat(rng), randomQuat(rng), rng.nice(0.1f, 0.9f)});
    std::vector<Case> cases;
    for (const In& x : in)
        cases.push_back({"slerp(Q0 = " + fmt(x.a) + ", Q1 = " + fmt(x.b) + ", t = " + fmt(x.t) + ")",
                         "Q0 = " + fmt(x.a) + ", Q1 = " + fmt(x.b) + ", t = " + fmt(x.t) +
                             " (Q0·Q1 = " + fmt(math::quatDot(x.a, x.b)) + ")",
                         [x](const Impl& impl) { return quatActing(fnOf<Slerp>(impl)(x.a, x.b, x.t)); }});
    return cases;
}

}  // namespace

const Exercise& eulerExercise() {
    static const Exercise ex{
        "euler_zyx",
        "04_rotations",
        Kind::Cpp,
        "eulerZyxToMatrix",
        N_("Euler angles (Z-Y-X) to a rotation matrix"),
        N_("one convention of the slide as a product of elementary rotations, and the gimbal lock"),
        "rotations",
        {N_("Intrinsic Z-Y-X: first yaw γ about k, then pitch β about the new j, then roll α about the newest i — "
            "written left to right."),
         N_("In the rotations demo, set the pitch β to 90°: yaw γ and roll α turn about the same axis (gimbal lock)."),
         N_("elementaryRotation(Axis::K, γ) * elementaryRotation(Axis::J, β) * elementaryRotation(Axis::I, α), or the "
            "same with your own 3x3 matrices.")},
        cpp<Euler>(&refEuler),
        {{"reversed", N_("the product in the reverse order (R_i(α)·R_j(β)·R_k(γ))"),
          N_("Intrinsic rotations are written in the order they are named: R_k(γ) first on the left."),
          cpp<Euler>(&eulerReversed)},
         {"transposed", N_("the matrix is transposed (the inverse rotation)"),
          N_("Check one elementary rotation: R_k(90°) takes i to j."), cpp<Euler>(&eulerTransposed)},
         {"degrees", N_("the angles, already in radians, converted as if they were degrees"),
          N_("The angles are in radians already."), cpp<Euler>(&eulerDegrees)}},
        eulerCases};
    return ex;
}

const Exercise& axisAngleExercise() {
    static const Exercise ex{
        "axis_angle_to_quat",
        "04_rotations",
        Kind::Cpp,
        "axisAngleToQuat",
        N_("Axis-angle to a quaternion"),
        N_("the quaternion of a rotation, its half angle, and why Q and −Q are the same rotation"),
        "rotations",
        {N_("A quaternion holds half the angle: the rotation v -> Q·v·Q* applies Q twice."),
         N_("In the rotations demo, turn the angle through 360°: Q becomes −Q while the body is back where it "
            "started."),
         N_("glm::quat(std::cos(θ/2), std::sin(θ/2)·u.x, std::sin(θ/2)·u.y, std::sin(θ/2)·u.z).")},
        cpp<AxisToQuat>(&refAxisToQuat),
        {{"full-angle", N_("the full angle θ instead of θ/2"),
          N_("Q = cos(θ/2) + sin(θ/2)·u: the half angle, because Q acts twice."),
          cpp<AxisToQuat>(&axisToQuatFullAngle)},
         {"swapped", N_("sin and cos swapped (w = sin(θ/2))"),
          N_("w is the cosine part: w = cos(θ/2), so that θ = 0 gives Q = 1."), cpp<AxisToQuat>(&axisToQuatSwapped)}},
        axisCases};
    return ex;
}

const Exercise& quatToMatrixExercise() {
    static const Exercise ex{
        "quat_to_matrix",
        "04_rotations",
        Kind::Cpp,
        "quatToMatrix",
        N_("Quaternion to a rotation matrix"),
        N_("the matrix of a unit quaternion, RᵀR = I and det R = 1"),
        "rotations",
        {N_("The formula holds for a unit quaternion only: divide Q by its norm first."),
         N_("In the rotations demo, the quaternion and the matrix readouts describe the same body."),
         N_("Normalise Q, then rows [1−2(y²+z²), 2(xy−wz), 2(xz+wy)] [2(xy+wz), 1−2(x²+z²), 2(yz−wx)] [2(xz−wy), "
            "2(yz+wx), 1−2(x²+y²)].")},
        cpp<QuatToMat>(&refQuatToMat),
        {{"transposed", N_("the matrix is transposed (the signs of the w terms swapped: the inverse rotation)"),
          N_("r12 = 2(xy − wz): check a quarter turn about k, which takes i to j."),
          cpp<QuatToMat>(&quatToMatTransposed)},
         {"not-normalised", N_("Q not normalised first (the result is no rotation when |Q| ≠ 1)"),
          N_("Divide w, x, y, z by sqrt(w² + x² + y² + z²) before using the formula."),
          cpp<QuatToMat>(&quatToMatNotNormalised)},
         {"no-two", N_("the factor 2 forgotten: 1 − (y² + z²), xy − wz, ... (no rotation, even for a unit Q)"),
          N_("Every entry but the 1s carries a 2: 1 − 2(y² + z²), 2(xy − wz), ...; the 2 comes from Q·v·Q*, which "
             "applies Q twice."),
          cpp<QuatToMat>(&quatToMatNoTwo)}},
        quatCases};
    return ex;
}

const Exercise& slerpExercise() {
    static const Exercise ex{
        "slerp",
        "04_rotations",
        Kind::Cpp,
        "slerp",
        N_("Slerp along the shortest path"),
        N_("interpolating rotations with quaternions (the continuity the slide praises), and choosing between Q1 and "
           "−Q1"),
        "rotations",
        {N_("Q1 and −Q1 are the same rotation but not the same path: pick the one on Q0's side (Q0·Q1 >= 0)."),
         N_("In the rotations demo, interpolate with and without the shortest path: one goes the long way round."),
         N_("d = dot(q0, q1); if (d < 0) { q1 = −q1; d = −d; }  Ω = acos(d); (sin((1−t)Ω)·q0 + sin(tΩ)·q1) / sin Ω, or "
            "normalize(lerp) when Ω ≈ 0.")},
        cpp<Slerp>(&refSlerp),
        {{"long-path", N_("no shortest path: Q1 kept when Q0·Q1 < 0"), N_("When Q0·Q1 < 0, replace Q1 by −Q1 first."),
          cpp<Slerp>(&slerpLongPath)},
         {"nlerp", N_("a normalised lerp instead of slerp (right ends, wrong speed)"),
          N_("Weight by sin((1−t)Ω) and sin(tΩ), divided by sin Ω."), cpp<Slerp>(&slerpNlerp)},
         {"backwards", N_("t and 1 − t swapped (from Q1 to Q0)"), N_("At t = 0 the result must be Q0."),
          cpp<Slerp>(&slerpBackwards)},
         {"no-fallback", N_("no small-angle fallback: NaN when Q0 ≈ Q1 (sin Ω = 0 divides 0 by 0)"),
          N_("When Ω is about 0 (say Q0·Q1 > 0.9995), sin Ω is about 0 and the formula is 0/0: return the normalised "
             "lerp instead."),
          cpp<Slerp>(&slerpNoFallback)}},
        slerpCases};
    return ex;
}

}  // namespace ms::exercise
