#include "math/rotations.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "math/rows.hpp"

namespace ms::math {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// Entry r_ij of the slides, 1-based: r(m, 1, 3) is r13.
float r(const glm::mat3& m, int row, int col) { return at(m, row - 1, col - 1); }

glm::mat3 transpose3(const glm::mat3& m) {
    return mat3FromRows(r(m, 1, 1), r(m, 2, 1), r(m, 3, 1),  //
                        r(m, 1, 2), r(m, 2, 2), r(m, 3, 2),  //
                        r(m, 1, 3), r(m, 2, 3), r(m, 3, 3));
}

glm::mat3 multiply3(const glm::mat3& a, const glm::mat3& b) {
    glm::mat3 c(0.0f);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            float sum = 0.0f;
            for (int k = 0; k < 3; ++k) sum += at(a, row, k) * at(b, k, col);
            c[col][row] = sum;
        }
    return c;
}

glm::vec3 multiply3(const glm::mat3& a, const glm::vec3& v) {
    glm::vec3 out(0.0f);
    for (int row = 0; row < 3; ++row)
        for (int k = 0; k < 3; ++k) out[row] += at(a, row, k) * v[k];
    return out;
}

// The quaternion of an elementary rotation: cos(θ/2) + sin(θ/2)·(axis).
glm::quat elementaryQuat(Axis axis, float angleRad) {
    const glm::vec3 u = axisVector(axis) * std::sin(0.5f * angleRad);
    return glm::quat(std::cos(0.5f * angleRad), u.x, u.y, u.z);
}

// Intrinsic decompositions, R = R_a1(e1)·R_a2(e2)·R_a3(e3) (e1, e2, e3 the angles in the order
// applied, in the slide's letters α about i, β about j, γ about k), one rotation peeled off at a
// time: e1 is read from two entries of R; then M = R_a1(e1)ᵀ·R = R_a2(e2)·R_a3(e3), from whose
// entries e2 and e3 are read without dividing by cos e2 (well conditioned even next to the lock).
// At the lock e1 cannot be told apart from e3: e1 = 0 and M = R carries all of it.
EulerResult intrinsicZYX(const glm::mat3& rot) {
    // R_k(γ)·R_j(β)·R_i(α) = [ cγcβ   cγsβsα − sγcα   cγsβcα + sγsα ]
    //                        [ sγcβ   sγsβsα + cγcα   sγsβcα − cγsα ]
    //                        [ −sβ    cβsα            cβcα          ]
    EulerResult e;
    const float cosBeta = std::hypot(r(rot, 1, 1), r(rot, 2, 1));
    e.gimbalLock = cosBeta < kGimbalLockEps;
    const float gamma = e.gimbalLock ? 0.0f : std::atan2(r(rot, 2, 1), r(rot, 1, 1));
    // M = R_j(β)·R_i(α) = [ cβ  sβsα  sβcα ; 0  cα  −sα ; −sβ  cβsα  cβcα ]
    const glm::mat3 m = multiply3(transpose3(elementaryRotation(Axis::K, gamma)), rot);
    const float alpha = std::atan2(-r(m, 2, 3), r(m, 2, 2));
    const float beta = std::atan2(-r(m, 3, 1), r(m, 1, 1));
    e.anglesRad = {gamma, beta, alpha};
    return e;
}

EulerResult intrinsicXYZ(const glm::mat3& rot) {
    // R_i(α)·R_j(β)·R_k(γ) = [ cβcγ              −cβsγ              sβ    ]
    //                        [ sαsβcγ + cαsγ     −sαsβsγ + cαcγ     −sαcβ ]
    //                        [ −cαsβcγ + sαsγ    cαsβsγ + sαcγ      cαcβ  ]
    EulerResult e;
    const float cosBeta = std::hypot(r(rot, 2, 3), r(rot, 3, 3));
    e.gimbalLock = cosBeta < kGimbalLockEps;
    const float alpha = e.gimbalLock ? 0.0f : std::atan2(-r(rot, 2, 3), r(rot, 3, 3));
    // M = R_j(β)·R_k(γ) = [ cβcγ  −cβsγ  sβ ; sγ  cγ  0 ; −sβcγ  sβsγ  cβ ]
    const glm::mat3 m = multiply3(transpose3(elementaryRotation(Axis::I, alpha)), rot);
    const float gamma = std::atan2(r(m, 2, 1), r(m, 2, 2));
    const float beta = std::atan2(r(m, 1, 3), r(m, 3, 3));
    e.anglesRad = {alpha, beta, gamma};
    return e;
}

EulerResult intrinsicZXZ(const glm::mat3& rot) {
    // R_k(γ)·R_i(α)·R_k(γ′) = [ cγcγ′ − sγcαsγ′    −cγsγ′ − sγcαcγ′    sγsα  ]
    //                         [ sγcγ′ + cγcαsγ′    −sγsγ′ + cγcαcγ′    −cγsα ]
    //                         [ sαsγ′             sαcγ′              cα    ]
    EulerResult e;
    const float sinAlpha = std::hypot(r(rot, 1, 3), r(rot, 2, 3));
    e.gimbalLock = sinAlpha < kGimbalLockEps;
    const float gamma = e.gimbalLock ? 0.0f : std::atan2(r(rot, 1, 3), -r(rot, 2, 3));
    // M = R_i(α)·R_k(γ′) = [ cγ′  −sγ′  0 ; cαsγ′  cαcγ′  −sα ; sαsγ′  sαcγ′  cα ]
    const glm::mat3 m = multiply3(transpose3(elementaryRotation(Axis::K, gamma)), rot);
    const float gamma2 = std::atan2(-r(m, 1, 2), r(m, 1, 1));
    const float alpha = std::atan2(-r(m, 2, 3), r(m, 3, 3));
    e.anglesRad = {gamma, alpha, gamma2};
    return e;
}

EulerResult intrinsicToEuler(const glm::mat3& rot, EulerSequence sequence) {
    switch (sequence) {
        case EulerSequence::ZYX: return intrinsicZYX(rot);
        case EulerSequence::XYZ: return intrinsicXYZ(rot);
        case EulerSequence::ZXZ: return intrinsicZXZ(rot);
    }
    return intrinsicZYX(rot);
}

glm::vec3 reversed(const glm::vec3& v) { return {v.z, v.y, v.x}; }

}  // namespace

// ---------------------------------------------------------------- elementary rotations

glm::vec3 axisVector(Axis axis) {
    switch (axis) {
        case Axis::I: return {1.0f, 0.0f, 0.0f};
        case Axis::J: return {0.0f, 1.0f, 0.0f};
        case Axis::K: return {0.0f, 0.0f, 1.0f};
    }
    return {1.0f, 0.0f, 0.0f};
}

glm::mat3 elementaryRotation(Axis axis, float angleRad) {
    // The upper-left 3x3 block of the slide's 4x4 matrix (chapter 1.2).
    switch (axis) {
        case Axis::I: return glm::mat3(rotationI(angleRad));
        case Axis::J: return glm::mat3(rotationJ(angleRad));
        case Axis::K: return glm::mat3(rotationK(angleRad));
    }
    return glm::mat3(1.0f);
}

float wrapAngleRad(float angleRad) {
    if (!std::isfinite(angleRad)) return 0.0f;
    float a = std::remainder(angleRad, 2.0f * kPi);  // in [−π, π]
    if (a <= -kPi) a += 2.0f * kPi;
    return a;
}

// ---------------------------------------------------------------- Euler / Cardan angles

std::array<Axis, 3> eulerAxes(EulerSequence sequence) {
    switch (sequence) {
        case EulerSequence::ZYX: return {Axis::K, Axis::J, Axis::I};
        case EulerSequence::XYZ: return {Axis::I, Axis::J, Axis::K};
        case EulerSequence::ZXZ: return {Axis::K, Axis::I, Axis::K};
    }
    return {Axis::K, Axis::J, Axis::I};
}

bool isProperEuler(EulerSequence sequence) {
    const auto axes = eulerAxes(sequence);
    return axes[0] == axes[2];
}

EulerSequence reversedSequence(EulerSequence sequence) {
    switch (sequence) {
        case EulerSequence::ZYX: return EulerSequence::XYZ;
        case EulerSequence::XYZ: return EulerSequence::ZYX;
        case EulerSequence::ZXZ: return EulerSequence::ZXZ;
    }
    return sequence;
}

bool atGimbalLock(const glm::vec3& anglesRad, EulerConvention convention) {
    // Cardan: a1 and a3 align when the middle angle is ±90°; proper Euler (a1 = a3): when it is 0° or 180°.
    const float middle = isProperEuler(convention.sequence) ? std::sin(anglesRad.y) : std::cos(anglesRad.y);
    return std::fabs(middle) < kGimbalLockEps;
}

glm::mat3 eulerToMatrix(const glm::vec3& anglesRad, EulerConvention convention) {
    const auto axes = eulerAxes(convention.sequence);
    const glm::mat3 r1 = elementaryRotation(axes[0], anglesRad.x);
    const glm::mat3 r2 = elementaryRotation(axes[1], anglesRad.y);
    const glm::mat3 r3 = elementaryRotation(axes[2], anglesRad.z);
    // Intrinsic: each rotation about the axes the previous ones have moved, R = R1·R2·R3.
    // Extrinsic: each about the fixed world axes, the later ones applied on the left, R = R3·R2·R1.
    if (convention.frame == EulerFrame::Intrinsic) return multiply3(multiply3(r1, r2), r3);
    return multiply3(multiply3(r3, r2), r1);
}

glm::vec3 alternativeEuler(const glm::vec3& anglesRad, EulerSequence sequence) {
    const float middle = isProperEuler(sequence) ? -anglesRad.y : kPi - anglesRad.y;
    return {wrapAngleRad(anglesRad.x + kPi), wrapAngleRad(middle), wrapAngleRad(anglesRad.z + kPi)};
}

EulerResult matrixToEuler(const glm::mat3& rot, EulerConvention convention) {
    EulerResult e;
    if (convention.frame == EulerFrame::Intrinsic) {
        e = intrinsicToEuler(rot, convention.sequence);
    } else {
        // R3·R2·R1 about fixed axes is the intrinsic product of the reversed sequence,
        // with the angles reversed too.
        e = intrinsicToEuler(rot, reversedSequence(convention.sequence));
        e.anglesRad = reversed(e.anglesRad);
    }
    e.anglesRad = {wrapAngleRad(e.anglesRad.x), e.anglesRad.y, wrapAngleRad(e.anglesRad.z)};
    e.alternativeRad = e.gimbalLock ? e.anglesRad : alternativeEuler(e.anglesRad, convention.sequence);
    return e;
}

std::array<glm::vec3, 3> gimbalAxes(const glm::vec3& anglesRad, EulerConvention convention) {
    const auto axes = eulerAxes(convention.sequence);
    const glm::mat3 r1 = elementaryRotation(axes[0], anglesRad.x);
    const glm::mat3 r2 = elementaryRotation(axes[1], anglesRad.y);
    const glm::mat3 r3 = elementaryRotation(axes[2], anglesRad.z);
    if (convention.frame == EulerFrame::Intrinsic)
        return {axisVector(axes[0]), multiply3(r1, axisVector(axes[1])),
                multiply3(multiply3(r1, r2), axisVector(axes[2]))};
    return {multiply3(multiply3(r3, r2), axisVector(axes[0])), multiply3(r3, axisVector(axes[1])),
            axisVector(axes[2])};
}

glm::mat3 eulerRateJacobian(const glm::vec3& anglesRad, EulerConvention convention) {
    const auto u = gimbalAxes(anglesRad, convention);
    return glm::mat3(u[0], u[1], u[2]);  // GLM columns: J = [u1 u2 u3]
}

SingularValues singularValues(const glm::mat3& m) {
    // σ² are the eigenvalues of the symmetric matrix A = MᵀM, found by Jacobi's method: each
    // step is a plane rotation that zeroes one off-diagonal entry. Done in double precision.
    double a[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double sum = 0.0;
            for (int k = 0; k < 3; ++k) sum += double(at(m, k, i)) * double(at(m, k, j));
            a[i][j] = sum;
        }
    for (int sweep = 0; sweep < 20; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if (off < 1e-30) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::fabs(a[p][q]) < 1e-300) continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                // A <- Gᵀ·A·G with G the rotation in the (p, q) plane.
                for (int k = 0; k < 3; ++k) {
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
            }
    }
    double sigma[3] = {std::sqrt(std::max(a[0][0], 0.0)), std::sqrt(std::max(a[1][1], 0.0)),
                       std::sqrt(std::max(a[2][2], 0.0))};
    std::sort(sigma, sigma + 3, [](double x, double y) { return x > y; });
    SingularValues sv;
    sv.sigma = {float(sigma[0]), float(sigma[1]), float(sigma[2])};
    const double tol = double(kRankTol) * std::max(sigma[0], 1.0);
    for (double s : sigma)
        if (s > tol) ++sv.rank;
    return sv;
}

// ---------------------------------------------------------------- axis-angle

glm::mat3 axisAngleToMatrix(const AxisAngle& axisAngle) {
    const float len = glm::length(axisAngle.axis);
    if (!(len > 0.0f) || !std::isfinite(axisAngle.angleRad)) return glm::mat3(1.0f);
    const glm::vec3 u = axisAngle.axis / len;
    // [u]x, the matrix of v -> u × v.
    const glm::mat3 k = mat3FromRows(0.0f, -u.z, u.y,  //
                                     u.z, 0.0f, -u.x,  //
                                     -u.y, u.x, 0.0f);
    const float s = std::sin(axisAngle.angleRad), oneMinusC = 1.0f - std::cos(axisAngle.angleRad);
    const glm::mat3 k2 = multiply3(k, k);
    glm::mat3 rot(1.0f);
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) rot[col][row] += s * k[col][row] + oneMinusC * k2[col][row];
    return rot;
}

AxisAngleResult matrixToAxisAngle(const glm::mat3& rot) {
    AxisAngleResult res;
    // trace R = 1 + 2 cos θ;  R − Rᵀ = 2 sin θ·[u]x, so (r32 − r23, r13 − r31, r21 − r12) = 2 sin θ·u.
    const float cosTheta = 0.5f * (r(rot, 1, 1) + r(rot, 2, 2) + r(rot, 3, 3) - 1.0f);
    const glm::vec3 skew(r(rot, 3, 2) - r(rot, 2, 3), r(rot, 1, 3) - r(rot, 3, 1), r(rot, 2, 1) - r(rot, 1, 2));
    const float sinTheta = 0.5f * glm::length(skew);
    const float theta = std::atan2(sinTheta, std::clamp(cosTheta, -1.0f, 1.0f));
    res.axisAngle.angleRad = theta;
    if (sinTheta < 1e-6f && cosTheta > 0.0f) {
        res.axisUndefined = true;  // the identity: any axis, θ = 0
        res.axisAngle = AxisAngle{};
        return res;
    }
    if (cosTheta > -0.9f && sinTheta >= 1e-6f) {
        res.axisAngle.axis = skew / (2.0f * sinTheta);
        return res;
    }
    // Near θ = π, sin θ is small: read u from the symmetric part instead,
    // (R + Rᵀ)/2 = cos θ·I + (1 − cos θ)·u·uᵀ, using its largest diagonal entry.
    const float oneMinusC = 1.0f - cosTheta;
    glm::mat3 uuT(0.0f);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            uuT[col][row] =
                (0.5f * (at(rot, row, col) + at(rot, col, row)) - (row == col ? cosTheta : 0.0f)) / oneMinusC;
    int big = 0;
    for (int i = 1; i < 3; ++i)
        if (uuT[i][i] > uuT[big][big]) big = i;
    glm::vec3 u = uuT[big] / std::sqrt(std::max(uuT[big][big], 1e-12f));
    const float len = glm::length(u);
    u = len > 0.0f ? u / len : glm::vec3(1.0f, 0.0f, 0.0f);
    if (glm::dot(u, skew) < 0.0f) u = -u;  // the sign sin θ·u carries
    res.axisAngle.axis = u;
    res.halfTurn = sinTheta < 1e-4f;
    return res;
}

// ---------------------------------------------------------------- quaternions

glm::quat quatMultiply(const glm::quat& a, const glm::quat& b) {
    // i² = j² = k² = ijk = −1:  (w1 + v1)(w2 + v2) = w1w2 − v1·v2 + w1 v2 + w2 v1 + v1 × v2.
    return glm::quat(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                     a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                     a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                     a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}

glm::quat quatConjugate(const glm::quat& q) { return glm::quat(q.w, -q.x, -q.y, -q.z); }

float quatDot(const glm::quat& a, const glm::quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

float quatNorm(const glm::quat& q) { return std::sqrt(quatDot(q, q)); }

glm::quat quatNormalize(const glm::quat& q) {
    const float n = quatNorm(q);
    if (!(n > 1e-20f) || !std::isfinite(n)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    return glm::quat(q.w / n, q.x / n, q.y / n, q.z / n);
}

glm::vec3 quatRotate(const glm::quat& q, const glm::vec3& v) {
    const glm::quat u = quatNormalize(q);
    const glm::quat p = quatMultiply(quatMultiply(u, glm::quat(0.0f, v.x, v.y, v.z)), quatConjugate(u));
    return {p.x, p.y, p.z};
}

glm::mat3 quatToMatrix(const glm::quat& q) {
    const glm::quat u = quatNormalize(q);
    const float w = u.w, x = u.x, y = u.y, z = u.z;
    return mat3FromRows(1.0f - 2.0f * (y * y + z * z), 2.0f * (x * y - w * z), 2.0f * (x * z + w * y),  //
                        2.0f * (x * y + w * z), 1.0f - 2.0f * (x * x + z * z), 2.0f * (y * z - w * x),  //
                        2.0f * (x * z - w * y), 2.0f * (y * z + w * x), 1.0f - 2.0f * (x * x + y * y));
}

glm::quat matrixToQuat(const glm::mat3& rot) {
    // From quatToMatrix: r11 + r22 + r33 = 4w² − 1, 1 + r11 − r22 − r33 = 4x², ...,
    // r32 − r23 = 4wx, r13 − r31 = 4wy, r21 − r12 = 4wz, r12 + r21 = 4xy, r13 + r31 = 4xz,
    // r23 + r32 = 4yz. Divide by the largest of w, x, y, z (never a square root of a negative).
    const float r11 = r(rot, 1, 1), r22 = r(rot, 2, 2), r33 = r(rot, 3, 3);
    const float trace = r11 + r22 + r33;
    glm::quat q;
    if (trace > 0.0f) {
        const float s = 2.0f * std::sqrt(1.0f + trace);  // 4w
        q = glm::quat(0.25f * s, (r(rot, 3, 2) - r(rot, 2, 3)) / s, (r(rot, 1, 3) - r(rot, 3, 1)) / s,
                      (r(rot, 2, 1) - r(rot, 1, 2)) / s);
    } else if (r11 >= r22 && r11 >= r33) {
        const float s = 2.0f * std::sqrt(1.0f + r11 - r22 - r33);  // 4x
        q = glm::quat((r(rot, 3, 2) - r(rot, 2, 3)) / s, 0.25f * s, (r(rot, 1, 2) + r(rot, 2, 1)) / s,
                      (r(rot, 1, 3) + r(rot, 3, 1)) / s);
    } else if (r22 >= r33) {
        const float s = 2.0f * std::sqrt(1.0f + r22 - r11 - r33);  // 4y
        q = glm::quat((r(rot, 1, 3) - r(rot, 3, 1)) / s, (r(rot, 1, 2) + r(rot, 2, 1)) / s, 0.25f * s,
                      (r(rot, 2, 3) + r(rot, 3, 2)) / s);
    } else {
        const float s = 2.0f * std::sqrt(1.0f + r33 - r11 - r22);  // 4z
        q = glm::quat((r(rot, 2, 1) - r(rot, 1, 2)) / s, (r(rot, 1, 3) + r(rot, 3, 1)) / s,
                      (r(rot, 2, 3) + r(rot, 3, 2)) / s, 0.25f * s);
    }
    if (q.w < 0.0f) q = glm::quat(-q.w, -q.x, -q.y, -q.z);  // Q and −Q: keep w ≥ 0
    return quatNormalize(q);
}

glm::quat axisAngleToQuat(const AxisAngle& axisAngle) {
    const float len = glm::length(axisAngle.axis);
    if (!(len > 0.0f) || !std::isfinite(axisAngle.angleRad)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    const glm::vec3 v = axisAngle.axis / len * std::sin(0.5f * axisAngle.angleRad);
    return glm::quat(std::cos(0.5f * axisAngle.angleRad), v.x, v.y, v.z);
}

AxisAngleResult quatToAxisAngle(const glm::quat& q) {
    AxisAngleResult res;
    const glm::quat u = quatNormalize(q);
    const glm::vec3 v(u.x, u.y, u.z);
    const float vLen = glm::length(v);
    // w = cos(θ/2), ‖(x, y, z)‖ = sin(θ/2) ≥ 0, hence θ/2 in [0, π].
    res.axisAngle.angleRad = 2.0f * std::atan2(vLen, u.w);
    if (vLen < 1e-7f) {
        res.axisUndefined = true;  // θ = 0 (Q = 1) or θ = 2π (Q = −1): no axis
        res.axisAngle.axis = {1.0f, 0.0f, 0.0f};
        return res;
    }
    res.axisAngle.axis = v / vLen;
    res.halfTurn = std::fabs(u.w) < 1e-6f;
    return res;
}

glm::quat eulerToQuat(const glm::vec3& anglesRad, EulerConvention convention) {
    const auto axes = eulerAxes(convention.sequence);
    const glm::quat q1 = elementaryQuat(axes[0], anglesRad.x);
    const glm::quat q2 = elementaryQuat(axes[1], anglesRad.y);
    const glm::quat q3 = elementaryQuat(axes[2], anglesRad.z);
    if (convention.frame == EulerFrame::Intrinsic) return quatMultiply(quatMultiply(q1, q2), q3);
    return quatMultiply(quatMultiply(q3, q2), q1);
}

EulerResult quatToEuler(const glm::quat& q, EulerConvention convention) {
    return matrixToEuler(quatToMatrix(q), convention);
}

AxisAngleResult eulerToAxisAngle(const glm::vec3& anglesRad, EulerConvention convention) {
    return quatToAxisAngle(eulerToQuat(anglesRad, convention));
}

EulerResult axisAngleToEuler(const AxisAngle& axisAngle, EulerConvention convention) {
    return matrixToEuler(axisAngleToMatrix(axisAngle), convention);
}

// ---------------------------------------------------------------- matrix checks

float determinant3(const glm::mat3& m) {
    return r(m, 1, 1) * r(m, 2, 2) * r(m, 3, 3) + r(m, 1, 2) * r(m, 2, 3) * r(m, 3, 1) +
           r(m, 1, 3) * r(m, 2, 1) * r(m, 3, 2) - r(m, 1, 3) * r(m, 2, 2) * r(m, 3, 1) -
           r(m, 1, 1) * r(m, 2, 3) * r(m, 3, 2) - r(m, 1, 2) * r(m, 2, 1) * r(m, 3, 3);
}

float orthonormalityError(const glm::mat3& m) {
    const glm::mat3 rtr = multiply3(transpose3(m), m);
    float sum = 0.0f;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            const float d = at(rtr, row, col) - (row == col ? 1.0f : 0.0f);
            sum += d * d;
        }
    return std::sqrt(sum);
}

// ---------------------------------------------------------------- interpolation

float angleBetweenRad(const glm::quat& a, const glm::quat& b) {
    // The rotation from a to b is a*·b; its angle is 2·atan2(‖vector part‖, |w|).
    const glm::quat d = quatMultiply(quatConjugate(quatNormalize(a)), quatNormalize(b));
    return 2.0f * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::fabs(d.w));
}

glm::vec3 eulerLerp(const glm::vec3& anglesRad0, const glm::vec3& anglesRad1, float t) {
    return (1.0f - t) * anglesRad0 + t * anglesRad1;
}

QuatInterpolation slerp(const glm::quat& q0In, const glm::quat& q1In, float t, bool shortestPath) {
    QuatInterpolation res;
    const glm::quat q0 = quatNormalize(q0In);
    glm::quat q1 = quatNormalize(q1In);
    float cosOmega = quatDot(q0, q1);
    if (shortestPath && cosOmega < 0.0f) {  // −Q1 is the same rotation, on Q0's side of the sphere
        q1 = glm::quat(-q1.w, -q1.x, -q1.y, -q1.z);
        cosOmega = -cosOmega;
        res.flipped = true;
    }
    if (cosOmega > 1.0f - 1e-6f) return nlerp(q0, q1, t, false);  // sin Ω ≈ 0: the chord is the arc
    if (cosOmega < -1.0f + 1e-6f) {
        // Q1 = −Q0 the long way: every great circle through Q0 reaches −Q0 (a full turn about any
        // axis). Take the one through P ⟂ Q0, and say so.
        res.ambiguous = true;
        const glm::quat p(-q0.x, q0.w, -q0.z, q0.y);
        const float c = std::cos(kPi * t), s = std::sin(kPi * t);
        res.q =
            quatNormalize(glm::quat(c * q0.w + s * p.w, c * q0.x + s * p.x, c * q0.y + s * p.y, c * q0.z + s * p.z));
        return res;
    }
    // Ω = 2·atan2(‖Q1 − Q0‖, ‖Q1 + Q0‖): the same angle as acos(Q0·Q1), without acos's loss of
    // precision when Q0·Q1 is close to 1.
    const float chord = quatNorm(glm::quat(q1.w - q0.w, q1.x - q0.x, q1.y - q0.y, q1.z - q0.z));
    const float sum = quatNorm(glm::quat(q1.w + q0.w, q1.x + q0.x, q1.y + q0.y, q1.z + q0.z));
    const float omega = 2.0f * std::atan2(chord, sum), sinOmega = std::sin(omega);
    const float k0 = std::sin((1.0f - t) * omega) / sinOmega, k1 = std::sin(t * omega) / sinOmega;
    res.q = glm::quat(k0 * q0.w + k1 * q1.w, k0 * q0.x + k1 * q1.x, k0 * q0.y + k1 * q1.y, k0 * q0.z + k1 * q1.z);
    return res;
}

QuatInterpolation nlerp(const glm::quat& q0In, const glm::quat& q1In, float t, bool shortestPath) {
    QuatInterpolation res;
    const glm::quat q0 = quatNormalize(q0In);
    glm::quat q1 = quatNormalize(q1In);
    if (shortestPath && quatDot(q0, q1) < 0.0f) {
        q1 = glm::quat(-q1.w, -q1.x, -q1.y, -q1.z);
        res.flipped = true;
    }
    const glm::quat mix((1.0f - t) * q0.w + t * q1.w, (1.0f - t) * q0.x + t * q1.x, (1.0f - t) * q0.y + t * q1.y,
                        (1.0f - t) * q0.z + t * q1.z);
    if (quatNorm(mix) < 1e-6f) {  // Q and −Q halfway: the chord goes through 0
        res.ambiguous = true;
        res.q = q0;
        return res;
    }
    res.q = quatNormalize(mix);
    return res;
}

glm::mat3 matrixLerp(const glm::mat3& a, const glm::mat3& b, float t) {
    glm::mat3 m(0.0f);
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) m[col][row] = (1.0f - t) * a[col][row] + t * b[col][row];
    return m;
}

}  // namespace ms::math
