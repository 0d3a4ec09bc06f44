// Analytic render tests for the shading demo (chapter 3.3): the GPU's interpolation
// (shaders/06_shading) against the C++ formulas of common/math/interpolation, through pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <regex>

#include "app/camera.hpp"
#include "math/interpolation.hpp"
#include "math/lighting.hpp"
#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;

namespace {

const std::string kDemo = std::string(MATHSYNTH_BIN_DIR) + "/shading";
constexpr glm::ivec2 kSize{1280, 720};

// The single-triangle view as the shading demo draws it (demos/06_shading/readouts.cpp:
// kTrianglePos, kTriangleColor; tilt about x), under the camera of its triangle presets.
const glm::vec3 kPos[3] = {{-1.5f, -1.2f, 0.0f}, {1.5f, -1.2f, 0.0f}, {0.0f, 1.5f, 0.0f}};
const glm::vec3 kColor[3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
constexpr float kTiltDeg = 60.0f;

glm::mat4 triangleMvp() {
    OrbitCamera c;
    c.yawDeg = 0.0f;
    c.pitchDeg = 0.0f;
    c.distance = 5.2f;
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), -glm::radians(kTiltDeg), glm::vec3(1, 0, 0));
    return c.projection(float(kSize.x) / float(kSize.y)) * c.view() * model;
}

// Where the triangle's vertices land (top-left origin pixels) and their clip-space w.
struct Projected {
    glm::vec2 screen[3];
    glm::vec3 w;
};
Projected project() {
    Projected p;
    const glm::mat4 mvp = triangleMvp();
    for (int i = 0; i < 3; ++i) {
        p.screen[i] = test::projectToPixel(mvp, kPos[i], {0, 0, kSize.x, kSize.y}, kSize);
        p.w[i] = (mvp * glm::vec4(kPos[i], 1.0f)).w;
    }
    return p;
}

// The pixel where the surface point of 3D barycentric coordinates `lambda` is seen.
glm::ivec2 pixelOf(const glm::vec3& lambda) {
    const glm::vec3 p = math::interpolate(lambda, kPos[0], kPos[1], kPos[2]);
    return glm::ivec2(test::projectToPixel(triangleMvp(), p, {0, 0, kSize.x, kSize.y}, kSize));
}

// Screen λ at the centre of `pixel`, by ratios of areas of the projected triangle.
math::Barycentric screenLambda(glm::ivec2 pixel) {
    const Projected p = project();
    return math::barycentric(glm::vec2(pixel) + 0.5f, p.screen[0], p.screen[1], p.screen[2]);
}

image::Image render(const std::string& name, std::vector<std::string> args, const std::string& backend = "egl") {
    // No panel, no λ iso-lines, the probe ring out of the way in a corner.
    for (const char* a : {"--no-ui", "--set", "lambda_lines=false", "--set", "probe_x=0", "--set", "probe_y=0"})
        args.push_back(a);
    return test::renderDemo(kDemo, backend, args, test::outputDir("render/shading") + "/" + name + ".png", kSize);
}

// The brightest green value in the image: the demo's material is red, so a white highlight stands out in G.
float peakGreen(const image::Image& img) {
    int peak = 0;
    for (size_t i = 1; i < img.rgba.size(); i += 4) peak = std::max(peak, int(img.rgba[i]));
    return float(peak) / 255.0f;
}

const glm::vec3 kInside[] = {glm::vec3(math::kThird), {0.6f, 0.3f, 0.1f}, {0.15f, 0.7f, 0.15f}, {0.2f, 0.2f, 0.6f}};

}  // namespace

// Flat shading as the course defines it: (C1 + C2 + C3) / 3 at every point inside.
TEST(ShadingRender, FlatIsTheMeanOfTheThreeColoursEverywhere) {
    const glm::vec3 mean = math::flatMean(kColor[0], kColor[1], kColor[2]);
    for (const char* backend : {"egl", "osmesa"}) {
        if (std::string(backend) == "osmesa" && !MATHSYNTH_HAVE_OSMESA) continue;
        const image::Image img = render(std::string("flat-") + backend, {"--preset", "triangle-flat"}, backend);
        for (const glm::vec3& lambda : kInside) EXPECT_TRUE(test::pixelNear(img, pixelOf(lambda), mean)) << backend;
    }
}

// Gouraud at the barycentre gives the mean; at λ it gives Σ λi·Ci with λ perspective-corrected.
TEST(ShadingRender, GouraudPerspectiveCorrect) {
    const image::Image img = render("gouraud-perspective", {"--preset", "triangle"});
    EXPECT_TRUE(
        test::pixelNear(img, pixelOf(glm::vec3(math::kThird)), math::flatMean(kColor[0], kColor[1], kColor[2])));
    for (const glm::vec3& lambda3d : kInside) {
        const glm::ivec2 px = pixelOf(lambda3d);
        const math::Barycentric screen = screenLambda(px);
        const math::Barycentric corrected = math::perspectiveCorrect(screen.lambda, project().w);
        ASSERT_TRUE(screen.ok() && corrected.ok());
        const glm::vec3 expected = math::interpolate(corrected.lambda, kColor[0], kColor[1], kColor[2]);
        EXPECT_TRUE(test::pixelNear(img, px, expected)) << "λ' = " << corrected.lambda.x << ", " << corrected.lambda.y
                                                        << ", " << corrected.lambda.z;
    }
}

// noperspective: Σ λi·Ci with the screen λ, which differ from the perspective-correct ones here.
TEST(ShadingRender, GouraudScreenLinear) {
    const image::Image img = render("gouraud-linear", {"--preset", "triangle-linear"});
    for (const glm::vec3& lambda3d : kInside) {
        const glm::ivec2 px = pixelOf(lambda3d);
        const math::Barycentric screen = screenLambda(px);
        ASSERT_TRUE(screen.ok());
        const glm::vec3 linear = math::interpolate(screen.lambda, kColor[0], kColor[1], kColor[2]);
        EXPECT_TRUE(test::pixelNear(img, px, linear));
        const glm::vec3 correct = math::interpolate(math::perspectiveCorrect(screen.lambda, project().w).lambda,
                                                    kColor[0], kColor[1], kColor[2]);
        const glm::vec3 gap = glm::abs(correct - linear);
        // Over three times the probe's tolerance: the pixel check above tells the two apart.
        EXPECT_GT(std::max({gap.r, gap.g, gap.b}), 10.0f / 255.0f) << "the tilt must separate the two interpolations";
    }
}

// `--probe X,Y` prints what the C++ side computes for a pixel and the pixel as rendered.
struct ProbeReadout {
    std::string text;
    glm::vec3 expected{-1.0f}, rendered{-1.0f};
};
ProbeReadout probeRun(glm::ivec2 px, const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> argv = {kDemo,
                                     "--offscreen",
                                     "--no-ui",
                                     "--preset", "triangle",
                                     "--set", "lambda_lines=false",
                                     "--size", "1280x720",
                                     "--probe", std::to_string(px.x) + "," + std::to_string(px.y),
                                     "--screenshot", test::outputDir("render/shading") + "/" + name + ".png"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const test::ProcessResult r = test::runProcess(argv);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const std::regex triple(R"(\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\))");
    auto read = [&](const std::string& key) {
        const size_t at = r.out.find(key);
        std::smatch m;
        const std::string rest = at == std::string::npos ? "" : r.out.substr(at);
        if (!std::regex_search(rest, m, triple)) return glm::vec3(-1.0f);
        return glm::vec3(std::stof(m[1]), std::stof(m[2]), std::stof(m[3]));
    };
    return {r.out, read("expected C ="), read("rendered =")};
}

TEST(ShadingRender, ProbeReadoutMatchesThePixel) {
    const glm::ivec2 px = pixelOf({0.5f, 0.2f, 0.3f});
    const ProbeReadout p = probeRun(px, {}, "probe");
    ASSERT_GE(p.expected.r, 0.0f) << p.text;
    ASSERT_GE(p.rendered.r, 0.0f) << p.text;
    // The readout prints two decimals: agreement within 0.01 + 3/255.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.rendered[c], p.expected[c], 0.01f + 3.0f / 255.0f) << p.text;
    // And the C++ value is the perspective-correct Σ λi'·Ci of that pixel.
    const glm::vec3 ours = math::interpolate(math::perspectiveCorrect(screenLambda(px).lambda, project().w).lambda,
                                             kColor[0], kColor[1], kColor[2]);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.expected[c], ours[c], 0.006f) << p.text;
}

// With lighting on, every mode's GLSL (shaders/06_shading + common/lighting.glsl) gives the
// colour the test computes itself: the lit triangle set up on the command line, its corners
// lit by the C++ lighting model, then each mode's own recipe (mean, Σ λi'·Ci, the lighting at
// the interpolated normal, the provoking corner, the face normal) written out here — not the
// value the demo's probe prints.
TEST(ShadingRender, LitModesMatchTheirOwnRecipe) {
    const glm::ivec2 px = pixelOf({0.2f, 0.5f, 0.3f});
    const glm::vec3 lightDir{-0.5f, -0.6f, -1.0f}, cd{0.8f, 0.3f, 0.2f}, cs{0.8f, 0.8f, 0.8f};
    const float alpha = 8.0f;
    const std::vector<std::string> setup = {
        "--set", "lit=true",        "--set", "aim_highlight=false", "--set", "light_dir=-0.5,-0.6,-1",
        "--set", "C_d=0.8,0.3,0.2", "--set", "C_s=0.8,0.8,0.8",     "--set", "alpha=8",
        "--set", "tilt_deg=60"};
    // the triangle in the world: tilted by R about i; its normals R·(0, 0, 1)
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), -glm::radians(kTiltDeg), glm::vec3(1, 0, 0));
    const glm::vec3 eye(0.0f, 0.0f, 5.2f);  // the triangle presets' camera: yaw 0, pitch 0, distance 5.2
    glm::vec3 pos[3], nrm[3];
    for (int i = 0; i < 3; ++i) {
        pos[i] = glm::vec3(model * glm::vec4(kPos[i], 1.0f));
        nrm[i] = glm::normalize(glm::mat3(model) * glm::vec3(0, 0, 1));
    }
    auto lit = [&](const glm::vec3& p, const glm::vec3& n, const glm::vec3& color) {
        math::Material m;
        m.ambient = 0.2f * cd * color;
        m.diffuse = cd * color;
        m.specular = cs;
        m.shininess = alpha;
        math::Light l;
        l.type = math::LightType::Directional;
        l.direction = glm::normalize(lightDir);
        const math::Light lights[] = {l};
        return math::shade(m, lights, {p, n, glm::normalize(eye - p)}).color;
    };
    const math::Barycentric screen = screenLambda(px);
    const math::Barycentric corrected = math::perspectiveCorrect(screen.lambda, project().w);
    ASSERT_TRUE(screen.ok() && corrected.ok());
    const glm::vec3 l = corrected.lambda;
    auto mix = [&](const glm::vec3* v) { return l.x * v[0] + l.y * v[1] + l.z * v[2]; };
    glm::vec3 corner[3];
    for (int i = 0; i < 3; ++i) corner[i] = lit(pos[i], nrm[i], kColor[i]);
    const glm::vec3 here = mix(pos), colorHere = mix(kColor);
    const glm::vec3 face = glm::normalize(glm::cross(pos[1] - pos[0], pos[2] - pos[0]));
    const std::pair<const char*, glm::vec3> modes[] = {
        {"flat", (corner[0] + corner[1] + corner[2]) / 3.0f},
        {"gouraud", mix(corner)},
        {"phong", lit(here, glm::normalize(mix(nrm)), colorHere)},
        {"provoking", corner[2]},
        {"face_normal", lit(here, face, colorHere)},
    };
    for (const auto& [mode, want] : modes) {
        std::vector<std::string> extra = setup;
        extra.insert(extra.end(), {"--set", std::string("shading=") + mode});
        const ProbeReadout p = probeRun(px, extra, std::string("lit-") + mode);
        const image::Image img = image::readPng(test::outputDir("render/shading") + "/lit-" + mode + ".png");
        EXPECT_TRUE(test::pixelNear(img, px, want, 4, 0)) << mode << "\n" << p.text;
    }
    // the recipes really differ here, so each mode is told apart from the others
    EXPECT_GT(glm::length(modes[0].second - modes[1].second), 0.05f);
    EXPECT_GT(glm::length(modes[1].second - modes[3].second), 0.05f);
}

// Coarse sphere, highlight mid-triangle: Phong's peak (v • r = 1 there, so the specular term
// C_s·I_s = 0.8 alone reaches G = 0.8) beats Gouraud's, which is no brighter than a vertex, by
// at least 0.3 in G (the material's red diffuse keeps G low away from the highlight).
TEST(ShadingRender, PhongKeepsTheHighlightGouraudLoses) {
    const std::vector<std::string> coarse = {"--preset", "coarse-highlight", "--set", "layout=single",
                                             "--set",    "wireframe=false",  "--set", "light_arrow=false"};
    auto with = [&](const char* mode) {
        std::vector<std::string> a = coarse;
        a.insert(a.end(), {"--set", std::string("shading=") + mode});
        return a;
    };
    const float phong = peakGreen(render("coarse-phong", with("phong")));
    const float gouraud = peakGreen(render("coarse-gouraud", with("gouraud")));
    std::printf("peak G: Phong %.3f, Gouraud %.3f\n", phong, gouraud);
    EXPECT_GT(phong, 0.8f);
    EXPECT_GT(phong - gouraud, 0.3f) << "Phong " << phong << ", Gouraud " << gouraud;
}
