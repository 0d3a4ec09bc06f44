// Chapter 3.3: barycentric coordinates, perspective correction and the shading modes,
// against closed forms, hand-computed cases, Eigen (linear solves) and GLM.
#define GLM_ENABLE_EXPERIMENTAL  // glm/gtx/normal.hpp: glm::triangleNormal, the face-normal oracle
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/normal.hpp>
#include <random>

#include "math/interpolation.hpp"
#include "math/lighting.hpp"
#include "ui/math_names.hpp"

using namespace ms::math;

namespace {

void expectVecNear(const glm::vec3& actual, const glm::vec3& expected, float tol) {
    EXPECT_NEAR(actual.x, expected.x, tol);
    EXPECT_NEAR(actual.y, expected.y, tol);
    EXPECT_NEAR(actual.z, expected.z, tol);
}

// Oracle: solve [A B C; 1 1 1] λ = [P; 1] with Eigen (no areas involved).
glm::vec3 eigenBarycentric(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    Eigen::Matrix3d m;
    m << a.x, b.x, c.x, a.y, b.y, c.y, 1.0, 1.0, 1.0;
    const Eigen::Vector3d rhs(p.x, p.y, 1.0);
    const Eigen::Vector3d lambda = m.colPivHouseholderQr().solve(rhs);
    return glm::vec3(float(lambda(0)), float(lambda(1)), float(lambda(2)));
}

// Oracle in 3D: least-squares solve of [A B C; 1 1 1] λ = [P; 1] (exact for P in the plane).
glm::vec3 eigenBarycentric3d(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    Eigen::Matrix<double, 4, 3> m;
    m << a.x, b.x, c.x, a.y, b.y, c.y, a.z, b.z, c.z, 1.0, 1.0, 1.0;
    const Eigen::Vector4d rhs(p.x, p.y, p.z, 1.0);
    const Eigen::Vector3d lambda = m.colPivHouseholderQr().solve(rhs);
    return glm::vec3(float(lambda(0)), float(lambda(1)), float(lambda(2)));
}

// An arbitrary, non-linear function of the vertex data. It is not a lighting model; it
// only has to differ from point to point so that "where it is evaluated" shows.
glm::vec3 testShade(const glm::vec3& position, const glm::vec3& normal, const glm::vec3& color) {
    return color * (0.5f + 0.5f * normal.z * normal.z) + 0.1f * glm::sin(position);
}

}  // namespace

TEST(Interpolation, BarycentricAtVerticesEdgesAndCentroid) {
    const glm::vec2 a(0, 0), b(4, 0), c(0, 2);
    expectVecNear(barycentric(a, a, b, c).lambda, {1, 0, 0}, 1e-6f);
    expectVecNear(barycentric(b, a, b, c).lambda, {0, 1, 0}, 1e-6f);
    expectVecNear(barycentric(c, a, b, c).lambda, {0, 0, 1}, 1e-6f);
    expectVecNear(barycentric((a + b) * 0.5f, a, b, c).lambda, {0.5f, 0.5f, 0}, 1e-6f);
    expectVecNear(barycentric((a + b + c) / 3.0f, a, b, c).lambda, glm::vec3(kThird), 1e-6f);
}

TEST(Interpolation, BarycentricClosedFormRightTriangle) {
    // For A = (0,0), B = (4,0), C = (0,2): λ2 = x/4, λ3 = y/2, λ1 = 1 - x/4 - y/2.
    const glm::vec2 a(0, 0), b(4, 0), c(0, 2);
    for (const glm::vec2 p : {glm::vec2(1, 0.5f), glm::vec2(3, 0.2f), glm::vec2(-1, 3), glm::vec2(5, 5)}) {
        const Barycentric bary = barycentric(p, a, b, c);
        ASSERT_TRUE(bary.ok());
        expectVecNear(bary.lambda, {1.0f - p.x / 4.0f - p.y / 2.0f, p.x / 4.0f, p.y / 2.0f}, 1e-6f);
    }
    EXPECT_TRUE(inside(barycentric({1, 0.5f}, a, b, c)));
    EXPECT_FALSE(inside(barycentric({-1, 3}, a, b, c)));
    EXPECT_FALSE(inside(barycentric({5, 5}, a, b, c)));
}

TEST(Interpolation, BarycentricMatchesEigenSolveAndSumsToOne) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    int tested = 0;
    for (int i = 0; i < 500; ++i) {
        const glm::vec2 a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng)), p(u(rng), u(rng));
        if (std::fabs(signedArea2(a, b, c)) < 1.0f) continue;  // keep the oracle well conditioned
        const Barycentric bary = barycentric(p, a, b, c);
        ASSERT_TRUE(bary.ok());
        expectVecNear(bary.lambda, eigenBarycentric(p, a, b, c), 1e-3f);
        EXPECT_NEAR(bary.lambda.x + bary.lambda.y + bary.lambda.z, 1.0f, 1e-4f);
        // P = λ1·A + λ2·B + λ3·C
        const glm::vec2 back = interpolate(bary.lambda, a, b, c);
        EXPECT_NEAR(back.x, p.x, 1e-3f);
        EXPECT_NEAR(back.y, p.y, 1e-3f);
        ++tested;
    }
    EXPECT_GT(tested, 400);
}

TEST(Interpolation, BarycentricIsIndependentOfWinding) {
    const glm::vec2 a(0, 0), b(3, 1), c(1, 4), p(1.2f, 1.5f);
    const glm::vec3 ccw = barycentric(p, a, b, c).lambda;
    const glm::vec3 cw = barycentric(p, a, c, b).lambda;
    expectVecNear(cw, {ccw.x, ccw.z, ccw.y}, 1e-6f);
}

TEST(Interpolation, Barycentric3dMatchesEigenAndIgnoresOffPlaneOffset) {
    std::mt19937 rng(33);
    std::uniform_real_distribution<float> u(-5.0f, 5.0f);
    int checked = 0;
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) < 1.0f) continue;  // nearly degenerate: covered by its own test
        ++checked;
        const glm::vec3 lambda(u(rng), u(rng), 0.0f);
        const glm::vec3 weights(lambda.x, lambda.y, 1.0f - lambda.x - lambda.y);
        const glm::vec3 onPlane = interpolate(weights, a, b, c);
        const Barycentric bary = barycentric(onPlane, a, b, c);
        ASSERT_TRUE(bary.ok());
        expectVecNear(bary.lambda, eigenBarycentric3d(onPlane, a, b, c), 2e-3f);
        expectVecNear(bary.lambda, weights, 2e-3f);
        EXPECT_NEAR(bary.lambda.x + bary.lambda.y + bary.lambda.z, 1.0f, 1e-4f);
        // Lifting the point off the plane along n leaves its coordinates unchanged.
        const glm::vec3 lifted = onPlane + 3.0f * glm::normalize(n);
        expectVecNear(barycentric(lifted, a, b, c).lambda, bary.lambda, 2e-3f);
    }
    EXPECT_GE(checked, 150) << "most random triangles must be checked, not skipped";
}

TEST(Interpolation, DegenerateTriangleIsFlaggedNotNaN) {
    const Barycentric flat2d = barycentric(glm::vec2(1, 1), {0, 0}, {1, 1}, {2, 2});
    EXPECT_EQ(flat2d.status, BaryStatus::DegenerateTriangle);
    expectVecNear(flat2d.lambda, glm::vec3(kThird), 0.0f);
    const Barycentric point3d = barycentric(glm::vec3(1), glm::vec3(0), glm::vec3(0), glm::vec3(0));
    EXPECT_EQ(point3d.status, BaryStatus::DegenerateTriangle);
    EXPECT_FALSE(std::isnan(point3d.lambda.x));
    EXPECT_FALSE(inside(point3d));
    const Barycentric nanInput = barycentric(glm::vec2(0), {0, 0}, {NAN, 0}, {0, 1});
    EXPECT_EQ(nanInput.status, BaryStatus::DegenerateTriangle);
    EXPECT_STRNE(ms::ui::describe(BaryStatus::DegenerateTriangle), ms::ui::describe(BaryStatus::Ok));
}

TEST(Interpolation, PerspectiveCorrectHandComputed) {
    // Screen centroid, w = (1, 2, 4): λ/w = (1/3, 1/6, 1/12), Σ = 7/12 -> (4/7, 2/7, 1/7).
    const Barycentric p = perspectiveCorrect(glm::vec3(kThird), {1, 2, 4});
    ASSERT_TRUE(p.ok());
    expectVecNear(p.lambda, {4.0f / 7.0f, 2.0f / 7.0f, 1.0f / 7.0f}, 1e-6f);
    // Screen midpoint of an edge from w = 1 to w = 3: (1/2)/(1/2 + 1/6) = 3/4 of the near vertex.
    const Barycentric edge = perspectiveCorrect({0.5f, 0.5f, 0.0f}, {1, 3, 7});
    expectVecNear(edge.lambda, {0.75f, 0.25f, 0.0f}, 1e-6f);
    // The screen-linear value differs: interpolating colours red -> green.
    const glm::vec3 red(1, 0, 0), green(0, 1, 0), blue(0, 0, 1);
    expectVecNear(interpolate({0.5f, 0.5f, 0.0f}, red, green, blue), {0.5f, 0.5f, 0}, 1e-6f);
    expectVecNear(interpolate(edge.lambda, red, green, blue), {0.75f, 0.25f, 0}, 1e-6f);
    // Equal w (an orthographic view or a triangle facing the eye): nothing changes.
    const glm::vec3 any(0.2f, 0.3f, 0.5f);
    expectVecNear(perspectiveCorrect(any, glm::vec3(2.5f)).lambda, any, 1e-6f);
}

TEST(Interpolation, PerspectiveCorrectRecoversTheSurfacePointThroughGlmPerspective) {
    // A tilted triangle seen through glm::perspective. A surface point with known 3D
    // coordinates λ projects to a pixel whose screen λ differ; correction gives λ back.
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 100.0f);
    const glm::vec3 a(-1.0f, -0.5f, -1.5f), b(1.5f, -0.5f, -6.0f), c(0.0f, 1.0f, -3.0f);
    const glm::vec4 clipA = proj * glm::vec4(a, 1), clipB = proj * glm::vec4(b, 1), clipC = proj * glm::vec4(c, 1);
    const glm::vec2 ndcA = glm::vec2(clipA) / clipA.w, ndcB = glm::vec2(clipB) / clipB.w,
                    ndcC = glm::vec2(clipC) / clipC.w;
    for (const glm::vec3 lambda3d : {glm::vec3(0.2f, 0.5f, 0.3f), glm::vec3(kThird), glm::vec3(0.7f, 0.1f, 0.2f)}) {
        const glm::vec4 clipP = proj * glm::vec4(interpolate(lambda3d, a, b, c), 1);
        const glm::vec2 ndcP = glm::vec2(clipP) / clipP.w;
        const Barycentric screen = barycentric(ndcP, ndcA, ndcB, ndcC);
        ASSERT_TRUE(screen.ok());
        EXPECT_GT(glm::length(screen.lambda - lambda3d), 0.02f) << "the tilt must make screen λ differ";
        const Barycentric corrected = perspectiveCorrect(screen.lambda, {clipA.w, clipB.w, clipC.w});
        ASSERT_TRUE(corrected.ok());
        expectVecNear(corrected.lambda, lambda3d, 1e-4f);
    }
}

TEST(Interpolation, PerspectiveCorrectFlagsVertexBehindEye) {
    for (const glm::vec3 w : {glm::vec3(1, 0, 2), glm::vec3(1, -2, 2), glm::vec3(NAN, 1, 1)}) {
        const Barycentric p = perspectiveCorrect({0.2f, 0.3f, 0.5f}, w);
        EXPECT_EQ(p.status, BaryStatus::VertexBehindEye);
        expectVecNear(p.lambda, {0.2f, 0.3f, 0.5f}, 0.0f);
    }
}

TEST(Interpolation, FlatMeanIsTheAverageOfTheThreeColours) {
    const glm::vec3 c1(1.0f, 0.0f, 0.2f), c2(0.0f, 1.0f, 0.4f), c3(0.5f, 0.5f, 0.9f);
    const glm::vec3 mean = flatMean(c1, c2, c3);
    expectVecNear(mean, {(1.0f + 0.0f + 0.5f) / 3.0f, (0.0f + 1.0f + 0.5f) / 3.0f, (0.2f + 0.4f + 0.9f) / 3.0f},
                  1e-6f);
    // Flat mode gives the same colour at every point of the triangle.
    const Triangle tri{
        {{{0, 0, 0}, {0, 0, 1}, c1}, {{1, 0, 0}, {0.6f, 0, 0.8f}, c2}, {{0, 1, 0}, {0, 0.6f, 0.8f}, c3}}};
    const glm::vec3 atCentroid = shadePoint(ShadingMode::FlatMean, tri, glm::vec3(kThird), testShade);
    for (const glm::vec3 lambda : {glm::vec3(1, 0, 0), glm::vec3(0.1f, 0.1f, 0.8f), glm::vec3(0.5f, 0.5f, 0)})
        expectVecNear(shadePoint(ShadingMode::FlatMean, tri, lambda, testShade), atCentroid, 1e-6f);
    // (C1 + C2 + C3) / 3 of the three lit vertices, added up here rather than by flatMean
    const glm::vec3 lit1 = testShade(tri[0].position, tri[0].normal, tri[0].color),
                    lit2 = testShade(tri[1].position, tri[1].normal, tri[1].color),
                    lit3 = testShade(tri[2].position, tri[2].normal, tri[2].color);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(atCentroid[k], (lit1[k] + lit2[k] + lit3[k]) / 3.0f, 1e-6f);
}

TEST(Interpolation, GouraudAtBarycentreIsTheMeanAndElsewhereTheWeightedSum) {
    const Triangle tri{{{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}},
                        {{2, 0, 0}, {0.6f, 0, 0.8f}, {0, 1, 0}},
                        {{0, 2, 1}, {0, 0.8f, 0.6f}, {0, 0, 1}}}};
    glm::vec3 lit[3];
    for (int i = 0; i < 3; ++i) lit[i] = testShade(tri[i].position, tri[i].normal, tri[i].color);
    expectVecNear(shadePoint(ShadingMode::Gouraud, tri, glm::vec3(kThird), testShade),
                  (lit[0] + lit[1] + lit[2]) / 3.0f, 1e-6f);
    expectVecNear(shadePoint(ShadingMode::Gouraud, tri, glm::vec3(kThird), testShade),
                  shadePoint(ShadingMode::FlatMean, tri, glm::vec3(kThird), testShade), 1e-6f);
    const glm::vec3 lambda(0.6f, 0.3f, 0.1f);
    expectVecNear(shadePoint(ShadingMode::Gouraud, tri, lambda, testShade),
                  0.6f * lit[0] + 0.3f * lit[1] + 0.1f * lit[2], 1e-6f);
    // At a vertex Gouraud and Phong agree: both are the lighting at that vertex.
    for (int i = 0; i < 3; ++i) {
        glm::vec3 corner(0.0f);
        corner[i] = 1.0f;
        expectVecNear(shadePoint(ShadingMode::Gouraud, tri, corner, testShade), lit[i], 1e-6f);
        expectVecNear(shadePoint(ShadingMode::Phong, tri, corner, testShade), lit[i], 1e-6f);
    }
}

TEST(Interpolation, PhongLightsTheInterpolatedNormalGouraudMissesTheHighlight) {
    // A highlight lobe centred on +z; the three vertex normals all lean 40° away from it,
    // the centroid's interpolated normal is exactly +z. ("Mauvaise restitution des reflets".)
    const float tilt = glm::radians(40.0f);
    const glm::vec3 n1(std::sin(tilt), 0, std::cos(tilt));
    const glm::vec3 n2(-0.5f * std::sin(tilt), std::sqrt(0.75f) * std::sin(tilt), std::cos(tilt));
    const glm::vec3 n3(-0.5f * std::sin(tilt), -std::sqrt(0.75f) * std::sin(tilt), std::cos(tilt));
    const Triangle tri{{{{1, 0, 0}, n1, glm::vec3(1)}, {{-0.5f, 0.87f, 0}, n2, glm::vec3(1)},
                        {{-0.5f, -0.87f, 0}, n3, glm::vec3(1)}}};
    const VertexShade lobe = [](const glm::vec3&, const glm::vec3& n, const glm::vec3& color) {
        return color * std::pow(std::max(n.z, 0.0f), 50.0f);
    };
    const glm::vec3 phong = shadePoint(ShadingMode::Phong, tri, glm::vec3(kThird), lobe);
    const glm::vec3 gouraud = shadePoint(ShadingMode::Gouraud, tri, glm::vec3(kThird), lobe);
    EXPECT_NEAR(phong.x, 1.0f, 1e-5f);
    EXPECT_NEAR(gouraud.x, std::pow(std::cos(tilt), 50.0f), 1e-5f);
    EXPECT_GT(phong.x - gouraud.x, 0.9f);
}

TEST(Interpolation, InterpolatedNormalIsUnitAndFlagsCancellation) {
    const InterpolatedNormal n =
        interpolateNormal({0.2f, 0.3f, 0.5f}, glm::normalize(glm::vec3(1, 0, 1)), {0, 1, 0}, {0, 0, 1}, {0, 0, 1});
    EXPECT_FALSE(n.degenerate);
    EXPECT_NEAR(glm::length(n.normal), 1.0f, 1e-6f);
    const glm::vec3 expected = glm::normalize(0.2f * glm::normalize(glm::vec3(1, 0, 1)) +
                                              0.3f * glm::vec3(0, 1, 0) + 0.5f * glm::vec3(0, 0, 1));
    expectVecNear(n.normal, expected, 1e-6f);
    const InterpolatedNormal cancelled =
        interpolateNormal({0.5f, 0.5f, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0});
    EXPECT_TRUE(cancelled.degenerate);
    expectVecNear(cancelled.normal, {0, 1, 0}, 0.0f);
}

TEST(Interpolation, FaceNormalMatchesGlmTriangleNormal) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f);
    int checked = 0;
    for (int i = 0; i < 100; ++i) {
        const glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
        if (glm::length(glm::cross(b - a, c - a)) < 0.5f) continue;  // nearly degenerate: covered below
        ++checked;
        const FaceNormal face = faceNormal(a, b, c);
        EXPECT_FALSE(face.degenerate);
        expectVecNear(face.normal, glm::triangleNormal(a, b, c), 1e-5f);
    }
    EXPECT_GE(checked, 80) << "most random triangles must be checked, not skipped";
    const FaceNormal degenerate = faceNormal({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
    EXPECT_TRUE(degenerate.degenerate);
    EXPECT_FALSE(std::isnan(degenerate.normal.x));
}

TEST(Interpolation, ProvokingVertexAndFaceNormalModes) {
    const glm::vec3 c1(1, 0, 0), c2(0, 1, 0), c3(0, 0, 1);
    expectVecNear(provokingVertex(c1, c2, c3), c3, 0.0f);
    // Face-normal mode: every point of a planar triangle gets the same normal, whatever the
    // vertex normals say; Phong with the same vertex normals varies across the triangle.
    const Triangle tri{{{{0, 0, 0}, {1, 0, 0}, glm::vec3(1)}, {{1, 0, 0}, {0, 1, 0}, glm::vec3(1)},
                        {{0, 1, 0}, {0, 0, 1}, glm::vec3(1)}}};
    const VertexShade showNormal = [](const glm::vec3&, const glm::vec3& n, const glm::vec3&) { return n; };
    for (const glm::vec3 lambda : {glm::vec3(1, 0, 0), glm::vec3(kThird), glm::vec3(0.1f, 0.2f, 0.7f)})
        expectVecNear(shadePoint(ShadingMode::FlatFaceNormal, tri, lambda, showNormal), {0, 0, 1}, 1e-6f);
    expectVecNear(shadePoint(ShadingMode::FlatProvoking, tri, glm::vec3(kThird), showNormal), {0, 0, 1}, 1e-6f);
    expectVecNear(shadePoint(ShadingMode::Phong, tri, {1, 0, 0}, showNormal), {1, 0, 0}, 1e-6f);
    EXPECT_STREQ(ms::ui::shadingModeName(ShadingMode::Gouraud), "Gouraud");
}

TEST(Interpolation, CoarseSphereHighlightMidTriangleWithTheCourseModel) {
    // One triangle of a sphere cut in 6 slices and 6 stacks (60° by 30°), normals = positions.
    // The light is placed so that the mirror direction r meets v exactly at the triangle's
    // centroid: d is v mirrored about the centroid normal (reflection is its own inverse).
    auto onSphere = [](float latDeg, float lonDeg) {
        const float lat = glm::radians(latDeg), lon = glm::radians(lonDeg);
        return glm::vec3(std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon));
    };
    const glm::vec3 p1 = onSphere(0, -30), p2 = onSphere(0, 30), p3 = onSphere(30, 0);
    const Triangle tri{{{p1, p1, glm::vec3(1)}, {p2, p2, glm::vec3(1)}, {p3, p3, glm::vec3(1)}}};
    const glm::vec3 eye(0.0f, 0.0f, 6.0f);
    const glm::vec3 centroid = interpolate(glm::vec3(kThird), p1, p2, p3);
    const glm::vec3 centroidNormal = glm::normalize(p1 + p2 + p3);
    Light light;
    light.type = LightType::Directional;
    light.direction = -reflectDirOf(centroidNormal, viewDirTowards(eye, centroid));
    Material material;  // dim enough that C_f stays below the final clamp at the highlight
    material.ambient = glm::vec3(0.1f);
    material.diffuse = glm::vec3(0.4f);
    material.specular = glm::vec3(0.5f);
    material.shininess = 64.0f;
    const Light lights[] = {light};
    const VertexShade courseModel = [&](const glm::vec3& pos, const glm::vec3& n, const glm::vec3& color) {
        Material m = material;
        m.diffuse *= color;
        return shade(m, lights, {pos, n, viewDirTowards(eye, pos)}).color;
    };
    const glm::vec3 phong = shadePoint(ShadingMode::Phong, tri, glm::vec3(kThird), courseModel);
    const LightingResult atCentroid =
        shade(material, lights, {centroid, centroidNormal, viewDirTowards(eye, centroid)});
    EXPECT_NEAR(atCentroid.perLight[0].specularFactor, 1.0f, 1e-4f);  // (v • r)^α = 1: the peak is here
    EXPECT_FALSE(atCentroid.saturated.x);
    expectVecNear(phong, atCentroid.color, 1e-5f);
    // Gouraud can be no brighter anywhere on the triangle than its brightest vertex.
    float gouraudPeak = 0.0f;
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; i + j <= 20; ++j) {
            const glm::vec3 lambda(i / 20.0f, j / 20.0f, 1.0f - (i + j) / 20.0f);
            gouraudPeak = std::max(gouraudPeak, shadePoint(ShadingMode::Gouraud, tri, lambda, courseModel).x);
        }
    float brightestVertex = 0.0f;
    for (const ShadedVertex& v : tri)
        brightestVertex = std::max(brightestVertex, courseModel(v.position, v.normal, v.color).x);
    EXPECT_NEAR(gouraudPeak, brightestVertex, 1e-5f);
    EXPECT_GT(phong.x - gouraudPeak, 0.3f) << "Phong " << phong.x << " vs Gouraud peak " << gouraudPeak;
}
