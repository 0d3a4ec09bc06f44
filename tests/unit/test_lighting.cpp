// Chapter 3.2: the illumination model against closed-form values, GLM's reflect and an Eigen
// Householder reflection.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <random>
#include <string>
#include <vector>

#include "gl/lighting_uniforms.hpp"
#include "math/lighting.hpp"

using namespace ms::math;

namespace {

constexpr float kTol = 1e-5f;

void expectVecNear(const glm::vec3& got, const glm::vec3& expected, float tol = kTol) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], tol) << "channel " << i;
}

// A unit vector in the xz plane at angleDeg from +z (the normal of the test surface).
glm::vec3 atAngleFromZ(float angleDeg) {
    const float a = glm::radians(angleDeg);
    return {std::sin(a), 0.0f, std::cos(a)};
}

// A directional light whose d (towards the light) is lightDir.
Light directionalTowards(const glm::vec3& lightDir) {
    Light l;
    l.type = LightType::Directional;
    l.direction = -lightDir;
    return l;
}

// Distinct values per channel, so that a channel mix-up shows.
Material testMaterial() {
    Material m;
    m.ambient = {0.1f, 0.2f, 0.3f};
    m.diffuse = {0.8f, 0.5f, 0.25f};
    m.specular = {0.9f, 0.6f, 0.3f};
    m.emitted = {0.05f, 0.1f, 0.15f};
    m.shininess = 16.0f;
    return m;
}

Light testLight(const glm::vec3& lightDir) {
    Light l = directionalTowards(lightDir);
    l.ambient = {0.5f, 0.4f, 0.3f};
    l.diffuse = {1.0f, 0.9f, 0.8f};
    l.specular = {0.7f, 0.8f, 1.0f};
    return l;
}

const glm::vec3 kNormal(0.0f, 0.0f, 1.0f);

// One directional light in the xz plane, by hand: d at dDeg from n = +z, v at vDeg, so
// n • d = cos(dDeg), r = (−sin dDeg, 0, cos dDeg) and v • r = cos(dDeg + vDeg). The expected
// value of a sum is built from these closed forms, never from shadeLight's own outputs.
glm::vec3 closedForm(const Material& m, const Light& l, float dDeg, float vDeg) {
    const float nDotD = std::cos(glm::radians(dDeg));
    const float vDotR = std::cos(glm::radians(dDeg + vDeg));
    const glm::vec3 ambient = m.ambient * l.ambient;                           // C_a · I_a
    const glm::vec3 diffuse = m.diffuse * l.diffuse * std::max(nDotD, 0.0f);  // C_d · I_d · (n • d)
    const glm::vec3 specular =
        nDotD > 0.0f ? m.specular * l.specular * std::pow(std::max(vDotR, 0.0f), m.shininess) : glm::vec3(0.0f);
    return ambient + diffuse + specular;
}

}  // namespace

TEST(Lighting, EachTermMatchesTheSlideClosedForm) {
    // n = +z, d at 60° from n (n • d = 1/2), v at 60° on the other side: v = r exactly.
    const Material m = testMaterial();
    const glm::vec3 d = atAngleFromZ(60.0f);
    const glm::vec3 v = atAngleFromZ(-60.0f);
    const Light l = testLight(d);
    const LightTerms t = shadeLight(m, l, {glm::vec3(0.0f), kNormal, v});
    EXPECT_EQ(t.flag, LightFlag::Ok);
    EXPECT_NEAR(t.nDotD, 0.5f, kTol);
    // C_af = C_a · I_a
    expectVecNear(t.ambient, {0.1f * 0.5f, 0.2f * 0.4f, 0.3f * 0.3f});
    // C_df = C_d · I_d · (n • d)
    expectVecNear(t.diffuse, {0.8f * 1.0f * 0.5f, 0.5f * 0.9f * 0.5f, 0.25f * 0.8f * 0.5f});
    // C_sf = C_s · I_s · (v • r)^α with v = r: (v • r)^α = 1
    EXPECT_NEAR(t.vDotR, 1.0f, kTol);
    expectVecNear(t.specular, {0.9f * 0.7f, 0.6f * 0.8f, 0.3f * 1.0f});
}

TEST(Lighting, SpecularFollowsCosinePowerOfTheAngleToR) {
    // v at angle φ from r gives (v • r)^α = cos(φ)^α.
    Material m = testMaterial();
    const glm::vec3 d = atAngleFromZ(30.0f);  // r is at −30°
    for (float alpha : {1.0f, 2.5f, 16.0f, 100.0f}) {
        m.shininess = alpha;
        for (float phiDeg : {0.0f, 10.0f, 25.0f, 60.0f}) {
            const glm::vec3 v = atAngleFromZ(-30.0f + phiDeg);
            const LightTerms t = shadeLight(m, testLight(d), {glm::vec3(0.0f), kNormal, v});
            const float expected = std::pow(std::cos(glm::radians(phiDeg)), alpha);
            EXPECT_NEAR(t.specularFactor, expected, 1e-5f) << "alpha " << alpha << " phi " << phiDeg;
            EXPECT_NEAR(t.specular.z, 0.3f * 1.0f * expected, 1e-5f);
        }
    }
}

TEST(Lighting, FinalIsTheSumPerChannel) {
    const Material m = testMaterial();
    const Light l = testLight(atAngleFromZ(40.0f));
    const SurfacePoint p{glm::vec3(0.0f), kNormal, atAngleFromZ(-20.0f)};
    LightingOptions o;
    o.emitted = true;
    o.clampFinal = false;
    const Light lights[] = {l};
    const LightingResult r = shade(m, lights, p, o);
    // C_f = C_af + C_df + C_sf (+ C_e), each term by its closed form
    expectVecNear(r.unclamped, m.emitted + closedForm(m, l, 40.0f, -20.0f));
    expectVecNear(r.color, r.unclamped);
}

// "Éclairage ambiant" C_af = C_a · I_a: per channel, and the same whatever n and d (so the light
// behind the surface, where the diffuse term is 0, still leaves it).
TEST(Lighting, AmbientTermIsThePerChannelProductWithNoDirection) {
    const glm::vec3 ca(0.2f, 0.5f, 0.8f), ia(1.0f, 0.5f, 0.25f);
    const glm::vec3 c = ambientTerm(ca, ia);
    EXPECT_FLOAT_EQ(c.r, 0.2f);
    EXPECT_FLOAT_EQ(c.g, 0.25f);
    EXPECT_FLOAT_EQ(c.b, 0.2f);
    Material m;
    m.ambient = ca;
    Light l;
    l.ambient = ia;
    l.position = {0, 0, -5};  // behind the surface of normal +k
    SurfacePoint p;
    const LightTerms t = shadeLight(m, l, p);
    EXPECT_LE(t.nDotD, 0.0f);
    EXPECT_FLOAT_EQ(t.ambient.r, 0.2f);
    EXPECT_FLOAT_EQ(t.ambient.g, 0.25f);
    EXPECT_FLOAT_EQ(t.ambient.b, 0.2f);
}

TEST(Lighting, ReflectDirIsTheMirrorOfDAboutN) {
    std::mt19937 rng(5);
    std::normal_distribution<float> g;
    for (int k = 0; k < 500; ++k) {
        const glm::vec3 n = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
        const glm::vec3 d = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
        const glm::vec3 r = reflectDirOf(n, d);
        // GLM's reflect(I, N) = I − 2 (N • I) N reflects an incident ray; r is its negation.
        expectVecNear(r, -glm::reflect(d, n), 1e-5f);
        // Eigen: the mirror about the line of n is 2 n nᵀ − I.
        const Eigen::Vector3f ne(n.x, n.y, n.z), de(d.x, d.y, d.z);
        const Eigen::Vector3f re = (2.0f * ne * ne.transpose() - Eigen::Matrix3f::Identity()) * de;
        expectVecNear(r, {re.x(), re.y(), re.z()}, 1e-5f);
        // Geometry: unit, same angle to n as d, and d + r lies along n.
        EXPECT_NEAR(glm::length(r), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(r, n), glm::dot(d, n), 1e-5f);
        EXPECT_NEAR(glm::length(glm::cross(d + r, n)), 0.0f, 1e-5f);
    }
}

TEST(Lighting, BlinnAndPhongDifferAtLight45ViewerOnNormal) {
    // The reference case: light at 45°, viewer along n, α = 16.
    Material m = testMaterial();
    m.specular = glm::vec3(1.0f);
    m.shininess = 16.0f;
    Light l = directionalTowards(atAngleFromZ(45.0f));
    const SurfacePoint p{glm::vec3(0.0f), kNormal, kNormal};
    LightingOptions phong, blinn;
    blinn.specularModel = SpecularModel::BlinnPhong;
    const LightTerms tp = shadeLight(m, l, p, phong);
    const LightTerms tb = shadeLight(m, l, p, blinn);
    // Phong: r is at 45° on the other side, v • r = cos 45°, (cos 45°)^16 = 2^-8.
    EXPECT_NEAR(tp.specularFactor, std::pow(std::cos(glm::quarter_pi<float>()), 16.0f), 1e-6f);
    EXPECT_NEAR(tp.specularFactor, 1.0f / 256.0f, 1e-6f);
    // Blinn-Phong: h halves the angle, n • h = cos 22.5°.
    expectVecNear(tb.halfDir, atAngleFromZ(22.5f));
    EXPECT_NEAR(tb.specularFactor, std::pow(std::cos(glm::radians(22.5f)), 16.0f), 1e-6f);
    // far more than the render tests' 3/255 tolerance
    EXPECT_GT(tb.specular.x - tp.specular.x, 0.25f);
    // Both models agree when the viewer sits on r and r = n (light on the normal).
    l = directionalTowards(kNormal);
    EXPECT_NEAR(shadeLight(m, l, p, phong).specularFactor, 1.0f, kTol);
    EXPECT_NEAR(shadeLight(m, l, p, blinn).specularFactor, 1.0f, kTol);
}

TEST(Lighting, NDotDClampRemovesNegativeLight) {
    // The light 120° from n: n • d = −1/2.
    const Material m = testMaterial();
    const Light l = testLight(atAngleFromZ(120.0f));
    const SurfacePoint p{glm::vec3(0.0f), kNormal, kNormal};
    LightingOptions o;
    o.ambient = false;
    o.specular = false;
    LightTerms t = shadeLight(m, l, p, o);
    EXPECT_NEAR(t.nDotD, -0.5f, kTol);
    EXPECT_EQ(t.nDotDUsed, 0.0f);
    expectVecNear(t.diffuse, glm::vec3(0.0f));

    o.clampNDotD = false;
    t = shadeLight(m, l, p, o);
    EXPECT_NEAR(t.nDotDUsed, -0.5f, kTol);
    expectVecNear(t.diffuse, -0.5f * m.diffuse * l.diffuse);
    // The sum goes below zero: flagged, and the final clamp brings it to 0.
    const Light lights[] = {l};
    LightingResult r = shade(m, lights, p, o);
    EXPECT_TRUE(glm::all(r.negative));
    expectVecNear(r.color, glm::vec3(0.0f));
    o.clampFinal = false;
    r = shade(m, lights, p, o);
    expectVecNear(r.color, -0.5f * m.diffuse * l.diffuse);
}

TEST(Lighting, SpecularBehindGuard) {
    // Light behind the surface (n • d = −0.8) and a grazing viewer who sees v • r > 0.
    Material m = testMaterial();
    m.shininess = 1.0f;
    const glm::vec3 d(0.6f, 0.0f, -0.8f);
    const glm::vec3 v = glm::normalize(glm::vec3(-0.9f, 0.0f, 0.3f));
    const Light l = testLight(d);
    const SurfacePoint p{glm::vec3(0.0f), kNormal, v};
    LightingOptions o;
    LightTerms t = shadeLight(m, l, p, o);
    const float vDotR = glm::dot(v, glm::vec3(-0.6f, 0.0f, -0.8f));  // r = 2(n•d)n − d by hand
    ASSERT_GT(vDotR, 0.1f);
    EXPECT_NEAR(t.vDotR, vDotR, kTol);
    EXPECT_TRUE(t.specularGuarded);
    expectVecNear(t.specular, glm::vec3(0.0f));

    o.specularBehindGuard = false;
    t = shadeLight(m, l, p, o);
    EXPECT_FALSE(t.specularGuarded);
    expectVecNear(t.specular, m.specular * l.specular * vDotR);  // the highlight "where none should be"
}

TEST(Lighting, FinalClampFlagsSaturation) {
    Material m;
    m.ambient = glm::vec3(0.5f);
    m.diffuse = glm::vec3(0.9f);
    m.specular = glm::vec3(0.0f);
    const Light l = directionalTowards(kNormal);  // all white, n • d = 1
    const Light lights[] = {l, l};                // two of them: 2 · (0.5 + 0.9) = 2.8
    const SurfacePoint p{glm::vec3(0.0f), kNormal, kNormal};
    LightingOptions o;
    LightingResult r = shade(m, lights, p, o);
    EXPECT_TRUE(glm::all(r.saturated));
    expectVecNear(r.unclamped, glm::vec3(2.8f));
    expectVecNear(r.color, glm::vec3(1.0f));
    o.clampFinal = false;
    r = shade(m, lights, p, o);
    expectVecNear(r.color, glm::vec3(2.8f));
}

TEST(Lighting, TogglesAndEmittedTerm) {
    const Material m = testMaterial();
    const Light lights[] = {testLight(atAngleFromZ(30.0f))};
    const SurfacePoint p{glm::vec3(0.0f), kNormal, atAngleFromZ(-25.0f)};
    const LightTerms t = shadeLight(m, lights[0], p);
    // Default: emitted off.
    LightingResult r = shade(m, lights, p);
    expectVecNear(r.emitted, glm::vec3(0.0f));
    expectVecNear(r.unclamped, t.ambient + t.diffuse + t.specular);
    // Each term alone.
    LightingOptions only;
    only.ambient = only.diffuse = only.specular = only.emitted = false;
    LightingOptions o = only;
    o.ambient = true;
    expectVecNear(shade(m, lights, p, o).color, t.ambient);
    o = only;
    o.diffuse = true;
    expectVecNear(shade(m, lights, p, o).color, t.diffuse);
    o = only;
    o.specular = true;
    expectVecNear(shade(m, lights, p, o).color, t.specular);
    o = only;
    o.emitted = true;
    expectVecNear(shade(m, lights, p, o).color, m.emitted);
    expectVecNear(shade(m, lights, p, only).color, glm::vec3(0.0f));
}

TEST(Lighting, LightDirPerLightType) {
    const glm::vec3 pos(1.0f, 2.0f, 0.0f);
    Light point;
    point.type = LightType::Point;
    point.position = {1.0f, 2.0f, 4.0f};
    expectVecNear(lightDirAt(point, pos), {0.0f, 0.0f, 1.0f});
    point.position = {4.0f, 6.0f, 0.0f};  // 3-4-5
    expectVecNear(lightDirAt(point, pos), {0.6f, 0.8f, 0.0f});
    Light dir;
    dir.type = LightType::Directional;
    dir.direction = {0.0f, -3.0f, -4.0f};  // travels down: d points back up
    expectVecNear(lightDirAt(dir, pos), {0.0f, 0.6f, 0.8f});
    // A directional light is the same everywhere; a point light is not.
    expectVecNear(lightDirAt(dir, {9.0f, -9.0f, 9.0f}), {0.0f, 0.6f, 0.8f});
}

TEST(Lighting, SpotInsideOutsideAndAtTheEdge) {
    // Spot at (0, 0, 5) pointing down −z onto the plane z = 0, cutoff 30°, exponent 4.
    Material m;
    m.diffuse = glm::vec3(1.0f);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0f, 0.0f, 5.0f};
    spot.direction = {0.0f, 0.0f, -1.0f};
    spot.spotCutoffDeg = 30.0f;
    spot.spotExponent = 4.0f;
    LightingOptions o;
    o.ambient = o.specular = false;
    const Light lights[] = {spot};
    auto at = [&](float thetaDeg) {  // the plane point seen from the spot at θ off the axis
        return SurfacePoint{{5.0f * std::tan(glm::radians(thetaDeg)), 0.0f, 0.0f}, kNormal, kNormal};
    };
    // Inside, on the axis: factor 1, n • d = 1.
    LightTerms t = shadeLight(m, spot, at(0.0f), o);
    EXPECT_EQ(t.flag, LightFlag::Ok);
    EXPECT_NEAR(t.spotFactor, 1.0f, kTol);
    EXPECT_NEAR(shade(m, lights, at(0.0f), o).color.x, 1.0f, kTol);
    // Inside at 20°: factor cos^4(20°), n • d = cos 20°.
    const float c20 = std::cos(glm::radians(20.0f));
    t = shadeLight(m, spot, at(20.0f), o);
    EXPECT_NEAR(t.spotCosAngle, c20, 1e-5f);
    EXPECT_NEAR(t.spotFactor, std::pow(c20, 4.0f), 1e-5f);
    EXPECT_NEAR(t.diffuse.x, c20 * std::pow(c20, 4.0f), 1e-5f);
    // Just inside the edge: still cos^4(θ) ≈ cos^4(cutoff) = 0.5625, the hard edge of a
    // fixed-function spot. On the edge (within rounding) the factor is cos^4(cutoff).
    const float c30 = std::cos(glm::radians(30.0f));
    t = shadeLight(m, spot, at(29.9f), o);
    EXPECT_NEAR(t.spotFactor, std::pow(std::cos(glm::radians(29.9f)), 4.0f), 1e-5f);
    EXPECT_GT(t.spotFactor, 0.56f);
    Light onEdge = spot;  // aim the axis so that the point (0, 0, 0) lies on the cutoff
    onEdge.direction = {std::sin(glm::radians(30.0f)), 0.0f, -c30};
    onEdge.spotCutoffDeg = 30.0f + 1e-4f;
    EXPECT_NEAR(shadeLight(m, onEdge, at(0.0f), o).spotFactor, std::pow(c30, 4.0f), 1e-4f);
    // Just outside, and far outside: dark, and flagged.
    for (float theta : {30.1f, 45.0f, 80.0f}) {
        t = shadeLight(m, spot, at(theta), o);
        EXPECT_EQ(t.flag, LightFlag::OutsideSpotCone) << theta;
        EXPECT_EQ(t.spotFactor, 0.0f);
        expectVecNear(shade(m, lights, at(theta), o).color, glm::vec3(0.0f));
    }
    // The ambient term is the slide's C_a · I_a, cone or not.
    o.ambient = true;
    expectVecNear(shadeLight(m, spot, at(45.0f), o).ambient, m.ambient * spot.ambient);
    // The cutoff's degrees become radians in one place.
    EXPECT_NEAR(spotCosCutoff(spot), c30, 1e-6f);
}

TEST(Lighting, SumOfLightsAndTooManyLights) {
    const Material m = testMaterial();
    std::vector<Light> lights;
    for (float a : {10.0f, 35.0f, -50.0f, 70.0f, 5.0f}) lights.push_back(testLight(atAngleFromZ(a)));
    const SurfacePoint p{glm::vec3(0.0f), kNormal, atAngleFromZ(-15.0f)};
    LightingOptions o;
    o.clampFinal = false;
    const LightingResult r = shade(m, std::span(lights).first(4), p, o);
    glm::vec3 sum(0.0f);
    const float angles[] = {10.0f, 35.0f, -50.0f, 70.0f};
    for (int i = 0; i < 4; ++i) sum += closedForm(m, lights[size_t(i)], angles[i], -15.0f);
    EXPECT_EQ(r.lightCount, 4);
    EXPECT_FALSE(r.tooManyLights);
    expectVecNear(r.unclamped, sum);
    const LightingResult five = shade(m, lights, p, o);
    EXPECT_TRUE(five.tooManyLights);
    EXPECT_EQ(five.lightCount, kMaxLights);
    expectVecNear(five.unclamped, sum);
    EXPECT_EQ(shade(m, {}, p, o).lightCount, 0);
}

TEST(Lighting, EmittedIsAddedOnceWhateverTheNumberOfLights) {
    const Material m = testMaterial();
    const SurfacePoint p{glm::vec3(0.0f), kNormal, atAngleFromZ(-15.0f)};
    LightingOptions o;
    o.ambient = o.diffuse = o.specular = false;
    o.emitted = true;
    for (int count = 1; count <= kMaxLights; ++count) {
        const std::vector<Light> lights(size_t(count), testLight(atAngleFromZ(20.0f)));
        expectVecNear(shade(m, lights, p, o).color, m.emitted);
    }
}

TEST(Lighting, HardCasesAreFlaggedNotNaN) {
    const Material m = testMaterial();
    // zero normal
    LightTerms t = shadeLight(m, testLight(kNormal), {glm::vec3(0.0f), glm::vec3(0.0f), kNormal});
    EXPECT_EQ(t.flag, LightFlag::DegenerateNormal);
    expectVecNear(t.diffuse + t.specular, glm::vec3(0.0f));
    // point light exactly at the surface point
    Light point;
    point.position = glm::vec3(1.0f);
    t = shadeLight(m, point, {glm::vec3(1.0f), kNormal, kNormal});
    EXPECT_EQ(t.flag, LightFlag::LightAtPoint);
    // directional and spot lights without a direction
    Light dir = directionalTowards(glm::vec3(0.0f));
    EXPECT_EQ(shadeLight(m, dir, {glm::vec3(0.0f), kNormal, kNormal}).flag,
              LightFlag::DegenerateDirection);
    Light spot;
    spot.type = LightType::Spot;
    spot.direction = glm::vec3(0.0f);
    EXPECT_EQ(shadeLight(m, spot, {glm::vec3(0.0f), kNormal, kNormal}).flag,
              LightFlag::DegenerateDirection);
    // light exactly opposite the viewer: d + v = 0, h falls back to n
    expectVecNear(halfDirOf(kNormal, -kNormal, kNormal), kNormal);
    // viewer at the point
    expectVecNear(viewDirTowards(glm::vec3(2.0f), glm::vec3(2.0f)), {0.0f, 0.0f, 1.0f});

    // Random inputs, fractional α and every option: never NaN or infinite.
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    std::uniform_real_distribution<float> alpha(0.0f, 200.0f);
    for (int k = 0; k < 2000; ++k) {
        Material mm = m;
        mm.shininess = alpha(rng);
        Light l;
        l.type = static_cast<LightType>(k % 3);
        l.position = {u(rng), u(rng), u(rng)};
        l.direction = {u(rng), u(rng), u(rng)};
        l.spotCutoffDeg = 45.0f * (u(rng) + 2.0f);  // also out of range
        l.spotExponent = 10.0f * u(rng);            // also negative
        LightingOptions o;
        o.clampNDotD = k & 1;
        o.specularBehindGuard = k & 2;
        o.specularModel = (k & 4) ? SpecularModel::BlinnPhong : SpecularModel::Phong;
        o.clampFinal = k & 8;
        o.emitted = true;
        const Light ls[] = {l};
        const SurfacePoint p{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
        const LightingResult r = shade(mm, ls, p, o);
        for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(r.color[c])) << "case " << k;
    }
}

// The shading demo's variant: the lights' intensities as GLSL constants, every light in the
// array (those past the count are zero), in the decimal point GLSL reads whatever the locale.
TEST(LightingDefines, IntensitiesAreGlslConstantsInLightOrder) {
    ms::math::Light a, b;
    a.ambient = {0.5f, 0.25f, 1.0f};
    a.diffuse = {1.0f, 1.0f, 1.0f};
    a.specular = {0.125f, 2.0f, 0.0f};
    b.ambient = {0.75f, 0.0f, 0.0f};
    const ms::math::Light lights[] = {a, b};
    const std::string d = ms::gl::lightIntensityDefines(lights);
    const std::string zeros = "vec3(0, 0, 0), vec3(0, 0, 0))";
    EXPECT_NE(d.find("#define LIGHT_AMBIENT vec3[kMaxLights](vec3(0.5, 0.25, 1), vec3(0.75, 0, 0), " + zeros + "\n"),
              std::string::npos) << d;
    EXPECT_NE(d.find("#define LIGHT_DIFFUSE vec3[kMaxLights](vec3(1, 1, 1), vec3(1, 1, 1), " + zeros + "\n"),
              std::string::npos)
        << d;
    EXPECT_NE(d.find("#define LIGHT_SPECULAR vec3[kMaxLights](vec3(0.125, 2, 0), vec3(1, 1, 1), " + zeros + "\n"),
              std::string::npos) << d;
}
