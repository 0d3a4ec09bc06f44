// Analytic render tests for the lighting demo (chapter 3.2): the GLSL model
// (shaders/common/lighting.glsl) against the C++ one (common/math/lighting), through rendered
// pixels of a flat quad with a known normal, and the `--probe` readout against the pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <span>
#include <string>

#include "app/camera.hpp"
#include "math/lighting.hpp"
#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;
namespace mm = ms::math;

namespace {

const std::string kDemo = std::string(MATHSYNTH_BIN_DIR) + "/lighting";
constexpr glm::ivec2 kSize{1280, 720};
const glm::vec3 kNormal{0.0f, 1.0f, 0.0f};  // the demo's plane: y = 0, normal +y, 3.2 wide

std::string n3(const glm::vec3& v) {
    return std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z);
}

// The scene a test sets up: everything passed on the command line, so nothing relies on defaults.
struct LitScene {
    mm::Material material;
    mm::Light light;
    mm::LightingOptions options;
    OrbitCamera camera;

    LitScene() {
        material.ambient = {0.3f, 0.2f, 0.1f};
        material.diffuse = {0.7f, 0.5f, 0.9f};
        material.specular = {0.9f, 0.8f, 0.6f};
        material.emitted = {0.1f, 0.3f, 0.2f};
        material.shininess = 16.0f;
        // the reference case: light at 45° from n, viewer along n, α = 16
        light.type = mm::LightType::Directional;
        light.direction = -glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
        light.ambient = {0.9f, 0.8f, 0.7f};
        light.diffuse = {1.0f, 0.9f, 0.8f};
        light.specular = {1.0f, 1.0f, 0.9f};
        camera.yawDeg = 0.0f;
        camera.pitchDeg = 89.0f;
        camera.distance = 4.0f;
        camera.target = glm::vec3(0.0f);
    }

    int lightCount = 1;  // each parameter is given once: a second light is asked for here, not by a second --set
    std::vector<std::string> args() const {
        const char* types[] = {"point", "directional", "spot"};
        auto b = [](bool v) { return std::string(v ? "true" : "false"); };
        std::vector<std::string> a = {"--no-ui",
                                      "--set", "object=plane",
                                      "--set", "show_light=false",
                                      "--set", "light_count=" + std::to_string(lightCount),
                                      "--set", "C_a=" + n3(material.ambient),
                                      "--set", "C_d=" + n3(material.diffuse),
                                      "--set", "C_s=" + n3(material.specular),
                                      "--set", "C_e=" + n3(material.emitted),
                                      "--set", "alpha=" + std::to_string(material.shininess),
                                      "--set", std::string("light1_type=") + types[int(light.type)],
                                      "--set", "light1_position=" + n3(light.position),
                                      "--set", "light1_direction=" + n3(light.direction),
                                      "--set", "light1_I_a=" + n3(light.ambient),
                                      "--set", "light1_I_d=" + n3(light.diffuse),
                                      "--set", "light1_I_s=" + n3(light.specular),
                                      "--set", "light1_cutoff=" + std::to_string(light.spotCutoffDeg),
                                      "--set", "light1_exponent=" + std::to_string(light.spotExponent),
                                      "--set", "ambient=" + b(options.ambient),
                                      "--set", "diffuse=" + b(options.diffuse),
                                      "--set", "specular=" + b(options.specular),
                                      "--set", "emitted=" + b(options.emitted),
                                      "--set", "clamp_n_dot_d=" + b(options.clampNDotD),
                                      "--set", "specular_guard=" + b(options.specularBehindGuard),
                                      "--set", std::string("specular_model=") +
                                          (options.specularModel == mm::SpecularModel::Phong ? "phong" : "blinn-phong"),
                                      "--set", "camera_yaw=" + std::to_string(camera.yawDeg),
                                      "--set", "camera_pitch=" + std::to_string(camera.pitchDeg),
                                      "--set", "camera_distance=" + std::to_string(camera.distance),
                                      "--set", "camera_target=" + n3(camera.target)};
        return a;
    }

    // The plane point under a pixel's centre: the eye ray through it meets y = 0.
    glm::vec3 pointAt(glm::ivec2 px) const {
        return pointAtNdc(
            {(float(px.x) + 0.5f) / float(kSize.x) * 2.0f - 1.0f, 1.0f - (float(px.y) + 0.5f) / float(kSize.y) * 2.0f});
    }
    glm::vec3 pointAtNdc(glm::vec2 ndc) const {
        const glm::mat4 inv = glm::inverse(camera.projection(float(kSize.x) / float(kSize.y)) * camera.view());
        const glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f), b = inv * glm::vec4(ndc, 1.0f, 1.0f);
        const glm::vec3 p0 = glm::vec3(a) / a.w, p1 = glm::vec3(b) / b.w;
        return p0 + (p0.y / (p0.y - p1.y)) * (p1 - p0);
    }

    // What the C++ model says that pixel shows.
    mm::LightingResult expectedAt(glm::ivec2 px) const {
        const glm::vec3 p = pointAt(px);
        const mm::Light lights[] = {light};
        return mm::shade(material, lights, {p, kNormal, mm::viewDirTowards(camera.eye(), p)}, options);
    }
};

LitScene only(bool ambient, bool diffuse, bool specular, bool emitted) {
    LitScene s;
    s.options.ambient = ambient;
    s.options.diffuse = diffuse;
    s.options.specular = specular;
    s.options.emitted = emitted;
    return s;
}

image::Image render(const std::string& name, const LitScene& s, std::vector<std::string> extra = {},
                    const std::string& backend = "egl") {
    std::vector<std::string> args = s.args();
    args.insert(args.end(), extra.begin(), extra.end());
    return test::renderDemo(kDemo, backend, args,
                            test::outputDir("render/lighting") + "/" + name + "." + backend + ".png", kSize);
}

// Pixels away from the quad's edges (it covers x, z in [-1.6, 1.6]; the view sees |z| < 1.66).
const glm::ivec2 kProbes[] = {{640, 360}, {520, 250}, {780, 470}, {700, 300}};

void expectPixelsMatch(const image::Image& img, const LitScene& s, std::span<const glm::ivec2> probes = kProbes) {
    for (const glm::ivec2 px : probes) {
        const glm::vec3 p = s.pointAt(px);
        ASSERT_LT(std::max(std::fabs(p.x), std::fabs(p.z)), 1.4f) << "probe off the quad";
        EXPECT_TRUE(test::pixelNear(img, px, s.expectedAt(px).color, 3, 2)) << "at P = " << n3(p);
    }
}

}  // namespace

TEST(LightingRender, AmbientOnly) {
    const LitScene s = only(true, false, false, false);
    expectPixelsMatch(render("ambient", s), s);
}

TEST(LightingRender, DiffuseOnly) {
    const LitScene s = only(false, true, false, false);
    // n • d = cos 45° everywhere under a directional light
    EXPECT_NEAR(s.expectedAt({640, 360}).perLight[0].nDotD, std::cos(glm::radians(45.0f)), 1e-5f);
    expectPixelsMatch(render("diffuse", s), s);
}

TEST(LightingRender, PhongSpecularOnly) {
    const LitScene s = only(false, false, true, false);
    expectPixelsMatch(render("phong", s), s);
}

TEST(LightingRender, PhongSpecularNearTheMirrorDirection) {
    // The viewer near r = 2 (n • d) n − d = (−cos 45°, sin 45°, 0): (v • r)^16 close to 1 at the centre.
    LitScene s = only(false, false, true, false);
    s.camera.yawDeg = -90.0f;
    s.camera.pitchDeg = 45.0f;
    const glm::ivec2 probes[] = {{640, 360}, {560, 300}, {720, 420}, {420, 360}};
    EXPECT_GT(s.expectedAt({640, 360}).perLight[0].specularFactor, 0.9f);
    expectPixelsMatch(render("phong-mirror", s), s, probes);
}

TEST(LightingRender, BlinnPhongSpecularOnlyDiffersFromPhong) {
    LitScene s = only(false, false, true, false);
    const mm::LightingResult phong = s.expectedAt({640, 360});
    s.options.specularModel = mm::SpecularModel::BlinnPhong;
    const mm::LightingResult blinn = s.expectedAt({640, 360});
    // (cos 22.5°)^16 ≈ 0.28 against (cos 45°)^16 ≈ 0.004: more than 60/255 apart, far above 3/255.
    EXPECT_GT(blinn.color.x - phong.color.x, 60.0f / 255.0f);
    expectPixelsMatch(render("blinn", s), s);
}

TEST(LightingRender, EmittedOnly) {
    const LitScene s = only(false, false, false, true);
    expectPixelsMatch(render("emitted", s), s);
}

TEST(LightingRender, SumOfAllTermsOnBothBackends) {
    const LitScene s = only(true, true, true, true);
    expectPixelsMatch(render("sum", s), s);
#if MATHSYNTH_HAVE_OSMESA
    expectPixelsMatch(render("sum", s, {}, "osmesa"), s);
#endif
}

TEST(LightingRender, SpotInsideOutsideAndEdge) {
    // Spot 2 above the quad pointing down, cutoff 30°, exponent 2: the cone meets y = 0 in a
    // circle of radius 2·tan 30° ≈ 1.155.
    LitScene s = only(false, true, false, false);
    s.light.type = mm::LightType::Spot;
    s.light.position = {0.0f, 2.0f, 0.0f};
    s.light.direction = {0.0f, -1.0f, 0.0f};
    s.light.spotCutoffDeg = 30.0f;
    s.light.spotExponent = 2.0f;
    const image::Image img = render("spot", s);
    const glm::mat4 viewProj = s.camera.projection(float(kSize.x) / float(kSize.y)) * s.camera.view();
    auto pixelAtAngle = [&](float thetaDeg) {  // the quad point seen from the spot at θ off the axis, along +x
        const glm::vec3 p(2.0f * std::tan(glm::radians(thetaDeg)), 0.0f, 0.0f);
        return glm::ivec2(test::projectToPixel(viewProj, p, {0, 0, kSize.x, kSize.y}, kSize));
    };
    // inside: on the axis, lit with factor 1
    const glm::ivec2 centre = pixelAtAngle(0.0f);
    EXPECT_NEAR(s.expectedAt(centre).perLight[0].spotFactor, 1.0f, 1e-3f);
    EXPECT_TRUE(test::pixelNear(img, centre, s.expectedAt(centre).color));
    // just inside the edge, θ = 28.5°: still (cos θ)^2 · cos θ, about 0.67 of C_d·I_d
    const glm::ivec2 edge = pixelAtAngle(28.5f);
    EXPECT_GT(s.expectedAt(edge).perLight[0].spotFactor, 0.7f);
    EXPECT_TRUE(test::pixelNear(img, edge, s.expectedAt(edge).color, 3, 1));
    // outside, θ = 31.5° and 33°: dark
    for (float theta : {31.5f, 33.0f}) {
        const glm::ivec2 px = pixelAtAngle(theta);
        EXPECT_EQ(s.expectedAt(px).perLight[0].flag, mm::LightFlag::OutsideSpotCone);
        EXPECT_TRUE(test::pixelNear(img, px, glm::vec3(0.0f), 3, 1)) << "θ = " << theta;
    }
}

// `--probe X,Y` prints the C++ terms and the rendered colour at that pixel; both match the image.
TEST(LightingRender, ProbeReadoutMatchesThePixel) {
    const LitScene s = only(true, true, true, false);
    for (const glm::ivec2 px : {glm::ivec2(640, 360), glm::ivec2(520, 250)}) {
        const std::string png = test::outputDir("render/lighting") + "/probe.png";
        std::vector<std::string> argv = {kDemo,
                                         "--backend", "egl",
                                         "--size", "1280x720",
                                         "--time", "0",
                                         "--screenshot", png,
                                         "--probe", std::to_string(px.x) + "," + std::to_string(px.y)};
        const auto a = s.args();
        argv.insert(argv.end(), a.begin(), a.end());
        const test::ProcessResult r = test::runProcess(argv);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        glm::vec3 rendered(-1.0f), cpp(-1.0f);
        const auto at = r.out.find("rendered pixel = ");
        ASSERT_NE(at, std::string::npos) << r.out;
        ASSERT_EQ(std::sscanf(r.out.c_str() + at, "rendered pixel = (%f, %f, %f)   (C++ above: (%f, %f, %f))",
                              &rendered.x, &rendered.y, &rendered.z, &cpp.x, &cpp.y, &cpp.z),
                  6)
            << r.out;
        // the readout's C++ value is the test's own computation (to the 2 decimals printed)
        const glm::vec3 expected = s.expectedAt(px).color;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(cpp[c], expected[c], 0.006f) << r.out;
        // the rendered colour it reports is the pixel in the screenshot, and agrees with C++
        const image::Image img = image::readPng(png);
        EXPECT_TRUE(test::pixelNear(img, px, rendered, 2, 0)) << r.out;
        EXPECT_TRUE(test::pixelNear(img, px, expected, 3, 0)) << r.out;
    }
}

// The four-panel view: each panel shows its term alone (ambient | diffuse | specular) and the
// final colour. Each panel's centre is the centre of the view, so the test computes what it
// must show from its own scene (the C++ model with only that term on), not from the readout.
TEST(LightingRender, FourPanelsEachShowTheirTerm) {
    LitScene s = only(true, true, true, false);
    s.light.type = mm::LightType::Point;
    s.light.position = {1.5f, 2.0f, 1.0f};
    s.camera.pitchDeg = 60.0f;
    const char* panels[] = {"panel ambient C_af", "panel diffuse C_df", "panel specular C_sf", "panel final C_f"};
    // the middle of each quarter of the 1280x720 frame (--no-ui: the scene is the whole frame)
    const glm::ivec2 centres[] = {{320, 180}, {960, 180}, {320, 540}, {960, 540}};
    // pixel (320, 180) of a 640x360 panel is at this NDC in every panel
    const glm::vec2 ndc((320.0f + 0.5f) / 640.0f * 2.0f - 1.0f, 1.0f - (180.0f + 0.5f) / 360.0f * 2.0f);
    const glm::vec3 p = s.pointAtNdc(ndc);
    const mm::Light lights[] = {s.light};
    const mm::SurfacePoint at{p, kNormal, mm::viewDirTowards(s.camera.eye(), p)};
    const image::Image img = render("four-panels", s, {"--set", "view=four-panels"});
    glm::vec3 want[4];
    for (int k = 0; k < 4; ++k) {
        mm::LightingOptions o = s.options;
        o.ambient = k == 0 || k == 3;
        o.diffuse = k == 1 || k == 3;
        o.specular = k == 2 || k == 3;
        want[k] = mm::shade(s.material, lights, at, o).color;
        EXPECT_TRUE(test::pixelNear(img, centres[k], want[k], 3, 1)) << panels[k];
    }
    // ambient alone is C_a · I_a, by hand; the final colour is the three terms added
    const glm::vec3 ambient = s.material.ambient * s.light.ambient;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(want[0][c], ambient[c], 1e-6f);
        EXPECT_NEAR(want[3][c], std::min(1.0f, want[0][c] + want[1][c] + want[2][c]), 1e-5f);
    }
    // and the probe names the panel it is in
    for (int k = 0; k < 4; ++k) {
        std::vector<std::string> argv = {kDemo, "--backend", "egl", "--size", "1280x720", "--time", "0", "--screenshot",
                                         test::outputDir("render/lighting") + "/four-panels-probe.png", "--probe",
                                         std::to_string(centres[k].x) + "," + std::to_string(centres[k].y)};
        const auto a = s.args();
        argv.insert(argv.end(), a.begin(), a.end());
        argv.insert(argv.end(), {"--set", "view=four-panels"});
        const test::ProcessResult r = test::runProcess(argv);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(r.out.find(panels[k]), std::string::npos) << r.out;
    }
}

// Below the surface (n • d < 0), by closed form: a directional light travelling up through
// the plane, d = (−s, −s, 0), s = √2/2, so n • d = −s and r = 2(n • d)n − d = (s, −s, 0).
// The clamp and the guard are what keep the dark side dark; with them off, the formula's own
// values show. Every expected value here is written out, not taken from ms::math::shade.
namespace {
LitScene belowTheSurface(bool clamp, bool guard) {
    LitScene s = only(true, true, true, false);
    s.light.direction = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));  // travels up: d = −direction
    s.material.ambient = glm::vec3(0.8f);
    s.light.ambient = glm::vec3(1.0f);
    s.material.diffuse = {0.5f, 0.3f, 0.2f};
    s.light.diffuse = glm::vec3(1.0f);
    s.material.specular = glm::vec3(0.9f);
    s.light.specular = glm::vec3(1.0f);
    s.material.shininess = 1.0f;
    s.camera.yawDeg = 90.0f;  // the eye towards +x, low: v • r > 0 on the dark side
    s.camera.pitchDeg = 20.0f;
    s.options.clampNDotD = clamp;
    s.options.specularBehindGuard = guard;
    return s;
}

glm::vec3 belowTheSurfaceColor(const LitScene& s, glm::ivec2 px) {
    const float h = std::sqrt(0.5f), nDotD = -h;
    const glm::vec3 p = s.pointAt(px);
    if (std::max(std::fabs(p.x), std::fabs(p.z)) > 1.4f)
        ADD_FAILURE() << "probe (" << px.x << "," << px.y << ") off the quad";
    const glm::vec3 v = glm::normalize(s.camera.eye() - p);
    const glm::vec3 r(h, -h, 0.0f);
    const glm::vec3 ambient = s.material.ambient * s.light.ambient;
    const glm::vec3 diffuse = s.material.diffuse * s.light.diffuse * (s.options.clampNDotD ? 0.0f : nDotD);
    const float vDotR = std::max(glm::dot(v, r), 0.0f);  // α = 1
    const glm::vec3 specular =
        s.options.specularBehindGuard ? glm::vec3(0.0f) : s.material.specular * s.light.specular * vDotR;
    const glm::vec3 sum = (s.options.ambient ? ambient : glm::vec3(0.0f)) +
                          (s.options.diffuse ? diffuse : glm::vec3(0.0f)) +
                          (s.options.specular ? specular : glm::vec3(0.0f));
    return glm::clamp(sum, 0.0f, 1.0f);
}

const glm::ivec2 kBelowProbes[] = {{640, 360}, {560, 330}, {720, 400}};
}  // namespace

TEST(LightingRender, BelowTheSurfaceClampOnAndOff) {
    for (bool clamp : {true, false}) {
        const LitScene s = belowTheSurface(clamp, true);
        ASSERT_NEAR(s.expectedAt({640, 360}).perLight[0].nDotD, -std::sqrt(0.5f), 1e-5f) << "the light must be below";
        const image::Image img = render(clamp ? "below-clamp" : "below-no-clamp", s);
        for (const glm::ivec2 px : kBelowProbes)
            EXPECT_TRUE(test::pixelNear(img, px, belowTheSurfaceColor(s, px), 3, 2)) << "clamp " << clamp;
    }
    // the two differ by C_d · I_d · s: the clamp is visible
    EXPECT_GT(glm::length(belowTheSurfaceColor(belowTheSurface(true, true), {640, 360}) -
                          belowTheSurfaceColor(belowTheSurface(false, true), {640, 360})), 0.3f);
}

TEST(LightingRender, BelowTheSurfaceSpecularGuardOnAndOff) {
    for (bool guard : {true, false}) {
        LitScene s = belowTheSurface(true, guard);
        s.options.ambient = s.options.diffuse = false;  // the specular term alone
        const image::Image img = render(guard ? "below-guard" : "below-no-guard", s);
        for (const glm::ivec2 px : kBelowProbes)
            EXPECT_TRUE(test::pixelNear(img, px, belowTheSurfaceColor(s, px), 3, 2)) << "guard " << guard;
    }
    LitScene off = belowTheSurface(true, false);
    off.options.ambient = off.options.diffuse = false;
    EXPECT_GT(belowTheSurfaceColor(off, {640, 360}).x, 0.25f) << "without the guard a highlight shows on the dark side";
}

// C_e is the object's own colour: added once, however many lights there are.
TEST(LightingRender, EmittedAddedOnceWithTwoLights) {
    LitScene s = only(true, false, false, true);
    s.lightCount = 2;
    const glm::vec3 ia2{0.2f, 0.3f, 0.1f};
    const image::Image img =
        render("emitted-two-lights", s,
               {"--set", "light2_type=directional", "--set", "light2_direction=0,-1,0", "--set",
                "light2_I_a=" + n3(ia2), "--set", "light2_I_d=0,0,0", "--set", "light2_I_s=0,0,0"});
    const glm::vec3 want = s.material.emitted + s.material.ambient * s.light.ambient + s.material.ambient * ia2;
    for (const glm::ivec2 px : kProbes) EXPECT_TRUE(test::pixelNear(img, px, want, 3, 2));
}
