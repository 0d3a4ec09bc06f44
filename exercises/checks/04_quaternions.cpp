// Checks of chapter 2's quaternion exercises beyond the conversions: the gimbal lock of an Euler
// triple, matrix -> quaternion, the product as the composition of rotations, v -> Q·v·Q*, and
// nlerp. Quaternions are compared by what they do (Q and −Q alike, |Q| = 1 among the values).
#include <cmath>

#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/course.hpp"
#include "math/rotations.hpp"

namespace ms::exercise {
namespace {

using math::Axis;
using math::EulerConvention;
using math::EulerFrame;
using math::EulerSequence;
using Lock = bool(const glm::vec3&, EulerConvention);
using MatToQuat = glm::quat(const glm::mat3&);
using QuatMul = glm::quat(const glm::quat&, const glm::quat&);
using QuatRot = glm::vec3(const glm::quat&, const glm::vec3&);
using Nlerp = glm::quat(const glm::quat&, const glm::quat&, float);
constexpr float kPi = 3.14159265358979f;

bool refLock(const glm::vec3& a, EulerConvention c) { return math::atGimbalLock(a, c); }
glm::quat refMatToQuat(const glm::mat3& r) { return math::matrixToQuat(r); }
glm::quat refMul(const glm::quat& a, const glm::quat& b) { return math::quatMultiply(a, b); }
glm::vec3 refRotate(const glm::quat& q, const glm::vec3& v) { return math::quatRotate(q, v); }
glm::quat refNlerp(const glm::quat& a, const glm::quat& b, float t) { return math::nlerpShortest(a, b, t); }

// ---- the known mistakes, once each
bool lockExact(const glm::vec3& a, EulerConvention c) {  // the middle angle == 90° as floats
    if (math::isProperEuler(c.sequence)) return a.y == 0.0f || a.y == kPi || a.y == -kPi;
    return a.y == kPi / 2 || a.y == -kPi / 2;
}
bool lockCardanOnly(const glm::vec3& a, EulerConvention) { return std::fabs(std::cos(a.y)) < math::kGimbalLockEps; }
bool lockFirstAngle(const glm::vec3& a, EulerConvention c) { return math::atGimbalLock({a.y, a.x, a.z}, c); }
glm::quat matToQuatWOnly(const glm::mat3& r) {  // the w branch alone: divides by 4w ≈ 0 near a half turn
    float w = 0.5f * std::sqrt(1.0f + r[0][0] + r[1][1] + r[2][2]);
    float s = 4.0f * w;
    return glm::quat(w, (r[1][2] - r[2][1]) / s, (r[2][0] - r[0][2]) / s, (r[0][1] - r[1][0]) / s);
}
glm::quat matToQuatConjugate(const glm::mat3& r) { return math::quatConjugate(math::matrixToQuat(r)); }
glm::quat mulReversed(const glm::quat& a, const glm::quat& b) { return math::quatMultiply(b, a); }
glm::quat mulNoDot(const glm::quat& a, const glm::quat& b) {  // the scalar part without −v_a • v_b
    glm::quat q = math::quatMultiply(a, b);
    q.w = a.w * b.w;
    return q;
}
glm::quat mulNoCross(const glm::quat& a, const glm::quat& b) {  // v_a × v_b forgotten
    glm::vec3 va(a.x, a.y, a.z), vb(b.x, b.y, b.z);
    glm::vec3 v = a.w * vb + b.w * va;
    return glm::quat(a.w * b.w - glm::dot(va, vb), v.x, v.y, v.z);
}
glm::vec3 rotateInverse(const glm::quat& q, const glm::vec3& v) { return math::quatRotate(math::quatConjugate(q), v); }
glm::vec3 rotateNotNormalised(const glm::quat& q, const glm::vec3& v) {
    glm::quat p = math::quatMultiply(math::quatMultiply(q, glm::quat(0, v.x, v.y, v.z)), math::quatConjugate(q));
    return {p.x, p.y, p.z};
}
glm::vec3 rotateNoConjugate(const glm::quat& q, const glm::vec3& v) {  // Q·v·Q
    glm::quat u = math::quatNormalize(q);
    glm::quat p = math::quatMultiply(math::quatMultiply(u, glm::quat(0, v.x, v.y, v.z)), u);
    return {p.x, p.y, p.z};
}
glm::quat nlerpNotNormalised(const glm::quat& a, const glm::quat& b, float t) {
    glm::quat c = math::quatDot(a, b) < 0 ? -b : b;
    return glm::quat((1 - t) * a.w + t * c.w, (1 - t) * a.x + t * c.x, (1 - t) * a.y + t * c.y,
                     (1 - t) * a.z + t * c.z);
}
glm::quat nlerpLongPath(const glm::quat& a, const glm::quat& b, float t) { return math::nlerp(a, b, t, false).q; }
glm::quat nlerpBackwards(const glm::quat& a, const glm::quat& b, float t) { return math::nlerp(a, b, 1 - t, true).q; }

glm::quat randomQuat(Rng& rng) { return math::axisAngleToQuat({rng.unit(), rng.nice(-3.0f, 3.0f)}); }

const char* conventionName(EulerConvention c) {
    const char* seq = c.sequence == EulerSequence::ZYX ? "Z-Y-X" : c.sequence == EulerSequence::XYZ ? "X-Y-Z" : "Z-X-Z";
    return c.frame == EulerFrame::Intrinsic ? seq
                                            : (c.sequence == EulerSequence::ZYX   ? "Z-Y-X extrinsic"
                                               : c.sequence == EulerSequence::XYZ ? "X-Y-Z extrinsic"
                                                                                  : "Z-X-Z extrinsic");
}

std::vector<Case> lockCases(std::uint32_t seed) {
    Rng rng(seed);
    const EulerConvention zyx{EulerSequence::ZYX, EulerFrame::Intrinsic},
        xyzE{EulerSequence::XYZ, EulerFrame::Extrinsic}, zxz{EulerSequence::ZXZ, EulerFrame::Intrinsic};
    struct In { glm::vec3 a; EulerConvention c; };
    std::vector<In> in = {{{0.3f, kPi / 2, 0.5f}, zyx},
                          {{0.3f, kPi / 2 + 4e-6f, 0.5f}, zyx} /* 90.0002°: at the lock for a float */,
                          {{kPi / 2, 0.4f, 0.2f}, zyx} /* the first angle at 90°: no lock */,
                          {{1.0f, -kPi / 2, -0.4f}, xyzE},
                          {{0.7f, 0.0f, 0.2f}, zxz},
                          {{0.7f, kPi / 2, 0.2f}, zxz} /* 90° is no lock for Z-X-Z */,
                          {{0.1f, kPi - 3e-6f, 0.9f}, zxz}};
    for (int i = 0; i < 4; ++i) in.push_back({rng.vec3(-1.5f, 1.5f), i % 2 ? zxz : zyx});
    std::vector<Case> cases;
    for (const In& x : in) {
        std::string what = std::string(conventionName(x.c)) + ", anglesRad = " + fmt(x.a) + " (middle angle " +
                           fmt(x.a.y * 180 / kPi) + "°)";
        cases.push_back({"atGimbalLock(" + what + ")", what, [x](const Impl& impl) {
                             bool b = fnOf<Lock>(impl)(x.a, x.c);
                             return values({b ? 1.0f : 0.0f}, b ? "true" : "false");
                         }});
    }
    return cases;
}

std::vector<Case> matToQuatCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<math::AxisAngle> in = {{{0, 0, 1}, kPi / 2},
                                       {{1, 0, 0}, 0.0f},
                                       {{1, 0, 0}, kPi} /* half turn: w = 0 */,
                                       {glm::normalize(glm::vec3(0, 1, 1)), kPi},
                                       {glm::normalize(glm::vec3(1, 1, 0)), kPi - 1e-3f},
                                       {{0, 1, 0}, -2.0f}};
    for (int i = 0; i < 4; ++i) in.push_back({rng.unit(), rng.nice(-3, 3)});
    std::vector<Case> cases;
    for (const math::AxisAngle& aa : in) {
        glm::mat3 r = math::axisAngleToMatrix(aa);
        cases.push_back(
            {"matrixToQuat(R(u = " + fmt(aa.axis) + ", θ = " + fmt(aa.angleRad) + "))",
             "R = the rotation of θ = " + fmt(aa.angleRad) + " rad about u = " + fmt(aa.axis) + " =\n" + fmtRows(r),
             [r](const Impl& impl) { return quatActing(fnOf<MatToQuat>(impl)(r)); }});
    }
    return cases;
}

std::vector<Case> mulCases(std::uint32_t seed) {
    Rng rng(seed);
    glm::quat i(0, 1, 0, 0), j(0, 0, 1, 0), z90 = math::axisAngleToQuat({{0, 0, 1}, kPi / 2}),
                                            x90 = math::axisAngleToQuat({{1, 0, 0}, kPi / 2});
    std::vector<std::pair<glm::quat, glm::quat>> in = {{z90, x90}, {i, j}, {x90, z90}, {glm::quat(1, 0, 0, 0), x90}};
    for (int k = 0; k < 5; ++k) in.push_back({randomQuat(rng), randomQuat(rng)});
    std::vector<Case> cases;
    for (const auto& [a, b] : in)
        cases.push_back({"quatMultiply(a = " + fmt(a) + ", b = " + fmt(b) + ")", "a = " + fmt(a) + ", b = " + fmt(b),
                         [a, b](const Impl& impl) { return quatActing(fnOf<QuatMul>(impl)(a, b)); }});
    return cases;
}

std::vector<Case> rotateCases(std::uint32_t seed) {
    Rng rng(seed);
    glm::quat z90 = math::axisAngleToQuat({{0, 0, 1}, kPi / 2});
    std::vector<std::pair<glm::quat, glm::vec3>> in = {
        {z90, {1, 0, 0}}, {glm::quat(1, 0, 0, 0), {1, 2, 3}}, {-z90, {1, 0, 0}} /* −Q */};
    for (int k = 0; k < 4; ++k) in.push_back({randomQuat(rng), rng.vec3(-2, 2)});
    glm::quat q = randomQuat(rng);
    in.push_back({glm::quat(2 * q.w, 2 * q.x, 2 * q.y, 2 * q.z), {0.5f, -1, 2}} /* ‖Q‖ = 2 */);
    std::vector<Case> cases;
    for (const auto& [qq, v] : in)
        cases.push_back({"quatRotate(Q = " + fmt(qq) + ", v = " + fmt(v) + ")",
                         "Q = " + fmt(qq) + " (‖Q‖ = " + fmt(math::quatNorm(qq)) + "), v = " + fmt(v),
                         [qq, v](const Impl& impl) { return vecBehaviour(fnOf<QuatRot>(impl)(qq, v)); }});
    return cases;
}

std::vector<Case> nlerpCases(std::uint32_t seed) {
    Rng rng(seed);
    struct In { glm::quat a, b; float t; };
    glm::quat z90 = math::axisAngleToQuat({{0, 0, 1}, kPi / 2}), id(1, 0, 0, 0);
    std::vector<In> in = {
        {id, z90, 0.5f}, {id, z90, 0.0f}, {id, z90, 1.0f}, {id, -z90, 0.25f} /* Q0·Q1 < 0 */, {z90, z90, 0.5f}};
    for (int i = 0; i < 5; ++i) in.push_back({randomQuat(rng), randomQuat(rng), rng.nice(0.1f, 0.9f)});
    std::vector<Case> cases;
    for (const In& x : in)
        cases.push_back({"nlerp(Q0 = " + fmt(x.a) + ", Q1 = " + fmt(x.b) + ", t = " + fmt(x.t) + ")",
                         "Q0 = " + fmt(x.a) + ", Q1 = " + fmt(x.b) + ", t = " + fmt(x.t) +
                             " (Q0·Q1 = " + fmt(math::quatDot(x.a, x.b)) + ")",
                         [x](const Impl& impl) { return quatActing(fnOf<Nlerp>(impl)(x.a, x.b, x.t)); }});
    return cases;
}

}  // namespace

const Exercise& gimbalLockExercise() {
    static const Exercise ex{
        "gimbal_lock",
        "04_rotations",
        Kind::Cpp,
        "atGimbalLock",
        N_("Is an Euler triple at the gimbal lock?"),
        N_("the slide's « ambigüité de certaines configurations »: where the first and third axes meet, for each "
           "convention"),
        "rotations",
        {N_("The first and third rotations turn about the same line when the middle one (anglesRad.y) folds them "
            "together: cos β = 0 for Z-Y-X and X-Y-Z (Cardan), sin α = 0 for Z-X-Z, R_k(γ)·R_i(α)·R_k(γ′)."),
         N_("In the rotations demo, open the gimbal-lock preset: at β = 90° the first and third rings turn about the "
            "same axis."),
         N_("float m = isProperEuler(c.sequence) ? std::sin(a.y) : std::cos(a.y); return std::fabs(m) < "
            "ms::math::kGimbalLockEps;")},
        cpp<Lock>(&refLock),
        {{"exact", N_("the middle angle compared with 90° exactly (a float is never exactly π/2)"),
          N_("Compare |cos β| with a small tolerance, kGimbalLockEps: 90.0002° is at the lock as well."),
          cpp<Lock>(&lockExact)},
         {"cardan-only", N_("the Cardan test (cos β = 0) for every convention: Z-X-Z locks at α = 0° or 180°"),
          N_("For Z-X-Z, R_k(γ)·R_i(α)·R_k(γ′), the first and third axes are the same: they line up when α = 0 or π, "
             "so test sin α."),
          cpp<Lock>(&lockCardanOnly)},
         {"first-angle", N_("the first angle tested instead of the middle one"),
          N_("Only the middle rotation can fold the first axis onto the third: test the middle angle, anglesRad.y."),
          cpp<Lock>(&lockFirstAngle)}},
        lockCases};
    return ex;
}

const Exercise& matrixToQuatExercise() {
    static const Exercise ex{
        "matrix_to_quat",
        "04_rotations",
        Kind::Cpp,
        "matrixToQuat",
        N_("Rotation matrix to a quaternion"),
        N_("reading Q back from the matrix's entries, and dividing by the largest of w, x, y, z (a half turn has w = "
           "0)"),
        "rotations",
        {N_("The diagonal gives 4w², 4x², 4y², 4z²; the off-diagonal sums and differences give the products. Take the "
            "largest square's root, divide the others by it."),
         N_("In the rotations demo, open matrix-one-rotation and type a half turn as the matrix (rows 1,0,0 / 0,-1,0 / "
            "0,0,-1): there w = 0, the w branch alone divides by it, and the axis arrow read from your Q is lost."),
         N_("tr = r11 + r22 + r33; if tr > 0: s = 2·sqrt(1 + tr) = 4w, Q = (s/4, (r32 − r23)/s, (r13 − r31)/s, (r21 − "
            "r12)/s); else the same from the largest diagonal entry.")},
        cpp<MatToQuat>(&refMatToQuat),
        {{"w-only", N_("the w branch alone: divided by 4w, which is 0 for a half turn"),
          N_("When the trace is ≤ 0, w is small: compute x, y or z from the largest diagonal entry and divide by it "
             "instead."),
          cpp<MatToQuat>(&matToQuatWOnly)},
         {"conjugate", N_("the differences reversed (r23 − r32, ...): the conjugate, the inverse rotation"),
          N_("4wx = r32 − r23: check a quarter turn about k, whose r21 = 1 and r12 = −1 give z > 0."),
          cpp<MatToQuat>(&matToQuatConjugate)}},
        matToQuatCases};
    return ex;
}

const Exercise& quatMultiplyExercise() {
    static const Exercise ex{
        "quat_multiply",
        "04_rotations",
        Kind::Cpp,
        "quatMultiply",
        N_("The product of two quaternions: composing rotations"),
        N_("Hamilton's product, i² = j² = k² = ijk = −1, and why a·b is « b, then a »"),
        "rotations",
        {N_("Expand (w_a + v_a)(w_b + v_b) with i·j = k, j·k = i, k·i = j and i² = −1: the scalar part loses v_a • "
            "v_b, the vector part gains v_a × v_b."),
         N_("Compose a quarter turn about i and one about k in both orders, in the rotations demo or on paper: the "
            "body ends in two different places."),
         N_("w = a.w·b.w − (a.x·b.x + a.y·b.y + a.z·b.z); (x, y, z) = a.w·v_b + b.w·v_a + v_a × v_b.")},
        cpp<QuatMul>(&refMul),
        {{"reversed", N_("the cross product reversed: b·a instead of a·b"),
          N_("v_a × v_b, not v_b × v_a: i·j = k, but j·i = −k."), cpp<QuatMul>(&mulReversed)},
         {"no-dot", N_("the scalar part without −v_a • v_b"),
          N_("i·i = −1: the vector parts' product leaves −v_a • v_b in the scalar part."), cpp<QuatMul>(&mulNoDot)},
         {"no-cross", N_("the cross product v_a × v_b forgotten"),
          N_("Without v_a × v_b the product would commute; rotations do not."), cpp<QuatMul>(&mulNoCross)}},
        mulCases};
    return ex;
}

const Exercise& quatRotateExercise() {
    static const Exercise ex{
        "quat_rotate",
        "04_rotations",
        Kind::Cpp,
        "quatRotate",
        N_("Rotating a vector: v' = Q·v·Q*"),
        N_("a quaternion acting on a vector, the conjugate, and why Q must be a unit quaternion"),
        "rotations",
        {N_("Write v as the pure quaternion (0, v), multiply Q·v, then by Q* on the right; the vector part is v'."),
         N_("In the rotations demo, open q-and-minus-q: Q and −Q turn every vector the same way, since the two Q's "
            "signs cancel in Q·v·Q*."),
         N_("u = Q / ‖Q‖; p = u·(0, v)·conj(u) (your quatMultiply twice); return (p.x, p.y, p.z).")},
        cpp<QuatRot>(&refRotate),
        {{"inverse", N_("Q*·v·Q: the inverse rotation"), N_("Q on the left, Q* on the right: Q·v·Q*."),
          cpp<QuatRot>(&rotateInverse)},
         {"not-normalised", N_("Q not normalised first: v scaled by ‖Q‖²"),
          N_("Q·v·Q* keeps v's length only when ‖Q‖ = 1: divide Q by its norm first."),
          cpp<QuatRot>(&rotateNotNormalised)},
         {"no-conjugate", N_("Q·v·Q without the conjugate"), N_("The second factor is Q* = w − x.i − y.j − z.k."),
          cpp<QuatRot>(&rotateNoConjugate)}},
        rotateCases};
    return ex;
}

const Exercise& nlerpExercise() {
    static const Exercise ex{
        "nlerp",
        "04_rotations",
        Kind::Cpp,
        "nlerp",
        N_("Nlerp: the normalised chord"),
        N_("the cheap interpolation of rotations: a lerp of quaternions, normalised, along the shortest path"),
        "rotations",
        {N_("A point of the chord between Q0 and Q1 is no unit quaternion: divide it by its norm. And −Q1 is nearer "
            "than Q1 when Q0·Q1 < 0."),
         N_("In the rotations demo, open quaternion-chord: the chord between Q0 and Q1 passes inside the sphere of "
            "unit quaternions."),
         N_("if (dot(q0, q1) < 0) q1 = −q1; m = (1 − t)·q0 + t·q1; return m / ‖m‖;")},
        cpp<Nlerp>(&refNlerp),
        {{"not-normalised", N_("the chord not normalised (|Q| < 1 in between)"),
          N_("Divide (1 − t)·Q0 + t·Q1 by its norm."), cpp<Nlerp>(&nlerpNotNormalised)},
         {"long-path", N_("no shortest path: Q1 kept when Q0·Q1 < 0"), N_("When Q0·Q1 < 0, replace Q1 by −Q1 first."),
          cpp<Nlerp>(&nlerpLongPath)},
         {"backwards", N_("t and 1 − t swapped (from Q1 to Q0)"), N_("At t = 0 the result must be Q0."),
          cpp<Nlerp>(&nlerpBackwards)}},
        nlerpCases};
    return ex;
}

}  // namespace ms::exercise
