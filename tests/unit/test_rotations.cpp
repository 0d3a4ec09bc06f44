// Chapter 2: the four representations of a rotation, their conversions, gimbal lock and
// interpolation, against GLM (quaternion, Euler functions), Eigen (second, independent oracle)
// and closed-form values.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <random>
#include <vector>

#include "math/rotations.hpp"
#include "math/rows.hpp"

using namespace ms::math;

namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kMatTol = 2e-5f;

const std::array<EulerConvention, 6> kConventions = {{
    {EulerSequence::ZYX, EulerFrame::Intrinsic},
    {EulerSequence::ZYX, EulerFrame::Extrinsic},
    {EulerSequence::XYZ, EulerFrame::Intrinsic},
    {EulerSequence::XYZ, EulerFrame::Extrinsic},
    {EulerSequence::ZXZ, EulerFrame::Intrinsic},
    {EulerSequence::ZXZ, EulerFrame::Extrinsic},
}};

std::string name(EulerConvention c) {
    const char* seq = c.sequence == EulerSequence::ZYX ? "ZYX" : c.sequence == EulerSequence::XYZ ? "XYZ" : "ZXZ";
    return std::string(seq) + (c.frame == EulerFrame::Intrinsic ? " intrinsic" : " extrinsic");
}

float maxDiff(const glm::mat3& a, const glm::mat3& b) {
    float d = 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) d = std::fmax(d, std::fabs(a[c][r] - b[c][r]));
    return d;
}

glm::mat3 fromEigen(const Eigen::Matrix3f& m) {
    glm::mat3 g;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) g[c][r] = m(r, c);
    return g;
}

Eigen::Matrix3f toEigen(const glm::mat3& g) {
    Eigen::Matrix3f m;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m(r, c) = g[c][r];
    return m;
}

Eigen::Vector3f eigenAxis(Axis a) {
    return a == Axis::I ? Eigen::Vector3f::UnitX() : a == Axis::J ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ();
}

// Eigen's own composition of three AngleAxis rotations, in the convention's order.
glm::mat3 eigenEuler(const glm::vec3& anglesRad, EulerConvention c) {
    const auto axes = eulerAxes(c.sequence);
    const Eigen::AngleAxisf r1(anglesRad.x, eigenAxis(axes[0]));
    const Eigen::AngleAxisf r2(anglesRad.y, eigenAxis(axes[1]));
    const Eigen::AngleAxisf r3(anglesRad.z, eigenAxis(axes[2]));
    const Eigen::Matrix3f m =
        c.frame == EulerFrame::Intrinsic ? Eigen::Matrix3f(r1 * r2 * r3) : Eigen::Matrix3f(r3 * r2 * r1);
    return fromEigen(m);
}

// Q and −Q: equal up to sign.
float quatDiffUpToSign(const glm::quat& a, const glm::quat& b) {
    const float plus = std::fabs(a.w - b.w) + std::fabs(a.x - b.x) + std::fabs(a.y - b.y) + std::fabs(a.z - b.z);
    const float minus = std::fabs(a.w + b.w) + std::fabs(a.x + b.x) + std::fabs(a.y + b.y) + std::fabs(a.z + b.z);
    return std::fmin(plus, minus);
}

float angleDiff(float a, float b) { return std::fabs(wrapAngleRad(a - b)); }

// Test samples: uniform random rotations (Eigen builds the matrix), plus the singular ones:
// the identity, half turns, angles next to π, and every convention's gimbal lock.
struct Sample {
    glm::mat3 r;
    glm::quat q;
};

std::vector<Sample> samples(unsigned seed, int randomCount) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    std::uniform_real_distribution<float> angle(-kPi, kPi);
    std::vector<Sample> out;
    auto add = [&](const Eigen::Quaternionf& e) {
        const Eigen::Quaternionf n = e.normalized();
        out.push_back({fromEigen(n.toRotationMatrix()), glm::quat(n.w(), n.x(), n.y(), n.z())});
    };
    for (int i = 0; i < randomCount; ++i) add(Eigen::Quaternionf(gauss(rng), gauss(rng), gauss(rng), gauss(rng)));
    add(Eigen::Quaternionf::Identity());
    for (int i = 0; i < 50; ++i) {
        const Eigen::Vector3f axis = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
        for (float theta : {kPi, kPi - 1e-4f, kPi - 1e-2f, 1e-4f, 1e-6f})
            add(Eigen::Quaternionf(Eigen::AngleAxisf(theta, axis)));
    }
    for (const Eigen::Vector3f axis : {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ()})
        add(Eigen::Quaternionf(Eigen::AngleAxisf(kPi, axis)));
    for (EulerConvention c : kConventions) {
        const std::array<float, 2> locks = isProperEuler(c.sequence) ? std::array<float, 2>{0.0f, kPi}
                                                                    : std::array<float, 2>{kPi / 2, -kPi / 2};
        for (int i = 0; i < 100; ++i) {
            const glm::mat3 m = eigenEuler({angle(rng), locks[i % 2], angle(rng)}, c);
            add(Eigen::Quaternionf(toEigen(m)));
        }
    }
    return out;
}

}  // namespace

// ---------------------------------------------------------------- elementary rotations

TEST(Rotations, ElementaryRotationsAreTheSlideMatrices) {
    for (float a : {0.3f, -1.2f, 2.9f}) {
        const float c = std::cos(a), s = std::sin(a);
        // Slide "Les rotations": the R_3x3 blocks, rows as printed.
        EXPECT_LT(maxDiff(elementaryRotation(Axis::I, a), mat3FromRows(1, 0, 0, 0, c, -s, 0, s, c)), 1e-7f);
        EXPECT_LT(maxDiff(elementaryRotation(Axis::J, a), mat3FromRows(c, 0, s, 0, 1, 0, -s, 0, c)), 1e-7f);
        EXPECT_LT(maxDiff(elementaryRotation(Axis::K, a), mat3FromRows(c, -s, 0, s, c, 0, 0, 0, 1)), 1e-7f);
        // and GLM agrees.
        EXPECT_LT(maxDiff(elementaryRotation(Axis::I, a), glm::mat3(glm::rotate(glm::mat4(1.0f), a, {1, 0, 0}))),
                  1e-6f);
        EXPECT_LT(maxDiff(elementaryRotation(Axis::J, a), glm::mat3(glm::rotate(glm::mat4(1.0f), a, {0, 1, 0}))),
                  1e-6f);
        EXPECT_LT(maxDiff(elementaryRotation(Axis::K, a), glm::mat3(glm::rotate(glm::mat4(1.0f), a, {0, 0, 1}))),
                  1e-6f);
    }
}

TEST(Rotations, WrapAngle) {
    EXPECT_NEAR(wrapAngleRad(3.0f * kPi / 2), -kPi / 2, 1e-6f);
    EXPECT_NEAR(wrapAngleRad(-kPi), kPi, 1e-6f);
    EXPECT_NEAR(wrapAngleRad(0.5f + 6.0f * kPi), 0.5f, 1e-5f);
    EXPECT_EQ(wrapAngleRad(NAN), 0.0f);
}

// ---------------------------------------------------------------- Euler

TEST(Rotations, EulerToMatrixMatchesGlmAndEigen) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> angle(-kPi, kPi);
    for (int n = 0; n < 2000; ++n) {
        const glm::vec3 e(angle(rng), angle(rng), angle(rng));
        for (EulerConvention c : kConventions)
            EXPECT_LT(maxDiff(eulerToMatrix(e, c), eigenEuler(e, c)), 1e-5f) << name(c);
        // GLM's named conventions (its Euler functions take the angles in application order).
        const EulerFrame in = EulerFrame::Intrinsic, ex = EulerFrame::Extrinsic;
        EXPECT_LT(maxDiff(eulerToMatrix(e, {EulerSequence::ZYX, in}), glm::mat3(glm::eulerAngleZYX(e.x, e.y, e.z))),
                  1e-5f);
        EXPECT_LT(maxDiff(eulerToMatrix(e, {EulerSequence::XYZ, in}), glm::mat3(glm::eulerAngleXYZ(e.x, e.y, e.z))),
                  1e-5f);
        EXPECT_LT(maxDiff(eulerToMatrix(e, {EulerSequence::ZXZ, in}), glm::mat3(glm::eulerAngleZXZ(e.x, e.y, e.z))),
                  1e-5f);
        // Extrinsic Z-Y-X about fixed axes is intrinsic X-Y-Z with the angles reversed.
        EXPECT_LT(maxDiff(eulerToMatrix(e, {EulerSequence::ZYX, ex}), glm::mat3(glm::eulerAngleXYZ(e.z, e.y, e.x))),
                  1e-5f);
        // glm::quat(pitch, yaw, roll) is Rz(roll)·Ry(yaw)·Rx(pitch).
        const glm::quat g(glm::vec3(e.z, e.y, e.x));
        EXPECT_LT(quatDiffUpToSign(eulerToQuat(e, {EulerSequence::ZYX, in}), g), 1e-5f);
    }
}

TEST(Rotations, MatrixToEulerMatchesGlmAndEigenAngles) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> angle(-kPi, kPi);
    const EulerFrame in = EulerFrame::Intrinsic;
    for (int n = 0; n < 2000; ++n) {
        const glm::vec3 e(angle(rng), 0.95f * angle(rng) / 2.0f, angle(rng));  // away from the lock
        const glm::mat3 m = eulerToMatrix(e, {EulerSequence::ZYX, in});
        const EulerResult mine = matrixToEuler(m, {EulerSequence::ZYX, in});
        ASSERT_FALSE(mine.gimbalLock);
        // Inside θ2's range the angles come back exactly.
        for (int i = 0; i < 3; ++i) EXPECT_LT(angleDiff(mine.anglesRad[i], e[i]), 1e-3f) << n;
        float t1, t2, t3;
        glm::extractEulerAngleZYX(glm::mat4(m), t1, t2, t3);
        EXPECT_LT(angleDiff(mine.anglesRad.x, t1) + angleDiff(mine.anglesRad.y, t2) + angleDiff(mine.anglesRad.z, t3),
                  3e-3f);
        glm::extractEulerAngleXYZ(glm::mat4(eulerToMatrix(e, {EulerSequence::XYZ, in})), t1, t2, t3);
        const EulerResult xyz = matrixToEuler(eulerToMatrix(e, {EulerSequence::XYZ, in}), {EulerSequence::XYZ, in});
        EXPECT_LT(angleDiff(xyz.anglesRad.x, t1) + angleDiff(xyz.anglesRad.y, t2) + angleDiff(xyz.anglesRad.z, t3),
                  3e-3f);
        // Eigen picks its own branch (first angle in [0, π]): it must be one of our two triplets.
        const Eigen::Vector3f eig = toEigen(m).eulerAngles(2, 1, 0);
        const glm::vec3 a = mine.anglesRad, b = mine.alternativeRad;
        const float da = angleDiff(a.x, eig[0]) + angleDiff(a.y, eig[1]) + angleDiff(a.z, eig[2]);
        const float db = angleDiff(b.x, eig[0]) + angleDiff(b.y, eig[1]) + angleDiff(b.z, eig[2]);
        EXPECT_LT(std::fmin(da, db), 3e-3f) << n;
        // Proper Euler Z-X-Z against GLM and Eigen (Eigen's eulerAngles(2, 0, 2)).
        const glm::vec3 ez(angle(rng), 0.05f + 0.9f * std::fabs(angle(rng)), angle(rng));
        const glm::mat3 mz = eulerToMatrix(ez, {EulerSequence::ZXZ, in});
        const EulerResult zxz = matrixToEuler(mz, {EulerSequence::ZXZ, in});
        for (int i = 0; i < 3; ++i) EXPECT_LT(angleDiff(zxz.anglesRad[i], ez[i]), 1e-3f) << n;
        glm::extractEulerAngleZXZ(glm::mat4(mz), t1, t2, t3);
        EXPECT_LT(maxDiff(glm::mat3(glm::eulerAngleZXZ(t1, t2, t3)), mz), 1e-4f);
        const Eigen::Vector3f eigZ = toEigen(mz).eulerAngles(2, 0, 2);
        EXPECT_LT(maxDiff(eigenEuler({eigZ[0], eigZ[1], eigZ[2]}, {EulerSequence::ZXZ, in}),
                          eulerToMatrix(zxz.anglesRad, {EulerSequence::ZXZ, in})),
                  1e-4f);
    }
}

TEST(Rotations, TwoEulerTripletsGiveOneMatrix) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> angle(-kPi, kPi);
    for (EulerConvention c : kConventions)
        for (int n = 0; n < 500; ++n) {
            const glm::vec3 e(angle(rng), angle(rng), angle(rng));
            const glm::vec3 alt = alternativeEuler(e, c.sequence);
            EXPECT_GT(angleDiff(alt.x, e.x), 3.0f);  // really another triplet
            EXPECT_LT(maxDiff(eulerToMatrix(alt, c), eulerToMatrix(e, c)), 1e-5f) << name(c);
            const EulerResult back = matrixToEuler(eulerToMatrix(e, c), c);
            if (!back.gimbalLock)
                EXPECT_LT(maxDiff(eulerToMatrix(back.alternativeRad, c), eulerToMatrix(e, c)), kMatTol);
        }
}

TEST(Rotations, GimbalLockIsFlaggedAndMatrixStillRecovered) {
    std::mt19937 rng(10);
    std::uniform_real_distribution<float> angle(-kPi, kPi);
    for (EulerConvention c : kConventions) {
        const float lock = isProperEuler(c.sequence) ? 0.0f : kPi / 2;
        for (float middle : {lock, -lock, isProperEuler(c.sequence) ? kPi : -kPi / 2}) {
            for (int n = 0; n < 200; ++n) {
                const glm::vec3 e(angle(rng), middle, angle(rng));
                EXPECT_TRUE(atGimbalLock(e, c)) << name(c);
                const glm::mat3 m = eulerToMatrix(e, c);
                const EulerResult back = matrixToEuler(m, c);
                EXPECT_TRUE(back.gimbalLock) << name(c) << " θ2 = " << middle;
                // At the lock compare matrices, not angles: only θ1 ± θ3 is determined.
                EXPECT_LT(maxDiff(eulerToMatrix(back.anglesRad, c), m), kMatTol) << name(c);
                // The outer ring (θ1 intrinsic, θ3 extrinsic) is set to 0.
                EXPECT_EQ(c.frame == EulerFrame::Intrinsic ? back.anglesRad.x : back.anglesRad.z, 0.0f);
            }
        }
        EXPECT_FALSE(atGimbalLock({0.3f, isProperEuler(c.sequence) ? 0.5f : 1.0f, 0.2f}, c));
    }
}

// ---------------------------------------------------------------- round trips, every pair

TEST(Rotations, RoundTripsBetweenEveryPair) {
    const std::vector<Sample> all = samples(11, 3000);
    for (const Sample& s : all) {
        // matrix <-> quaternion
        EXPECT_LT(maxDiff(quatToMatrix(s.q), s.r), kMatTol);
        EXPECT_LT(quatDiffUpToSign(matrixToQuat(s.r), s.q), 1e-4f);
        EXPECT_LT(maxDiff(quatToMatrix(matrixToQuat(s.r)), s.r), kMatTol);
        EXPECT_LT(quatDiffUpToSign(matrixToQuat(quatToMatrix(s.q)), s.q), 1e-4f);
        // matrix <-> axis-angle
        const AxisAngleResult aa = matrixToAxisAngle(s.r);
        EXPECT_NEAR(glm::length(aa.axisAngle.axis), 1.0f, 1e-5f);
        EXPECT_LT(maxDiff(axisAngleToMatrix(aa.axisAngle), s.r), 5e-5f);
        // quaternion <-> axis-angle
        const AxisAngleResult qa = quatToAxisAngle(s.q);
        EXPECT_LT(quatDiffUpToSign(axisAngleToQuat(qa.axisAngle), s.q), 1e-5f);
        EXPECT_LT(maxDiff(axisAngleToMatrix(qa.axisAngle), s.r), 5e-5f);
        EXPECT_LT(quatDiffUpToSign(axisAngleToQuat(aa.axisAngle), s.q), 1e-4f);
        for (EulerConvention c : kConventions) {
            // matrix <-> Euler
            const EulerResult em = matrixToEuler(s.r, c);
            EXPECT_LT(maxDiff(eulerToMatrix(em.anglesRad, c), s.r), kMatTol) << name(c);
            // quaternion <-> Euler
            const EulerResult eq = quatToEuler(s.q, c);
            EXPECT_LT(quatDiffUpToSign(eulerToQuat(eq.anglesRad, c), s.q), 5e-5f) << name(c);
            // axis-angle <-> Euler
            const EulerResult ea = axisAngleToEuler(qa.axisAngle, c);
            EXPECT_LT(maxDiff(axisAngleToMatrix(eulerToAxisAngle(ea.anglesRad, c).axisAngle), s.r), 5e-5f) << name(c);
        }
    }
}

TEST(Rotations, EulerRoundTripsComeBackToTheSameAngles) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> angle(-kPi, kPi), unit(0.0f, 1.0f);
    for (EulerConvention c : kConventions) {
        for (int n = 0; n < 2000; ++n) {
            const float middle =
                isProperEuler(c.sequence) ? 0.02f + 3.1f * unit(rng) : 1.55f * (2.0f * unit(rng) - 1.0f);
            const glm::vec3 e(angle(rng), middle, angle(rng));  // inside the canonical ranges
            for (const glm::vec3& back :
                 {matrixToEuler(eulerToMatrix(e, c), c).anglesRad, quatToEuler(eulerToQuat(e, c), c).anglesRad,
                  axisAngleToEuler(eulerToAxisAngle(e, c).axisAngle, c).anglesRad})
                for (int i = 0; i < 3; ++i) EXPECT_LT(angleDiff(back[i], e[i]), 2e-3f) << name(c) << " angle " << i;
        }
    }
}

TEST(Rotations, QuaternionAndAxisAngleAgreeWithGlmAndEigen) {
    std::mt19937 rng(13);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    std::uniform_real_distribution<float> angle(-kPi, kPi);
    for (int n = 0; n < 2000; ++n) {
        const glm::vec3 axis = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        const float theta = angle(rng);
        const glm::quat mine = axisAngleToQuat({axis, theta});
        const glm::quat g = glm::angleAxis(theta, axis);
        EXPECT_LT(quatDiffUpToSign(mine, g), 1e-6f);
        EXPECT_LT(maxDiff(axisAngleToMatrix({axis, theta}), glm::mat3_cast(g)), 1e-5f);
        EXPECT_LT(maxDiff(quatToMatrix(mine), glm::mat3_cast(g)), 1e-5f);
        EXPECT_LT(quatDiffUpToSign(matrixToQuat(glm::mat3_cast(g)), glm::quat_cast(glm::mat3_cast(g))), 1e-5f);
        const Eigen::AngleAxisf eig(theta, Eigen::Vector3f(axis.x, axis.y, axis.z));
        EXPECT_LT(maxDiff(axisAngleToMatrix({axis, theta}), fromEigen(eig.toRotationMatrix())), 1e-5f);
        // Reading back: GLM's angle()/axis() and Eigen's AngleAxis from a matrix.
        const AxisAngleResult back = quatToAxisAngle(g);
        EXPECT_NEAR(back.axisAngle.angleRad, glm::angle(g), 1e-3f);
        // glm::axis divides by sqrt(1 − w²), imprecise for small angles: compared away from 0.
        if (back.axisAngle.angleRad > 0.1f) EXPECT_LT(glm::length(back.axisAngle.axis - glm::axis(g)), 1e-3f);
        const Eigen::AngleAxisf eigQ(Eigen::Quaternionf(g.w, g.x, g.y, g.z));
        EXPECT_NEAR(back.axisAngle.angleRad, eigQ.angle(), 1e-4f);
        EXPECT_LT(glm::length(back.axisAngle.axis - glm::vec3(eigQ.axis()[0], eigQ.axis()[1], eigQ.axis()[2])), 1e-4f);
        const Eigen::AngleAxisf eigBack(toEigen(axisAngleToMatrix({axis, theta})));
        const AxisAngleResult mBack = matrixToAxisAngle(axisAngleToMatrix({axis, theta}));
        EXPECT_NEAR(mBack.axisAngle.angleRad, eigBack.angle(), 1e-3f);
        EXPECT_LT(
            glm::length(mBack.axisAngle.axis - glm::vec3(eigBack.axis()[0], eigBack.axis()[1], eigBack.axis()[2])),
            1e-3f);
        // Hamilton product against GLM's operator*, rotation of a vector against GLM's.
        const glm::quat other =
            glm::angleAxis(angle(rng), glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng))));
        EXPECT_LT(quatDiffUpToSign(quatMultiply(mine, other), g * other), 1e-5f);
        const glm::vec3 v(gauss(rng), gauss(rng), gauss(rng));
        EXPECT_LT(glm::length(quatRotate(mine, v) - g * v), 1e-4f);
    }
}

TEST(Rotations, QAndMinusQAreOneRotation) {
    std::mt19937 rng(14);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    for (int n = 0; n < 1000; ++n) {
        const glm::quat q = quatNormalize(glm::quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)));
        const glm::quat minusQ(-q.w, -q.x, -q.y, -q.z);
        EXPECT_LT(maxDiff(quatToMatrix(q), quatToMatrix(minusQ)), 1e-6f);
        EXPECT_NEAR(angleBetweenRad(q, minusQ), 0.0f, 1e-3f);
        // −Q reads as the other way round: axis −u, angle 2π − θ.
        const AxisAngleResult a = quatToAxisAngle(q), b = quatToAxisAngle(minusQ);
        EXPECT_NEAR(a.axisAngle.angleRad + b.axisAngle.angleRad, 2.0f * kPi, 1e-4f);
        EXPECT_LT(glm::length(a.axisAngle.axis + b.axisAngle.axis), 1e-4f);
        EXPECT_GE(matrixToQuat(quatToMatrix(minusQ)).w, 0.0f);
    }
}

TEST(Rotations, SingularAxisAngleCasesAreFlagged) {
    const AxisAngleResult id = matrixToAxisAngle(glm::mat3(1.0f));
    EXPECT_TRUE(id.axisUndefined);
    EXPECT_EQ(id.axisAngle.angleRad, 0.0f);
    const AxisAngleResult idQ = quatToAxisAngle(glm::quat(-1, 0, 0, 0));
    EXPECT_TRUE(idQ.axisUndefined);
    EXPECT_NEAR(idQ.axisAngle.angleRad, 2.0f * kPi, 1e-6f);
    const glm::vec3 u = glm::normalize(glm::vec3(1, -2, 2));
    const AxisAngleResult half = matrixToAxisAngle(axisAngleToMatrix({u, kPi}));
    EXPECT_TRUE(half.halfTurn);
    EXPECT_NEAR(half.axisAngle.angleRad, kPi, 1e-3f);
    EXPECT_NEAR(std::fabs(glm::dot(half.axisAngle.axis, u)), 1.0f, 1e-5f);
    EXPECT_TRUE(quatToAxisAngle(axisAngleToQuat({u, kPi})).halfTurn);
}

TEST(Rotations, BadInputNeverGivesNaN) {
    auto finite = [](const glm::mat3& m) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                if (!std::isfinite(m[c][r])) return false;
        return true;
    };
    EXPECT_EQ(quatToMatrix(glm::quat(0, 0, 0, 0)), glm::mat3(1.0f));
    EXPECT_EQ(axisAngleToMatrix({glm::vec3(0.0f), 1.0f}), glm::mat3(1.0f));
    EXPECT_EQ(axisAngleToQuat({glm::vec3(0.0f), 1.0f}), glm::quat(1, 0, 0, 0));
    EXPECT_TRUE(quatToAxisAngle(glm::quat(0, 0, 0, 0)).axisUndefined);
    // Matrices that are not rotations: zero, scaled, a mirror, a lerped one.
    const std::vector<glm::mat3> bad = {glm::mat3(0.0f), glm::mat3(3.0f), glm::mat3(-5.0f),
                                        mat3FromRows(1, 0, 0, 0, 1, 0, 0, 0, -1),
                                        mat3FromRows(1, 2, 3, 4, 5, 6, 7, 8, 9)};
    for (const glm::mat3& m : bad) {
        const glm::quat q = matrixToQuat(m);
        EXPECT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
        EXPECT_NEAR(quatNorm(q), 1.0f, 1e-5f);
        const AxisAngleResult aa = matrixToAxisAngle(m);
        EXPECT_TRUE(std::isfinite(aa.axisAngle.angleRad) && std::isfinite(glm::length(aa.axisAngle.axis)));
        for (EulerConvention c : kConventions) {
            const EulerResult e = matrixToEuler(m, c);
            EXPECT_TRUE(finite(glm::mat3(e.anglesRad, e.alternativeRad, glm::vec3(0.0f)))) << name(c);
        }
        EXPECT_TRUE(std::isfinite(orthonormalityError(m)));
    }
    EXPECT_TRUE(std::isfinite(slerp(glm::quat(0, 0, 0, 0), glm::quat(0, 0, 0, 0), 0.5f, true).q.w));
}

// ---------------------------------------------------------------- orthonormality and det

TEST(Rotations, DeterminantAndOrthonormality) {
    std::mt19937 rng(15);
    std::uniform_real_distribution<float> u(-3, 3);
    for (int n = 0; n < 1000; ++n) {
        glm::mat3 m;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = u(rng);
        EXPECT_NEAR(determinant3(m), glm::determinant(m), 1e-3f);
        EXPECT_NEAR(orthonormalityError(m), (toEigen(m).transpose() * toEigen(m) - Eigen::Matrix3f::Identity()).norm(),
                    1e-3f);
    }
    for (const Sample& s : samples(16, 500)) {
        EXPECT_NEAR(determinant3(s.r), 1.0f, 1e-5f);
        EXPECT_LT(orthonormalityError(s.r), 1e-5f);
    }
    EXPECT_NEAR(orthonormalityError(glm::mat3(2.0f)), std::sqrt(27.0f), 1e-5f);  // diag(4 − 1)
}

// ---------------------------------------------------------------- the Jacobian and gimbal lock

TEST(Rotations, JacobianMapsAngleRatesToAngularVelocity) {
    // Oracle: ω from a finite difference of the matrix, [ω]x = R'·Rᵀ.
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> angle(-kPi, kPi), rate(-1, 1);
    for (EulerConvention c : kConventions)
        for (int n = 0; n < 300; ++n) {
            const glm::dvec3 e(angle(rng), angle(rng), angle(rng)), de(rate(rng), rate(rng), rate(rng));
            const double h = 1e-4;
            const Eigen::Matrix3d rPlus = toEigen(eigenEuler(glm::vec3(e + h * de), c)).cast<double>();
            const Eigen::Matrix3d rMinus = toEigen(eigenEuler(glm::vec3(e - h * de), c)).cast<double>();
            const Eigen::Matrix3d r0 = toEigen(eigenEuler(glm::vec3(e), c)).cast<double>();
            const Eigen::Matrix3d w = (rPlus - rMinus) / (2 * h) * r0.transpose();
            const glm::vec3 omegaOracle(float(w(2, 1) - w(1, 2)) / 2, float(w(0, 2) - w(2, 0)) / 2,
                                        float(w(1, 0) - w(0, 1)) / 2);
            const glm::vec3 omega = eulerRateJacobian(glm::vec3(e), c) * glm::vec3(de);
            EXPECT_LT(glm::length(omega - omegaOracle), 2e-2f) << name(c);
        }
}

TEST(Rotations, JacobianRankIsThreeAwayFromTheLockAndTwoAtIt) {
    std::mt19937 rng(18);
    std::uniform_real_distribution<float> angle(-kPi, kPi);
    for (EulerConvention c : kConventions) {
        const bool proper = isProperEuler(c.sequence);
        for (int n = 0; n < 500; ++n) {
            const glm::vec3 e(angle(rng), angle(rng), angle(rng));
            const glm::mat3 j = eulerRateJacobian(e, c);
            const SingularValues sv = singularValues(j);
            // Closed form: columns are unit, u1 ⟂ u2 ⟂ u3 and u1·u3 = ±sin θ2 (Cardan), ±cos θ2 (Euler),
            // so σ = sqrt(1 + s), 1, sqrt(1 − s) with s = |u1·u3|.
            const float s = proper ? std::fabs(std::cos(e.y)) : std::fabs(std::sin(e.y));
            EXPECT_NEAR(sv.sigma.x, std::sqrt(1 + s), 1e-4f) << name(c);
            EXPECT_NEAR(sv.sigma.y, 1.0f, 1e-4f);
            EXPECT_NEAR(sv.sigma.z, std::sqrt(std::fmax(1 - s, 0.0f)), 2e-3f);
            // Eigen's SVD as a second oracle.
            const Eigen::Vector3f eig = Eigen::JacobiSVD<Eigen::Matrix3f>(toEigen(j)).singularValues();
            for (int i = 0; i < 3; ++i) EXPECT_NEAR(sv.sigma[i], eig[i], 1e-4f);
            EXPECT_NEAR(std::fabs(determinant3(j)), proper ? std::fabs(std::sin(e.y)) : std::fabs(std::cos(e.y)),
                        1e-5f);
            if (!atGimbalLock(e, c)) EXPECT_EQ(sv.rank, 3) << name(c);
            // At the lock: rank 2, and the first and third ring axes are the same line.
            const glm::vec3 locked(e.x, proper ? (n % 2 ? 0.0f : kPi) : (n % 2 ? kPi / 2 : -kPi / 2), e.z);
            const SingularValues svLock = singularValues(eulerRateJacobian(locked, c));
            EXPECT_EQ(svLock.rank, 2) << name(c);
            EXPECT_NEAR(svLock.sigma.x, std::sqrt(2.0f), 1e-5f);
            EXPECT_LT(svLock.sigma.z, 1e-5f);
            const auto axes = gimbalAxes(locked, c);
            EXPECT_NEAR(std::fabs(glm::dot(axes[0], axes[2])), 1.0f, 1e-6f);
        }
    }
}

TEST(Rotations, AtTheLockTheFirstAndThirdAnglesMakeTheSameMotion) {
    for (EulerConvention c : kConventions) {
        const bool proper = isProperEuler(c.sequence);
        const glm::vec3 lock(0.4f, proper ? 0.0f : kPi / 2, -0.3f), away(0.4f, proper ? 1.0f : 0.5f, -0.3f);
        for (int which = 0; which < 2; ++which) {
            const glm::vec3 e = which == 0 ? lock : away;
            const float d = 0.2f;
            const glm::mat3 r0 = eulerToMatrix(e, c);
            const glm::mat3 moveFirst = eulerToMatrix(e + glm::vec3(d, 0, 0), c);
            const glm::mat3 moveThird = eulerToMatrix(e + glm::vec3(0, 0, d), c);
            const glm::mat3 moveThirdBack = eulerToMatrix(e - glm::vec3(0, 0, d), c);
            const float same = std::fmin(maxDiff(moveFirst, moveThird), maxDiff(moveFirst, moveThirdBack));
            if (which == 0) EXPECT_LT(same, 1e-5f) << name(c);
            else EXPECT_GT(same, 0.05f) << name(c);
            EXPECT_GT(maxDiff(moveFirst, r0), 0.1f);
        }
    }
}

TEST(Rotations, SingularValuesOfGeneralMatricesMatchEigen) {
    std::mt19937 rng(19);
    std::uniform_real_distribution<float> u(-2, 2);
    for (int n = 0; n < 1000; ++n) {
        glm::mat3 m;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = u(rng);
        if (n % 10 == 0) m[2] = m[0] * 0.5f - m[1];  // rank 2
        const SingularValues sv = singularValues(m);
        const Eigen::Vector3f eig = Eigen::JacobiSVD<Eigen::Matrix3f>(toEigen(m)).singularValues();
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(sv.sigma[i], eig[i], 1e-4f);
        if (n % 10 == 0) EXPECT_EQ(sv.rank, 2);
    }
    EXPECT_EQ(singularValues(glm::mat3(0.0f)).rank, 0);
}

// ---------------------------------------------------------------- interpolation

TEST(Rotations, SlerpIsUnitLengthWithEqualAngleSteps) {
    std::mt19937 rng(20);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    for (int n = 0; n < 300; ++n) {
        const glm::quat q0 = quatNormalize(glm::quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)));
        const glm::quat q1 = quatNormalize(glm::quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)));
        for (bool shortest : {true, false}) {
            const int steps = 16;
            std::vector<glm::quat> path;
            for (int i = 0; i <= steps; ++i) {
                const QuatInterpolation s = slerp(q0, q1, float(i) / steps, shortest);
                EXPECT_NEAR(quatNorm(s.q), 1.0f, 1e-5f);
                path.push_back(s.q);
            }
            EXPECT_LT(quatDiffUpToSign(path.front(), q0), 1e-5f);
            EXPECT_LT(quatDiffUpToSign(path.back(), q1), 1e-5f);
            // Equal 4D angles per step: acos(Qi·Qi+1) is Ω/steps every time.
            const float omega =
                std::acos(std::clamp(shortest ? std::fabs(quatDot(q0, q1)) : quatDot(q0, q1), -1.0f, 1.0f));
            for (int i = 0; i < steps; ++i) {
                EXPECT_NEAR(std::acos(std::clamp(quatDot(path[i], path[i + 1]), -1.0f, 1.0f)), omega / steps, 2e-3f);
                // and the body turns by the same angle each step: 2Ω/steps (while that is under 180°).
                if (2.0f * omega / steps < 3.0f)
                    EXPECT_NEAR(angleBetweenRad(path[i], path[i + 1]), 2.0f * omega / steps, 4e-3f);
            }
            // Against GLM: slerp takes the shortest path, mix does not.
            for (float t : {0.25f, 0.5f, 0.8f}) {
                const glm::quat g = shortest ? glm::slerp(q0, q1, t) : glm::mix(q0, q1, t);
                EXPECT_LT(quatDiffUpToSign(slerp(q0, q1, t, shortest).q, g), 1e-4f);
            }
        }
    }
}

TEST(Rotations, ShortestPathToggleTurnsLessThanHalfATurn) {
    // Two rotations about k, 100° and −100°: 160° the short way through 180°, 200° the long way.
    const glm::quat q0 = axisAngleToQuat({{0, 0, 1}, 100.0f * kPi / 180}),
                    q1 = axisAngleToQuat({{0, 0, 1}, -100.0f * kPi / 180});
    ASSERT_LT(quatDot(q0, q1), 0.0f);
    const QuatInterpolation shortHalf = slerp(q0, q1, 0.5f, true), longHalf = slerp(q0, q1, 0.5f, false);
    EXPECT_TRUE(shortHalf.flipped);
    EXPECT_FALSE(longHalf.flipped);
    EXPECT_NEAR(angleBetweenRad(q0, shortHalf.q), 80.0f * kPi / 180, 1e-4f);
    EXPECT_NEAR(angleBetweenRad(q0, longHalf.q), 100.0f * kPi / 180, 1e-4f);
    EXPECT_LT(maxDiff(quatToMatrix(shortHalf.q), elementaryRotation(Axis::K, kPi)), 1e-5f);   // through 180°
    EXPECT_LT(maxDiff(quatToMatrix(longHalf.q), glm::mat3(1.0f)), 1e-5f);        // back through 0°
    // Q to −Q the long way is a full turn about an arbitrary axis: flagged, never NaN.
    const QuatInterpolation full = slerp(q0, glm::quat(-q0.w, -q0.x, -q0.y, -q0.z), 0.5f, false);
    EXPECT_TRUE(full.ambiguous);
    EXPECT_NEAR(quatNorm(full.q), 1.0f, 1e-5f);
    EXPECT_NEAR(angleBetweenRad(q0, full.q), kPi, 1e-3f);
    EXPECT_TRUE(nlerp(q0, glm::quat(-q0.w, -q0.x, -q0.y, -q0.z), 0.5f, false).ambiguous);
}

TEST(Rotations, NlerpIsUnitButNotConstantSpeed) {
    const glm::quat q0(1, 0, 0, 0), q1 = axisAngleToQuat({{0, 1, 0}, 170.0f * kPi / 180});
    std::vector<float> stepAngles;
    glm::quat prev = q0;
    for (int i = 1; i <= 10; ++i) {
        const QuatInterpolation n = nlerp(q0, q1, i / 10.0f, true);
        EXPECT_NEAR(quatNorm(n.q), 1.0f, 1e-6f);
        stepAngles.push_back(angleBetweenRad(prev, n.q));
        prev = n.q;
    }
    EXPECT_GT(stepAngles[4] / stepAngles[0], 1.5f);  // faster in the middle of the chord
    EXPECT_LT(quatDiffUpToSign(nlerp(q0, q1, 0.5f, true).q, slerp(q0, q1, 0.5f, true).q),
              1e-5f);  // symmetric: same midpoint
}

TEST(Rotations, EulerLerpHasAVaryingAngularSpeed) {
    const EulerConvention c{EulerSequence::ZYX, EulerFrame::Intrinsic};
    const glm::vec3 e0(0, 0, 0), e1(kPi / 2, kPi / 3, kPi / 2);
    EXPECT_EQ(eulerLerp(e0, e1, 0.5f), 0.5f * e1);
    float minStep = 10, maxStep = 0;
    glm::quat prev = eulerToQuat(e0, c);
    for (int i = 1; i <= 20; ++i) {
        const glm::quat q = eulerToQuat(eulerLerp(e0, e1, i / 20.0f), c);
        const float step = angleBetweenRad(prev, q);
        minStep = std::fmin(minStep, step);
        maxStep = std::fmax(maxStep, step);
        prev = q;
    }
    EXPECT_GT(maxStep / minStep, 1.05f);
    EXPECT_LT(maxDiff(eulerToMatrix(eulerLerp(e0, e1, 1.0f), c), eulerToMatrix(e1, c)), 1e-6f);
}

TEST(Rotations, MatrixLerpHalfwayBetweenRotations90DegreesApartIsNotARotation) {
    std::mt19937 rng(21);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    for (int n = 0; n < 500; ++n) {
        const glm::quat q0 = quatNormalize(glm::quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)));
        const glm::vec3 axis = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        const glm::mat3 a = quatToMatrix(q0), b = quatToMatrix(quatMultiply(axisAngleToQuat({axis, kPi / 2}), q0));
        const glm::mat3 half = matrixLerp(a, b, 0.5f);
        // Closed form: B = R90·A, so (A + B)/2 = (I + R90)/2·A; the eigenvalues of (I + R_θ)/2 are
        // 1 and (1 + e^±iθ)/2, so det = (1 + cos θ)/2 = 1/2; and MᵀM − I = (u·uᵀ − I)/2, of norm √(1/2).
        EXPECT_LT(determinant3(half), 1.0f);
        EXPECT_NEAR(determinant3(half), 0.5f, 1e-4f);
        EXPECT_NEAR(orthonormalityError(half), std::sqrt(0.5f), 1e-4f);
        EXPECT_LT(maxDiff(matrixLerp(a, b, 0.0f), a), 1e-7f);
        EXPECT_LT(maxDiff(matrixLerp(a, b, 1.0f), b), 1e-6f);
    }
}
