// Chapter 1.3: the seed's projections against closed forms and Eigen, OpenGL's against GLM.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <ostream>
#include <random>
#include <set>
#include <string>

#include "math/homogeneous.hpp"
#include "math/projections.hpp"
#include "math/rows.hpp"
#include "ui/math_names.hpp"

using namespace ms::math;

// gtest prints the case by name when an expectation fails.
namespace ms::math {
void PrintTo(ProjectionCase c, std::ostream* os) { *os << ms::ui::caseName(c); }
}  // namespace ms::math

namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }
bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        if (!finite(m[c])) return false;
    return true;
}

void expectMatNear(const glm::mat4& got, const glm::mat4& expected, float tol) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const float scale = std::fmax(1.0f, std::fabs(at(expected, r, c)));
            EXPECT_NEAR(at(got, r, c), at(expected, r, c), tol * scale) << "row " << r << " col " << c;
        }
}

// Every projected result, flagged or not, must be free of NaN and infinities.
void expectNoNan(const Projected& p) {
    EXPECT_TRUE(finite(p.posHomogeneous));
    EXPECT_TRUE(finite(p.posProjected));
    EXPECT_TRUE(finite(p.runOffDir));
}

// Intersection of the 2D lines (a0, a1) and (b0, b1), solved by Eigen.
Eigen::Vector2d intersect(glm::vec2 a0, glm::vec2 a1, glm::vec2 b0, glm::vec2 b1) {
    Eigen::Matrix2d m;
    m << a1.x - a0.x, -(b1.x - b0.x), a1.y - a0.y, -(b1.y - b0.y);
    const Eigen::Vector2d rhs(b0.x - a0.x, b0.y - a0.y);
    const Eigen::Vector2d st = m.colPivHouseholderQr().solve(rhs);
    return {a0.x + st(0) * (a1.x - a0.x), a0.y + st(0) * (a1.y - a0.y)};
}

}  // namespace

// ---- The seed's matrices -------------------------------------------------------------------

TEST(Projections, SeedPerspectiveEntryByEntry) {
    const float f = 2.5f;
    const FlaggedMatrix m = seedPerspective(f);
    ASSERT_TRUE(m.ok());
    // The slide, read row by row: identity 3x3 block, last row (0, 0, 1/f, 0).
    const float slide[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 1 / f, 0}};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(at(m.matrix, r, c), slide[r][c]);
}

TEST(Projections, SeedOrthographicEntryByEntry) {
    const float f = 1.75f;
    const FlaggedMatrix m = seedOrthographic(f);
    ASSERT_TRUE(m.ok());
    // Third row (0, 0, 0, f).
    const float slide[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, f}, {0, 0, 0, 1}};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(at(m.matrix, r, c), slide[r][c]);
}

TEST(Projections, SeedMatricesActLikeEigenRowMatrices) {
    // Eigen's comma initializer reads rows, like the slide: an independent check of the layout.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-4, 4), uf(0.3f, 6.0f);
    for (int n = 0; n < 200; ++n) {
        const float f = uf(rng);
        Eigen::Matrix4d persp, ortho;
        persp << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1.0 / f, 0;
        ortho << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, f, 0, 0, 0, 1;
        const Eigen::Vector4d p(u(rng), u(rng), u(rng), 1.0);
        const Eigen::Vector4d qp = persp * p, qo = ortho * p;
        const glm::vec4 gp = apply(seedPerspective(f).matrix, glm::vec4(p(0), p(1), p(2), 1));
        const glm::vec4 go = apply(seedOrthographic(f).matrix, glm::vec4(p(0), p(1), p(2), 1));
        for (int i = 0; i < 4; ++i) {
            EXPECT_NEAR(gp[i], qp(i), 1e-4);
            EXPECT_NEAR(go[i], qo(i), 1e-4);
        }
    }
}

TEST(Projections, SeedPerspectiveClosedForm) {
    // (x, y, z, 1) -> (f·x/z, f·y/z, f) for every point in front of the eye.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-10, 10), uz(0.1f, 50.0f), uf(0.05f, 8.0f);
    for (int n = 0; n < 2000; ++n) {
        const float f = uf(rng);
        const glm::vec3 p(u(rng), u(rng), uz(rng));
        const Projected q = projectPoint(seedPerspective(f).matrix, p);
        ASSERT_EQ(q.status, ProjectionCase::Ok);
        ASSERT_TRUE(q.divided);
        EXPECT_NEAR(q.posHomogeneous.w, p.z / f, 1e-4f * std::fmax(1.0f, p.z / f));
        EXPECT_NEAR(q.posProjected.x, f * p.x / p.z, 1e-4f * std::fmax(1.0f, std::fabs(f * p.x / p.z)));
        EXPECT_NEAR(q.posProjected.y, f * p.y / p.z, 1e-4f * std::fmax(1.0f, std::fabs(f * p.y / p.z)));
        EXPECT_NEAR(q.posProjected.z, f, 1e-5f * f);
    }
}

TEST(Projections, SeedOrthographicClosedForm) {
    // (x, y, z, 1) -> (x, y, f): the depth is forgotten, w stays 1.
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> u(-10, 10), uf(-8.0f, 8.0f);
    for (int n = 0; n < 2000; ++n) {
        const float f = uf(rng);
        const glm::vec3 p(u(rng), u(rng), u(rng));
        const Projected q = projectPoint(seedOrthographic(f).matrix, p);
        ASSERT_EQ(q.status, ProjectionCase::Ok);
        EXPECT_FLOAT_EQ(q.posHomogeneous.w, 1.0f);
        EXPECT_FLOAT_EQ(q.posProjected.x, p.x);
        EXPECT_FLOAT_EQ(q.posProjected.y, p.y);
        EXPECT_FLOAT_EQ(q.posProjected.z, f);
    }
}

TEST(Projections, PerspectiveShrinksWithDistanceOrthographicDoesNot) {
    // Two copies of one segment, one twice as far: half the size in perspective, same in ortho.
    const float f = 1.0f;
    const glm::mat4 persp = seedPerspective(f).matrix, ortho = seedOrthographic(f).matrix;
    auto width = [](const glm::mat4& m, float z) {
        return projectPoint(m, {1, 0, z}).posProjected.x - projectPoint(m, {-1, 0, z}).posProjected.x;
    };
    EXPECT_NEAR(width(persp, 8.0f), 0.5f * width(persp, 4.0f), 1e-6f);
    EXPECT_FLOAT_EQ(width(ortho, 8.0f), width(ortho, 4.0f));
}

// ---- Vanishing points ----------------------------------------------------------------------

TEST(Projections, VanishingPointIsTheImageOfTheDirection) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-3, 3), uz(2.0f, 6.0f), uf(0.5f, 3.0f);
    for (int n = 0; n < 300; ++n) {
        const float f = uf(rng);
        const glm::mat4 m = seedPerspective(f).matrix;
        const glm::vec3 dir(u(rng), u(rng), std::fabs(u(rng)) + 0.5f);  // going away from the eye
        const Projected vp = vanishingPoint(m, dir);
        ASSERT_EQ(vp.status, ProjectionCase::Ok);
        // Closed form: the image of the direction (f·dx/dz, f·dy/dz, f).
        EXPECT_NEAR(vp.posProjected.x, f * dir.x / dir.z, 1e-4f);
        EXPECT_NEAR(vp.posProjected.y, f * dir.y / dir.z, 1e-4f);
        EXPECT_NEAR(vp.posProjected.z, f, 1e-5f);

        // Two parallel lines through different points: their images cross there (Eigen solves).
        const glm::vec3 a(u(rng), u(rng), uz(rng)), b(u(rng), u(rng), uz(rng));
        auto img = [&](glm::vec3 p) { return glm::vec2(projectPoint(m, p).posProjected); };
        const Eigen::Vector2d cross = intersect(img(a), img(a + dir), img(b), img(b + dir));
        if (std::fabs(glm::dot(glm::normalize(glm::cross(a - b, dir)), glm::vec3(0, 0, 1))) < 0.05f)
            continue;  // the two lines' plane passes almost through the eye: images nearly coincide
        EXPECT_NEAR(cross(0), vp.posProjected.x, 2e-2 * std::fmax(1.0, std::fabs(cross(0))));
        EXPECT_NEAR(cross(1), vp.posProjected.y, 2e-2 * std::fmax(1.0, std::fabs(cross(1))));

        // And a point running far along one line approaches it.
        const glm::vec2 far = img(a + 1.0e4f * dir);
        EXPECT_NEAR(far.x, vp.posProjected.x, 1e-2f);
        EXPECT_NEAR(far.y, vp.posProjected.y, 1e-2f);
    }
}

TEST(Projections, RailsMeetAtTheHorizon) {
    // Two rails on the ground y = -1, parallel to k: their vanishing point is the image centre,
    // and every horizontal direction vanishes on the horizon y = 0.
    const glm::mat4 m = seedPerspective(1.5f).matrix;
    const Projected vp = vanishingPoint(m, {0, 0, 1});
    EXPECT_EQ(vp.status, ProjectionCase::Ok);
    EXPECT_FLOAT_EQ(vp.posProjected.x, 0.0f);
    EXPECT_FLOAT_EQ(vp.posProjected.y, 0.0f);
    for (float dx : {-2.0f, -0.5f, 0.3f, 4.0f})
        EXPECT_FLOAT_EQ(vanishingPoint(m, {dx, 0, 1}).posProjected.y, 0.0f);
}

TEST(Projections, NoVanishingPointParallelToImageOrInOrthographic) {
    const Projected side = vanishingPoint(seedPerspective(2.0f).matrix, {1, 0.5f, 0});
    EXPECT_EQ(side.status, ProjectionCase::ParallelToImage);
    EXPECT_FALSE(side.divided);
    EXPECT_NEAR(glm::length(side.runOffDir), 1.0f, 1e-6f);
    expectNoNan(side);
    // Orthographic: every direction keeps w = 0, lines stay parallel.
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-3, 3);
    for (int n = 0; n < 100; ++n) {
        const Projected o = vanishingPoint(seedOrthographic(2.0f).matrix, {u(rng), u(rng), u(rng)});
        EXPECT_EQ(o.status, ProjectionCase::ParallelToImage);
        expectNoNan(o);
    }
}

TEST(Projections, VanishingPointUnderGlPerspective) {
    // Same idea through GL's matrix: the image of (dir, 0) equals the limit of far points.
    const glm::mat4 p = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 100.0f);
    const glm::vec3 dir = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
    const Projected vp = vanishingPoint(p, dir);
    ASSERT_EQ(vp.status, ProjectionCase::Ok);
    const glm::vec4 farClip = p * glm::vec4(glm::vec3(1, 2, -3) + 1.0e5f * dir, 1.0f);
    EXPECT_NEAR(vp.posProjected.x, farClip.x / farClip.w, 1e-3f);
    EXPECT_NEAR(vp.posProjected.y, farClip.y / farClip.w, 1e-3f);
}

// ---- The blend -----------------------------------------------------------------------------

TEST(Projections, BlendEndsAreTheTwoMatrices) {
    const glm::mat4 persp = seedPerspective(2.0f).matrix, ortho = seedOrthographic(2.0f).matrix;
    EXPECT_EQ(blendProjection(persp, ortho, 0.0f), persp);
    EXPECT_EQ(blendProjection(persp, ortho, 1.0f), ortho);
    EXPECT_EQ(blendProjection(persp, ortho, -3.0f), persp);  // clamped
    EXPECT_EQ(blendProjection(persp, ortho, 7.0f), ortho);
    EXPECT_EQ(blendProjection(persp, ortho, kNan), persp);
    expectMatNear(blendProjection(persp, ortho, 0.25f), 0.75f * persp + 0.25f * ortho, 1e-6f);
}

TEST(Projections, SeedBlendIsAPerspectiveFromAnEyeMovedBack) {
    // The blended image stays on z = f and equals a seed perspective seen from z = -d,
    // d = t·f/(1 - t), onto the same plane (distance f + d from that eye).
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(-3, 3), uz(1.0f, 20.0f), uf(0.5f, 4.0f), ut(0.0f, 0.95f);
    for (int n = 0; n < 500; ++n) {
        const float f = uf(rng), t = ut(rng);
        const glm::vec3 p(u(rng), u(rng), uz(rng));
        const glm::mat4 blend = blendProjection(seedPerspective(f).matrix, seedOrthographic(f).matrix, t);
        const Projected q = projectPoint(blend, p);
        ASSERT_EQ(q.status, ProjectionCase::Ok);
        float d = -1;
        ASSERT_TRUE(seedBlendEyeBack(f, t, &d));
        EXPECT_NEAR(d, t * f / (1 - t), 1e-4f * std::fmax(1.0f, d));
        const Projected moved = projectPoint(seedPerspective(f + d).matrix, p + glm::vec3(0, 0, d));
        EXPECT_NEAR(q.posProjected.x, moved.posProjected.x, 1e-4f);
        EXPECT_NEAR(q.posProjected.y, moved.posProjected.y, 1e-4f);
        EXPECT_NEAR(q.posProjected.z, f, 1e-4f);
        // Closed form: f·x / ((1 - t)·z + t·f).
        EXPECT_NEAR(q.posProjected.x, f * p.x / ((1 - t) * p.z + t * f), 1e-4f);
    }
    float d = 5;
    EXPECT_FALSE(seedBlendEyeBack(2.0f, 1.0f, &d));  // the eye at infinity
    EXPECT_EQ(d, 5.0f);
    EXPECT_FALSE(seedBlendEyeBack(kNan, 0.5f, &d));
}

TEST(Projections, GlBlendKeepsNearAndFarOnTheNdcFaces) {
    const float n = 0.5f, f = 30.0f;
    const glm::mat4 persp = glm::perspective(glm::radians(50.0f), 1.5f, n, f);
    const glm::mat4 ortho = glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, n, f);
    for (float t : {0.0f, 0.1f, 0.5f, 0.9f, 1.0f}) {
        const glm::mat4 m = blendProjection(persp, ortho, t);
        EXPECT_NEAR(projectPoint(m, {0.3f, 0.2f, -n}).posProjected.z, -1.0f, 1e-4f) << t;
        EXPECT_NEAR(projectPoint(m, {0.3f, 0.2f, -f}).posProjected.z, 1.0f, 1e-4f) << t;
        // Depth stays ordered between the planes.
        float last = -2.0f;
        for (float dist = n; dist <= f; dist += 1.0f) {
            const float z = projectPoint(m, {0, 0, -dist}).posProjected.z;
            EXPECT_GT(z, last);
            last = z;
        }
    }
}

// ---- OpenGL's matrices against GLM ---------------------------------------------------------

TEST(Projections, PerspectiveGlMatchesGlm) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> uFov(5.0f, 170.0f), uAsp(0.3f, 3.0f), uN(0.01f, 5.0f), uD(0.5f, 500.0f);
    for (int n = 0; n < 1000; ++n) {
        const float fovyRad = glm::radians(uFov(rng)), aspect = uAsp(rng), zn = uN(rng), zf = zn + uD(rng);
        const FlaggedMatrix m = perspectiveGl(fovyRad, aspect, zn, zf);
        ASSERT_TRUE(m.ok());
        expectMatNear(m.matrix, glm::perspective(fovyRad, aspect, zn, zf), 1e-5f);
        // gluPerspective is the symmetric frustum with top = n·tan(fovy/2).
        const float top = zn * std::tan(0.5f * fovyRad), right = top * aspect;
        expectMatNear(m.matrix, frustumGl(-right, right, -top, top, zn, zf).matrix, 1e-5f);
    }
}

TEST(Projections, FrustumGlMatchesGlm) {
    std::mt19937 rng(22);
    std::uniform_real_distribution<float> u(-3, 3), uN(0.05f, 5.0f), uD(0.5f, 200.0f), uW(0.2f, 4.0f);
    for (int n = 0; n < 1000; ++n) {
        const float l = u(rng), r = l + uW(rng), b = u(rng), t = b + uW(rng);
        const float zn = uN(rng), zf = zn + uD(rng);
        const FlaggedMatrix m = frustumGl(l, r, b, t, zn, zf);
        ASSERT_TRUE(m.ok());
        expectMatNear(m.matrix, glm::frustum(l, r, b, t, zn, zf), 1e-5f);
    }
}

TEST(Projections, OrthoGlMatchesGlm) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> u(-3, 3), uN(-5.0f, 5.0f), uD(0.5f, 200.0f), uW(0.2f, 8.0f);
    for (int n = 0; n < 1000; ++n) {
        const float l = u(rng), r = l + uW(rng), b = u(rng), t = b + uW(rng);
        const float zn = uN(rng), zf = zn + uD(rng);
        const FlaggedMatrix m = orthoGl(l, r, b, t, zn, zf);
        ASSERT_TRUE(m.ok());
        expectMatNear(m.matrix, glm::ortho(l, r, b, t, zn, zf), 1e-5f);
    }
}

TEST(Projections, ClipToNdcMatchesGlmDivision) {
    std::mt19937 rng(24);
    std::uniform_real_distribution<float> u(-5, 5), uz(-60.0f, -0.2f);
    const glm::mat4 p = perspectiveGl(glm::radians(70.0f), 1.6f, 0.1f, 80.0f).matrix;
    for (int n = 0; n < 1000; ++n) {
        const glm::vec3 posEye(u(rng), u(rng), uz(rng));
        const glm::vec4 posClip = glm::perspective(glm::radians(70.0f), 1.6f, 0.1f, 80.0f) * glm::vec4(posEye, 1);
        const Projected q = projectPoint(p, posEye);
        ASSERT_EQ(q.status, ProjectionCase::Ok);
        EXPECT_NEAR(q.posHomogeneous.w, -posEye.z, 1e-5f);  // GL's w is the distance to the eye
        const glm::vec3 posNdc = glm::vec3(posClip) / posClip.w;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(q.posProjected[i], posNdc[i], 1e-4f);
    }
}

TEST(Projections, FocalAndFieldOfViewDescribeTheSameCamera) {
    // A window of half-height h at distance f: the seed's image y' = f·y/z, scaled by 1/h,
    // is GL's y_ndc under fovy = 2·atan(h/f) (GL looks down -z, so z_gl = -z).
    std::mt19937 rng(25);
    std::uniform_real_distribution<float> u(-3, 3), uz(1.0f, 30.0f), uf(0.2f, 5.0f), uh(0.2f, 3.0f);
    for (int n = 0; n < 500; ++n) {
        const float f = uf(rng), h = uh(rng);
        const float fovyRad = fovyFromFocal(f, h);
        EXPECT_NEAR(focalFromFovy(fovyRad), f / h, 1e-3f * f / h);
        const glm::vec3 p(u(rng), u(rng), uz(rng));
        const Projected seed = projectPoint(seedPerspective(f).matrix, p);
        const Projected gl = projectPoint(perspectiveGl(fovyRad, 1.0f, 0.1f, 100.0f).matrix, {p.x, p.y, -p.z});
        EXPECT_NEAR(gl.posProjected.y, seed.posProjected.y / h, 1e-3f * std::fmax(1.0f, std::fabs(gl.posProjected.y)));
        EXPECT_NEAR(gl.posProjected.x, seed.posProjected.x / h, 1e-3f * std::fmax(1.0f, std::fabs(gl.posProjected.x)));
    }
    EXPECT_NEAR(fovyFromFocal(1.0f, 1.0f), glm::half_pi<float>(), 1e-6f);
    EXPECT_EQ(fovyFromFocal(0.0f, 1.0f), 0.0f);
    EXPECT_EQ(fovyFromFocal(-1.0f, 1.0f), 0.0f);
    EXPECT_EQ(focalFromFovy(0.0f), 0.0f);
    EXPECT_EQ(focalFromFovy(glm::pi<float>()), 0.0f);
}

// ---- The picture the demo renders ----------------------------------------------------------

TEST(Projections, SeedToGlEyeIsAHalfTurnAboutJ) {
    expectMatNear(seedToGlEye(), glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(0, 1, 0)), 1e-6f);
    EXPECT_FLOAT_EQ(glm::determinant(seedToGlEye()), 1.0f);  // no mirror: both frames right-handed
}

TEST(Projections, BlendHalfExtentIsHarmonic) {
    EXPECT_FLOAT_EQ(blendHalfExtent(2.0f, 6.0f, 0.0f), 2.0f);
    EXPECT_FLOAT_EQ(blendHalfExtent(2.0f, 6.0f, 1.0f), 6.0f);
    EXPECT_FLOAT_EQ(blendHalfExtent(2.0f, 6.0f, 0.5f), 3.0f);  // 1 / (0.25 + 1/12)
    EXPECT_EQ(blendHalfExtent(0.0f, 6.0f, 0.5f), 0.0f);
    EXPECT_FLOAT_EQ(blendHalfExtent(0.0f, 6.0f, 1.0f), 6.0f);  // f = 0 does not matter once orthographic
    EXPECT_FLOAT_EQ(blendHalfExtent(2.0f, -1.0f, 0.0f), 2.0f);
    EXPECT_EQ(blendHalfExtent(-2.0f, 6.0f, 0.0f), 0.0f);
    EXPECT_EQ(blendHalfExtent(2.0f, kNan, 0.5f), 0.0f);
}

TEST(Projections, ImageViewShowsTheSeedImageInTheBlendedWindow) {
    // What the demo renders (GL's matrices) lands where the seed's matrices say, for any blend.
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> u(-3, 3), uz(1.0f, 20.0f), uf(0.3f, 4.0f), ut(0.0f, 1.0f);
    std::uniform_real_distribution<float> uFov(20.0f, 120.0f), uW(1.0f, 10.0f), uA(0.5f, 2.5f);
    for (int n = 0; n < 1000; ++n) {
        ProjectionCamera cam;
        cam.f = uf(rng);
        cam.fovyRad = glm::radians(uFov(rng));
        cam.aspect = uA(rng);
        cam.zNear = 0.05f;
        cam.zFar = 60.0f;
        cam.orthoWidth = uW(rng);
        cam.blend = n % 10 == 0 ? 0.0f : (n % 10 == 1 ? 1.0f : ut(rng));
        const FlaggedMatrix m = imageViewMatrix(cam);
        ASSERT_TRUE(m.ok());
        const glm::vec3 p(u(rng), u(rng), uz(rng));
        const Projected ndc = projectPoint(m.matrix, p);
        ASSERT_EQ(ndc.status, ProjectionCase::Ok);
        const glm::mat4 seed =
            blendProjection(seedPerspective(cam.f).matrix, seedOrthographic(cam.f).matrix, cam.blend);
        const Projected image = projectPoint(seed, p);
        const float perspHalfH = cam.f * std::tan(0.5f * cam.fovyRad);
        const float halfH = blendHalfExtent(perspHalfH, 0.5f * cam.orthoWidth / cam.aspect, cam.blend);
        const float halfW = blendHalfExtent(perspHalfH * cam.aspect, 0.5f * cam.orthoWidth, cam.blend);
        EXPECT_NEAR(ndc.posProjected.x, -image.posProjected.x / halfW,
                    2e-4f * std::fmax(1.0f, std::fabs(ndc.posProjected.x)));
        EXPECT_NEAR(ndc.posProjected.y, image.posProjected.y / halfH,
                    2e-4f * std::fmax(1.0f, std::fabs(ndc.posProjected.y)));
    }
}

TEST(Projections, ImageViewFlagsItsHardCases) {
    ProjectionCamera cam;
    cam.f = 0.0f;
    EXPECT_EQ(imageViewMatrix(cam).status, ProjectionCase::FocalTooSmall);
    cam.blend = 1.0f;  // pure orthographic: f plays no part
    EXPECT_TRUE(imageViewMatrix(cam).ok());
    cam.orthoWidth = 0.0f;
    EXPECT_EQ(imageViewMatrix(cam).status, ProjectionCase::EmptyWindow);
    cam = ProjectionCamera{};
    cam.f = -1.0f;
    EXPECT_EQ(imageViewMatrix(cam).status, ProjectionCase::FocalNegative);
    cam = ProjectionCamera{};
    cam.zNear = 5.0f;
    cam.zFar = 5.0f;
    EXPECT_EQ(imageViewMatrix(cam).status, ProjectionCase::NearNotBeforeFar);
    EXPECT_EQ(imageViewMatrix(cam).matrix, glm::mat4(1.0f));
    cam = ProjectionCamera{};
    cam.fovyRad = 0.0f;
    EXPECT_EQ(imageViewMatrix(cam).status, ProjectionCase::BadFieldOfView);
    cam = ProjectionCamera{};
    cam.blend = kNan;
    EXPECT_EQ(imageViewMatrix(cam).status, ProjectionCase::InvalidInput);
}

// ---- Depth in NDC --------------------------------------------------------------------------

TEST(Projections, DepthPerspectiveMatchesGlmAndIsNonLinear) {
    const float n = 0.5f, f = 50.0f;
    const glm::mat4 p = glm::perspective(glm::radians(45.0f), 1.0f, n, f);
    for (float dist = n; dist <= f; dist *= 1.3f) {
        const Depth d = depthPerspective(dist, n, f);
        ASSERT_EQ(d.status, ProjectionCase::Ok);
        const glm::vec4 c = p * glm::vec4(0, 0, -dist, 1);
        EXPECT_NEAR(d.ndc, c.z / c.w, 1e-5f);
        EXPECT_NEAR(d.window, 0.5f * (c.z / c.w + 1.0f), 1e-5f);
    }
    EXPECT_NEAR(depthPerspective(n, n, f).ndc, -1.0f, 1e-6f);
    EXPECT_NEAR(depthPerspective(f, n, f).ndc, 1.0f, 1e-6f);
    // Half the depth range is spent within 2n of the eye: 2fn/((f-n)·d) halves at d = 2n/(1+n/f).
    EXPECT_NEAR(depthPerspective(2 * n * f / (f + n), n, f).ndc, 0.0f, 1e-5f);
}

TEST(Projections, DepthOrthoMatchesGlmAndIsLinear) {
    const float n = -2.0f, f = 18.0f;
    const glm::mat4 o = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, n, f);
    for (float dist = n; dist <= f; dist += 0.7f) {
        const Depth d = depthOrtho(dist, n, f);
        ASSERT_EQ(d.status, ProjectionCase::Ok);
        EXPECT_NEAR(d.ndc, (o * glm::vec4(0, 0, -dist, 1)).z, 1e-5f);
    }
    EXPECT_NEAR(depthOrtho(0.5f * (n + f), n, f).ndc, 0.0f, 1e-6f);  // the middle is the middle
}

// ---- Hard cases ----------------------------------------------------------------------------

TEST(Projections, FocalToZeroIsFlaggedAndCollapsesOntoTheEye) {
    for (float f : {0.0f, -0.0f, 1e-6f, -5e-5f}) {
        const FlaggedMatrix m = seedPerspective(f);
        EXPECT_EQ(m.status, ProjectionCase::FocalTooSmall) << f;
        EXPECT_TRUE(finite(m.matrix));
        const Projected q = projectPoint(m.matrix, {1, 2, 3});
        expectNoNan(q);
        EXPECT_TRUE(q.divided);
        EXPECT_NEAR(glm::length(glm::vec2(q.posProjected)), 0.0f, 1e-4f);  // the limit: the eye
    }
    // Just above the threshold the seed's matrix is used, and it is the same projection as
    // the f·M form (A ≡ k·A with k = f).
    const float f = 2.0f * kMinFocal;
    const FlaggedMatrix m = seedPerspective(f);
    EXPECT_EQ(m.status, ProjectionCase::Ok);
    EXPECT_FLOAT_EQ(at(m.matrix, 3, 2), 1.0f / f);
    const glm::vec4 p(1, 2, 3, 1);
    const glm::vec4 scaledImage(f * p.x, f * p.y, f * p.z, p.z);  // (f·M)·p
    EXPECT_TRUE(homogeneousEqual(apply(m.matrix, p), scaledImage, 1e-4f));
}

TEST(Projections, NegativeFocalPutsThePlaneBehindTheEye) {
    const float f = -1.5f;
    const FlaggedMatrix m = seedPerspective(f);
    EXPECT_EQ(m.status, ProjectionCase::FocalNegative);
    EXPECT_FLOAT_EQ(at(m.matrix, 3, 2), 1.0f / f);  // still the seed's matrix
    // A scene point in front (z > 0) gets w < 0; the division still gives the closed form,
    // an upside-down image on z = f < 0 (a camera obscura).
    const glm::vec3 p(1, 2, 4);
    const Projected q = projectPoint(m.matrix, p);
    EXPECT_EQ(q.status, ProjectionCase::BehindEye);
    EXPECT_LT(q.posHomogeneous.w, 0.0f);
    EXPECT_TRUE(q.divided);
    EXPECT_NEAR(q.posProjected.x, f * p.x / p.z, 1e-6f);
    EXPECT_NEAR(q.posProjected.y, f * p.y / p.z, 1e-6f);
    EXPECT_LT(q.posProjected.y, 0.0f);
    // A point behind the origin (z < 0) is in front of this plane: w > 0.
    EXPECT_EQ(projectPoint(m.matrix, {1, 2, -4}).status, ProjectionCase::Ok);
}

TEST(Projections, PointBehindTheEyeIsFlaggedNotDropped) {
    const float f = 2.0f;
    const glm::vec3 p(1, -3, -5);  // z < 0: behind the eye, w = z/f < 0
    const Projected q = projectPoint(seedPerspective(f).matrix, p);
    EXPECT_EQ(q.status, ProjectionCase::BehindEye);
    EXPECT_TRUE(q.divided);
    EXPECT_NEAR(q.posHomogeneous.w, p.z / f, 1e-6f);
    EXPECT_NEAR(q.posProjected.x, f * p.x / p.z, 1e-6f);  // flipped through the eye
    EXPECT_NEAR(q.posProjected.y, f * p.y / p.z, 1e-6f);
    expectNoNan(q);
    // GL: a point behind the camera (z_eye > 0) has w = -z_eye < 0.
    const Projected g = projectPoint(perspectiveGl(1.0f, 1.0f, 0.1f, 10.0f).matrix, {0, 0, 3});
    EXPECT_EQ(g.status, ProjectionCase::BehindEye);
    EXPECT_LT(g.posHomogeneous.w, 0.0f);
}

TEST(Projections, PointOnTheEyePlaneRunsOffWithoutNan) {
    const Projected q = projectPoint(seedPerspective(1.0f).matrix, {3, 4, 0});
    EXPECT_EQ(q.status, ProjectionCase::OnEyePlane);
    EXPECT_FALSE(q.divided);
    EXPECT_FLOAT_EQ(q.posHomogeneous.w, 0.0f);
    EXPECT_NEAR(q.runOffDir.x, 0.6f, 1e-6f);  // (3, 4, 0) / 5
    EXPECT_NEAR(q.runOffDir.y, 0.8f, 1e-6f);
    expectNoNan(q);
    // The eye itself: nothing to run off along, still no NaN.
    const Projected eye = projectPoint(seedPerspective(1.0f).matrix, {0, 0, 0});
    EXPECT_EQ(eye.status, ProjectionCase::OnEyePlane);
    EXPECT_EQ(eye.runOffDir, glm::vec3(0));
    expectNoNan(eye);
    // GL: z_eye = 0 gives w = 0 too.
    EXPECT_EQ(projectPoint(perspectiveGl(1.0f, 1.0f, 0.1f, 10.0f).matrix, {1, 1, 0}).status,
              ProjectionCase::OnEyePlane);
    // As the point nears the eye plane its image runs off, monotonically, along runOffDir.
    float last = 0;
    for (float z : {1.0f, 0.1f, 0.01f, 0.001f}) {
        const float len = glm::length(glm::vec2(projectPoint(seedPerspective(1.0f).matrix, {3, 4, z}).posProjected));
        EXPECT_GT(len, last);
        last = len;
    }
}

TEST(Projections, DivisionThatWouldOverflowIsFlagged) {
    const Projected q = divideByW({1e36f, 0, 0, 1e-5f});  // 1e41 > FLT_MAX
    EXPECT_EQ(q.status, ProjectionCase::OnEyePlane);
    EXPECT_FALSE(q.divided);
    EXPECT_NEAR(q.runOffDir.x, 1.0f, 1e-6f);
    expectNoNan(q);
}

TEST(Projections, NearNotBeforeFarIsFlagged) {
    for (float zf : {1.0f, 0.5f}) {  // near = far, near > far
        for (const FlaggedMatrix& m : {perspectiveGl(1.0f, 1.0f, 1.0f, zf), frustumGl(-1, 1, -1, 1, 1.0f, zf),
                                       orthoGl(-1, 1, -1, 1, 1.0f, zf)}) {
            EXPECT_EQ(m.status, ProjectionCase::NearNotBeforeFar);
            EXPECT_EQ(m.matrix, glm::mat4(1.0f));
        }
        EXPECT_EQ(depthPerspective(1.0f, 1.0f, zf).status, ProjectionCase::NearNotBeforeFar);
        EXPECT_EQ(depthOrtho(1.0f, 1.0f, zf).status, ProjectionCase::NearNotBeforeFar);
        EXPECT_FALSE(depthPerspective(1.0f, 1.0f, zf).valid);
    }
}

TEST(Projections, OtherBadGlParametersAreFlagged) {
    EXPECT_EQ(perspectiveGl(1.0f, 1.0f, 0.0f, 10.0f).status, ProjectionCase::NearNotPositive);
    EXPECT_EQ(perspectiveGl(1.0f, 1.0f, -1.0f, 10.0f).status, ProjectionCase::NearNotPositive);
    EXPECT_EQ(frustumGl(-1, 1, -1, 1, -0.5f, 10.0f).status, ProjectionCase::NearNotPositive);
    EXPECT_EQ(depthPerspective(1.0f, 0.0f, 10.0f).status, ProjectionCase::NearNotPositive);
    EXPECT_EQ(orthoGl(-1, 1, -1, 1, -0.5f, 10.0f).status, ProjectionCase::Ok);  // fine in ortho
    for (float fovy : {0.0f, -0.3f, glm::pi<float>(), 4.0f})
        EXPECT_EQ(perspectiveGl(fovy, 1.0f, 0.1f, 10.0f).status, ProjectionCase::BadFieldOfView) << fovy;
    EXPECT_EQ(perspectiveGl(1.0f, 0.0f, 0.1f, 10.0f).status, ProjectionCase::EmptyWindow);
    EXPECT_EQ(perspectiveGl(1.0f, -2.0f, 0.1f, 10.0f).status, ProjectionCase::EmptyWindow);
    EXPECT_EQ(frustumGl(1, 1, -1, 1, 0.1f, 10.0f).status, ProjectionCase::EmptyWindow);
    EXPECT_EQ(orthoGl(-1, 1, 2, 2, 0.1f, 10.0f).status, ProjectionCase::EmptyWindow);
}

TEST(Projections, DepthHardCases) {
    const Depth onEye = depthPerspective(0.0f, 0.1f, 10.0f);
    EXPECT_EQ(onEye.status, ProjectionCase::OnEyePlane);
    EXPECT_FALSE(onEye.valid);
    const Depth behind = depthPerspective(-2.0f, 0.1f, 10.0f);
    EXPECT_EQ(behind.status, ProjectionCase::BehindEye);
    EXPECT_TRUE(behind.valid);
    EXPECT_GT(behind.ndc, 1.0f);  // outside the cube: clipped
    EXPECT_TRUE(std::isfinite(depthPerspective(1e-30f, 0.1f, 10.0f).ndc));
}

TEST(Projections, NanAndInfinityAreInvalidInputEverywhere) {
    for (float bad : {kNan, kInf, -kInf}) {
        EXPECT_EQ(seedPerspective(bad).status, ProjectionCase::InvalidInput);
        EXPECT_EQ(seedOrthographic(bad).status, ProjectionCase::InvalidInput);
        EXPECT_EQ(perspectiveGl(bad, 1, 0.1f, 10).status, ProjectionCase::InvalidInput);
        EXPECT_EQ(frustumGl(-1, bad, -1, 1, 0.1f, 10).status, ProjectionCase::InvalidInput);
        EXPECT_EQ(orthoGl(-1, 1, -1, 1, 0.1f, bad).status, ProjectionCase::InvalidInput);
        EXPECT_EQ(depthPerspective(bad, 0.1f, 10).status, ProjectionCase::InvalidInput);
        EXPECT_EQ(depthOrtho(bad, 0.1f, 10).status, ProjectionCase::InvalidInput);
        const Projected q = projectPoint(seedPerspective(1.0f).matrix, {bad, 0, 1});
        EXPECT_EQ(q.status, ProjectionCase::InvalidInput);
        expectNoNan(q);
        const Projected v = vanishingPoint(seedPerspective(1.0f).matrix, {0, bad, 1});
        EXPECT_EQ(v.status, ProjectionCase::InvalidInput);
        expectNoNan(v);
        const Projected d = divideByW({1, 2, 3, bad});
        EXPECT_EQ(d.status, ProjectionCase::InvalidInput);
        expectNoNan(d);
        EXPECT_TRUE(finite(seedPerspective(bad).matrix));
    }
}

TEST(Projections, EveryCaseHasItsOwnNameAndExplanation) {
    std::set<std::string> names, texts;
    const ProjectionCase all[] = {ProjectionCase::Ok,           ProjectionCase::BehindEye,
                                  ProjectionCase::OnEyePlane,   ProjectionCase::ParallelToImage,
                                  ProjectionCase::FocalTooSmall, ProjectionCase::FocalNegative,
                                  ProjectionCase::NearNotBeforeFar, ProjectionCase::NearNotPositive,
                                  ProjectionCase::BadFieldOfView, ProjectionCase::EmptyWindow,
                                  ProjectionCase::InvalidInput};
    for (ProjectionCase c : all) {
        EXPECT_GT(std::string(ms::ui::explain(c)).size(), 10u);
        names.insert(ms::ui::caseName(c));
        texts.insert(ms::ui::explain(c));
    }
    EXPECT_EQ(names.size(), std::size(all));
    EXPECT_EQ(texts.size(), std::size(all));
}
