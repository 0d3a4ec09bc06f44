// The framework's pixel probe (common/app/probe.hpp) on the three demos that have one: the
// pixel named by --set probe_x/probe_y (fractions of the probed pane) and the same pixel named
// by --probe X,Y give one readout, and its values are the closed form at that pixel: lighting's
// terms from common/math/lighting at the point seen there, projections' pixel back through P,
// shading's perspective-correct λ' from the screen λ and w.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "json_read.hpp"
#include "math/lighting.hpp"
#include "math/projections.hpp"
#include "process.hpp"
#include "test_config.hpp"

using ms::test::Json;
namespace mm = ms::math;

namespace {

constexpr glm::ivec2 kSize{640, 360};  // --no-ui: the scene area is the whole frame

struct Outcome {
    ms::test::ProcessResult process;
    Json report;
};

// One offscreen frame of `demo` with `args`, its --report read back.
Outcome probeRun(const std::string& demo, const std::string& name, std::vector<std::string> args) {
    const std::string dir = ms::test::outputDir("render/probe");
    const std::string json = dir + "/" + demo + "-" + name + ".json";
    std::vector<std::string> argv = {std::string(MATHSYNTH_BIN_DIR) + "/" + demo,
                                     "--backend", "egl",
                                     "--no-ui",
                                     "--size", std::to_string(kSize.x) + "x" + std::to_string(kSize.y),
                                     "--time", "0",
                                     "--report", json,
                                     "--screenshot", dir + "/" + demo + "-" + name + ".png"};
    argv.insert(argv.end(), args.begin(), args.end());
    Outcome r{ms::test::runProcess(argv), {}};
    EXPECT_EQ(r.process.exitCode, 0) << demo << ": " << r.process.err;
    if (r.process.exitCode == 0) r.report = ms::test::readJsonFile(json);
    return r;
}

glm::vec3 vec3(const Json& j) { return {float(j[0].num()), float(j[1].num()), float(j[2].num())}; }
std::string pixelArg(glm::ivec2 px) { return std::to_string(px.x) + "," + std::to_string(px.y); }

::testing::AssertionResult near3(const Json& j, const glm::vec3& want, float tol) {
    const glm::vec3 got = vec3(j);
    for (int c = 0; c < 3; ++c)
        if (!(std::fabs(got[c] - want[c]) <= tol))
            return ::testing::AssertionFailure() << "component " << c << ": expected " << want[c] << ", got " << got[c];
    return ::testing::AssertionSuccess();
}

// Pane::pixelAt, written out: the pixel whose cell holds the fraction, in a pane at `origin`.
glm::ivec2 pixelAt(glm::vec2 fraction, glm::ivec2 origin, glm::ivec2 size) {
    return origin + glm::min(glm::ivec2(fraction * glm::vec2(size)), size - 1);
}

}  // namespace

// Lighting, the default sphere: probe_x/probe_y name a pixel; the point seen there is on the unit
// sphere, projects back onto that pixel, and its terms are common/math/lighting's.
TEST(Probe, LightingTermsAtTheProbedPixel) {
    const glm::vec2 at(0.55f, 0.45f);
    const Outcome set =
        probeRun("lighting", "set", {"--set", "probe=true", "--set", "probe_x=0.55", "--set", "probe_y=0.45"});
    ASSERT_EQ(set.report.kind, Json::Kind::Object);
    const Json& pr = set.report["values"]["probe"];
    const glm::ivec2 px = pixelAt(at, {0, 0}, kSize);
    EXPECT_EQ(int(pr["pixel"][0].num()), px.x);
    EXPECT_EQ(int(pr["pixel"][1].num()), px.y);
    ASSERT_TRUE(pr["hit"].boolean);
    const glm::vec3 P = vec3(pr["P"]), n = vec3(pr["n"]);
    EXPECT_NEAR(glm::length(P), 1.0f, 1e-2f)
        << "on the unit sphere (facets of π/16: 1 − cos²(π/32) ≈ 0.0096 inside one)";
    EXPECT_TRUE(near3(pr["n"], glm::normalize(P), 2e-2f)) << "a sphere's normal is its radius";
    // P projects back to the probed pixel's centre: posClip = proj · view · P, then the viewport.
    const Json& cam = set.report["camera"];
    glm::mat4 view(1.0f), proj(1.0f);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            view[c][r] = float(cam["view"][size_t(r)][size_t(c)].num());
            proj[c][r] = float(cam["projection"][size_t(r)][size_t(c)].num());
        }
    const glm::vec4 clip = proj * view * glm::vec4(P, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const glm::vec2 seen((ndc.x * 0.5f + 0.5f) * float(kSize.x), (0.5f - ndc.y * 0.5f) * float(kSize.y));
    EXPECT_NEAR(seen.x, float(px.x) + 0.5f, 1.0f);
    EXPECT_NEAR(seen.y, float(px.y) + 0.5f, 1.0f);
    // The terms at that point, from the parameters the report lists.
    const Json& p = set.report["params"];
    const mm::Material m{vec3(p["C_a"]), vec3(p["C_d"]), vec3(p["C_s"]), vec3(p["C_e"]), float(p["alpha"].num())};
    mm::Light light;
    light.position = vec3(p["light1_position"]);
    light.ambient = vec3(p["light1_I_a"]);
    light.diffuse = vec3(p["light1_I_d"]);
    light.specular = vec3(p["light1_I_s"]);
    const mm::Light lights[] = {light};
    const mm::LightingResult want = mm::shade(m, lights, {P, n, mm::viewDirTowards(vec3(cam["eye"]), P)});
    const Json& t = pr["lights"][0];
    EXPECT_TRUE(near3(t["C_af"], want.perLight[0].ambient, 1e-5f));
    EXPECT_TRUE(near3(t["C_df"], want.perLight[0].diffuse, 1e-5f));
    EXPECT_TRUE(near3(t["C_sf"], want.perLight[0].specular, 1e-4f));
    EXPECT_TRUE(near3(pr["C_f"], want.color, 1e-4f));
    EXPECT_TRUE(near3(pr["rendered"], want.color, 3.0f / 255.0f + 2e-3f)) << "the pixel as drawn";

    // --probe X,Y at that pixel (the switch left off): the same readout, printed and reported.
    const Outcome flag = probeRun("lighting", "flag", {"--probe", pixelArg(px)});
    ASSERT_EQ(flag.report.kind, Json::Kind::Object);
    EXPECT_EQ(flag.report["values"]["probe"]["readout"].string, pr["readout"].string);
    EXPECT_NE(flag.process.out.find(pr["readout"].string), std::string::npos) << flag.process.out;
    EXPECT_NEAR(flag.report["params"]["probe_x"].num(), (px.x + 0.5) / kSize.x, 1e-6);
    EXPECT_FALSE(flag.report["params"]["probe"].boolean) << "--probe reads the pixel, it does not switch the marks on";
}

// Projections: the probed pane is the image view (the right half). The pixel's posNdc, taken
// back through the image view's P, is a point p_eye that P sends onto that very pixel.
TEST(Probe, ProjectionsPixelBackThroughP) {
    const glm::vec2 at(0.3f, 0.9f);
    const Outcome set = probeRun("projections", "set", {"--set", "probe_x=0.3", "--set", "probe_y=0.9"});
    ASSERT_EQ(set.report.kind, Json::Kind::Object);
    const Json& pp = set.report["values"]["pixel_probe"];
    const glm::ivec2 image0(kSize.x / 2, 0), imageSize(kSize.x / 2, kSize.y);
    const glm::ivec2 px = pixelAt(at, image0, imageSize);
    EXPECT_EQ(int(pp["pixel"][0].num()), px.x);
    EXPECT_EQ(int(pp["pixel"][1].num()), px.y);
    ASSERT_TRUE(pp["hit"].boolean) << "the ground in front of the eye";
    const glm::vec2 ndc(2.0f * (float(px.x - image0.x) + 0.5f) / float(imageSize.x) - 1.0f,
                        1.0f - 2.0f * (float(px.y) + 0.5f) / float(imageSize.y));
    const float depth = float(pp["depth"].num());
    EXPECT_TRUE(near3(pp["pos_ndc"], {ndc.x, ndc.y, 2.0f * depth - 1.0f}, 1e-5f));
    const Json& p = set.report["params"];
    const mm::FlaggedMatrix P = mm::imageViewMatrix({float(p["f"].num()), glm::radians(float(p["fovy"].num())),
                                                     float(imageSize.x) / float(imageSize.y), float(p["near"].num()),
                                                     float(p["far"].num()), float(p["ortho_width"].num()), 0.0f});
    ASSERT_TRUE(P.ok());
    const glm::vec4 clip = P.matrix * glm::vec4(vec3(pp["p_eye"]), 1.0f);
    EXPECT_TRUE(near3(pp["pos_ndc"], glm::vec3(clip) / clip.w, 1e-3f)) << "P · p_eye / w is the pixel";

    const Outcome flag = probeRun("projections", "flag", {"--probe", pixelArg(px)});
    ASSERT_EQ(flag.report.kind, Json::Kind::Object);
    const Json& fp = flag.report["values"]["pixel_probe"];
    EXPECT_TRUE(near3(fp["p_eye"], vec3(pp["p_eye"]), 1e-6f));
    EXPECT_NE(flag.process.out.find("pixel (" + std::to_string(px.x) + ", " + std::to_string(px.y) + ")"),
              std::string::npos);
}

// Shading's triangle (the probed pane is the whole view): at the pixel probe_x/probe_y name,
// λ' = (λ / w) / Σ (λj / wj), and the unlit Gouraud colour of a red, green, blue triangle is λ'
// itself; --probe at that pixel reads the same.
TEST(Probe, ShadingPerspectiveCorrectLambda) {
    const Outcome base =
        probeRun("shading", "triangle", {"--preset", "triangle", "--set", "probe_x=0.45", "--set", "probe_y=0.62"});
    ASSERT_EQ(base.report.kind, Json::Kind::Object);
    const glm::ivec2 px = pixelAt({0.45f, 0.62f}, {0, 0}, kSize);
    EXPECT_EQ(base.report["values"]["probe"]["pixel"][0].num(), px.x);
    EXPECT_EQ(base.report["values"]["probe"]["pixel"][1].num(), px.y);
    const Outcome flag = probeRun("shading", "flag", {"--preset", "triangle", "--probe", pixelArg(px)});
    EXPECT_NEAR(flag.report["params"]["probe_y"].num(), (px.y + 0.5) / kSize.y, 1e-6);
    ASSERT_EQ(flag.report.kind, Json::Kind::Object);
    const Json& pr = flag.report["values"]["probe"];
    ASSERT_TRUE(pr["inside"].boolean);
    const glm::vec3 l = vec3(pr["screen_lambda"]), w = vec3(pr["w"]);
    const glm::vec3 q = l / w, corrected = q / (q.x + q.y + q.z);
    EXPECT_TRUE(near3(pr["corrected_lambda"], corrected, 1e-5f));
    EXPECT_TRUE(near3(pr["expected"], corrected, 1e-5f));
    EXPECT_TRUE(near3(pr["rendered"], corrected, 3.0f / 255.0f));
    EXPECT_TRUE(near3(pr["corrected_lambda"], vec3(base.report["values"]["probe"]["corrected_lambda"]), 1e-6f));
}

// Shading's mesh scenes have nothing to probe: no readout (so no read-back), and --probe is
// refused, before any frame is drawn, with one line naming where it is allowed.
TEST(Probe, ShadingMeshSceneHasNoProbe) {
    const Outcome mesh = probeRun("shading", "sphere", {"--preset", "three-modes"});
    ASSERT_EQ(mesh.report.kind, Json::Kind::Object);
    EXPECT_FALSE(mesh.report["values"].has("probe"));
    EXPECT_TRUE(mesh.report["values"].has("largest_triangle"));
    const ms::test::ProcessResult r = ms::test::runProcess(
        {std::string(MATHSYNTH_BIN_DIR) + "/shading", "--backend", "egl", "--no-ui", "--size", "640x360", "--probe",
         "320,180", "--screenshot", ms::test::outputDir("render/probe") + "/shading-mesh.png"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--set scene=triangle"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A --probe pixel outside the probed pane is refused with the pane's bounds.
TEST(Probe, OutsideTheProbedPaneIsRefused) {
    const ms::test::ProcessResult r = ms::test::runProcess(
        {std::string(MATHSYNTH_BIN_DIR) + "/projections", "--backend", "egl", "--no-ui", "--size", "640x360", "--probe",
         "100,100", "--screenshot", ms::test::outputDir("render/probe") + "/outside.png"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--probe 100,100"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("[320, 639]"), std::string::npos) << r.err;
}
