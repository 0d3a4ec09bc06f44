// --report PATH.json in every demo: the framework's keys (demo, preset, params, camera) and,
// per demo, values from its panel's record checked against the closed form of a preset. Every
// expected value below comes from the course's own formulas written out here, never from the
// demo's printout or from common/math.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "json_read.hpp"
#include "process.hpp"
#include "test_config.hpp"

using ms::test::Json;

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

// Runs `demo` offscreen with --report and returns the parsed report (empty on failure).
Json report(const std::string& demo, std::vector<std::string> args, const std::string& name) {
    const std::string dir = ms::test::outputDir("render/report");
    const std::string json = dir + "/" + demo + "-" + name + ".json";
    std::vector<std::string> argv = {std::string(MATHSYNTH_BIN_DIR) + "/" + demo,
                                     "--backend", "egl",
                                     "--size", "640x360",
                                     "--time", "0",
                                     "--report", json,
                                     "--screenshot", dir + "/" + demo + "-" + name + ".png"};
    argv.insert(argv.end(), args.begin(), args.end());
    const ms::test::ProcessResult r = ms::test::runProcess(argv);
    EXPECT_EQ(r.exitCode, 0) << demo << ": " << r.err;
    EXPECT_NE(r.out.find(" " + json), std::string::npos) << r.out;  // "wrote PATH", or its French with --lang fr
    if (r.exitCode != 0) return {};
    return ms::test::readJsonFile(json);
}

glm::dvec3 vec3(const Json& j) { return {j[0].num(), j[1].num(), j[2].num()}; }
glm::dvec4 vec4(const Json& j) { return {j[0].num(), j[1].num(), j[2].num(), j[3].num()}; }

::testing::AssertionResult near(const Json& j, const std::vector<double>& want, double tol) {
    if (j.kind != Json::Kind::Array || j.items.size() != want.size())
        return ::testing::AssertionFailure() << "not an array of " << want.size();
    for (size_t i = 0; i < want.size(); ++i)
        if (!(std::fabs(j[i].num() - want[i]) <= tol))
            return ::testing::AssertionFailure()
                   << "component " << i << ": expected " << want[i] << ", got " << j[i].num();
    return ::testing::AssertionSuccess();
}
// A matrix given by its rows.
::testing::AssertionResult nearRows(const Json& j, const std::vector<std::vector<double>>& rows, double tol) {
    if (j.kind != Json::Kind::Array || j.items.size() != rows.size())
        return ::testing::AssertionFailure() << "not " << rows.size() << " rows";
    for (size_t r = 0; r < rows.size(); ++r)
        if (auto res = near(j[r], rows[r], tol); !res) return res << " (row " << r << ")";
    return ::testing::AssertionSuccess();
}

// What the framework writes for every demo.
void expectFrameworkKeys(const Json& r, const std::string& demo, const std::string& preset) {
    EXPECT_EQ(r["demo"].string, demo);
    EXPECT_EQ(r["preset"].string, preset);
    EXPECT_TRUE(near(r["framebuffer"], {640, 360}, 0));
    EXPECT_EQ(r["params"].kind, Json::Kind::Object);
    EXPECT_TRUE(r["params"].has("camera_yaw"));
    for (const char* key : {"fovy_deg", "near", "far", "aspect", "yaw_deg", "pitch_deg", "distance"})
        EXPECT_EQ(r["camera"][key].kind, Json::Kind::Number) << key;
    EXPECT_EQ(r["camera"]["view"].items.size(), 4u);
    EXPECT_EQ(r["values"].kind, Json::Kind::Object);
    // The camera's eye from its own spherical coordinates: target + d·(cos p·sin y, sin p, cos p·cos y).
    const double y = rad(r["camera"]["yaw_deg"].num()), p = rad(r["camera"]["pitch_deg"].num()),
                 d = r["camera"]["distance"].num();
    const glm::dvec3 t = vec3(r["camera"]["target"]);
    EXPECT_TRUE(near(r["camera"]["eye"],
                     {t.x + d * std::cos(p) * std::sin(y), t.y + d * std::sin(p), t.z + d * std::cos(p) * std::cos(y)},
                     1e-4));
}

}  // namespace

// ---- 1.1 homogeneous ------------------------------------------------------------------------
TEST(Report, HomogeneousSeedExample) {
    const Json r = report("homogeneous", {"--preset", "seed-example"}, "seed-example");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    expectFrameworkKeys(r, "homogeneous", "seed-example");
    const Json& v = r["values"];
    // The slide: (2, 4, 6, 2)₄ ≡ (1, 2, 3, 1)₄ ≡ (1, 2, 3)₃; k = 0.5 gives the representative with w = 1.
    EXPECT_TRUE(near(v["A"], {2, 4, 6, 2}, 0));
    EXPECT_TRUE(near(v["kA"], {1, 2, 3, 1}, 1e-6));
    EXPECT_TRUE(v["equivalent"].boolean);
    EXPECT_FALSE(v["A_cartesian"]["at_infinity"].boolean);
    EXPECT_TRUE(near(v["A_cartesian"]["point"], {2.0 / 2, 4.0 / 2, 6.0 / 2}, 1e-6));
}

TEST(Report, HomogeneousTranslationSumAndInfinity) {
    // q = T·p with p = (1, 2, 3, 1), t = (2, -1, 0): q = p + w·t.
    const Json t = report("homogeneous", {"--preset", "translate-point"}, "translate-point");
    ASSERT_EQ(t.kind, Json::Kind::Object);
    EXPECT_TRUE(nearRows(t["values"]["T"], {{1, 0, 0, 2}, {0, 1, 0, -1}, {0, 0, 1, 0}, {0, 0, 0, 1}}, 0));
    EXPECT_TRUE(near(t["values"]["q"], {1 + 2, 2 - 1, 3 + 0, 1}, 1e-6));
    // A direction (w = 0) does not move.
    const Json d = report("homogeneous", {"--preset", "translate-direction"}, "translate-direction");
    ASSERT_EQ(d.kind, Json::Kind::Object);
    EXPECT_TRUE(near(d["values"]["q"], {1, 2, 3, 0}, 1e-6));
    EXPECT_TRUE(d["values"]["q_cartesian"]["at_infinity"].boolean);
    const double n = std::sqrt(1.0 + 4.0 + 9.0);
    EXPECT_TRUE(near(d["values"]["A_cartesian"]["direction"], {1 / n, 2 / n, 3 / n}, 1e-6));
    // A + B with w_A = w_B = 1: (4, 2, 2, 2), normalised the midpoint (2, 1, 1).
    const Json s = report("homogeneous", {"--preset", "sum"}, "sum");
    ASSERT_EQ(s.kind, Json::Kind::Object);
    EXPECT_TRUE(near(s["values"]["sum"], {1 + 3, 2 + 0, 3 - 1, 1 + 1}, 1e-6));
    EXPECT_TRUE(near(s["values"]["sum_cartesian"]["point"], {2, 1, 1}, 1e-6));
    // One dimension down: the ray through (1.5, 1, 2) meets w = 1 at (x/w, y/w).
    const Json p = report("homogeneous", {"--preset", "projective"}, "projective");
    ASSERT_EQ(p.kind, Json::Kind::Object);
    EXPECT_TRUE(p["values"]["projective"]["meets_plane"].boolean);
    EXPECT_TRUE(near(p["values"]["projective"]["point_2d"], {1.5 / 2, 1.0 / 2}, 1e-6));
}

// ---- 1.2 transforms -------------------------------------------------------------------------
TEST(Report, TransformsRotationK) {
    const Json r = report("transforms", {"--preset", "rotation-k"}, "rotation-k");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    expectFrameworkKeys(r, "transforms", "rotation-k");
    const Json& v = r["values"];
    const double c = std::cos(rad(60)), s = std::sin(rad(60));
    // R_k(γ) = [cos γ −sin γ 0 0; sin γ cos γ 0 0; 0 0 1 0; 0 0 0 1], γ = 60°.
    EXPECT_TRUE(nearRows(v["M"], {{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, 1e-6));
    ASSERT_EQ(v["steps"].items.size(), 1u);
    const glm::dvec4 p = vec4(v["p"]);
    EXPECT_TRUE(near(v["q"], {c * p.x - s * p.y, s * p.x + c * p.y, p.z, 1}, 1e-5));
    EXPECT_NEAR(v["det_M"].num(), 1.0, 1e-6);
    EXPECT_EQ(v["mesh"]["triangles"].num(), 3 * 6 * 2);  // the F: three boxes of six faces, two triangles each
}

TEST(Report, TransformsTranslationAndNormals) {
    const Json t = report("transforms", {"--preset", "translation"}, "translation");
    ASSERT_EQ(t.kind, Json::Kind::Object);
    const glm::dvec4 p = vec4(t["values"]["p"]);
    EXPECT_TRUE(near(t["values"]["q"], {p.x + 2, p.y + 0.5, p.z - 1, 1}, 1e-5));  // q = p + t
    // M = H·R_k, h = (2, 0.5, 1), γ = 45°: M^-T·n stays perpendicular to the face, M·n does not.
    const Json n = report("transforms", {"--preset", "normals"}, "normals");
    ASSERT_EQ(n.kind, Json::Kind::Object);
    const Json& v = n["values"];
    EXPECT_NEAR(v["normals"]["inverse_transpose_angle_deg"].num(), 90.0, 1e-3);
    // M·n = H·R_k·(0, 1, 0) = (2·(−sin 45°), 0.5·cos 45°, 0).
    EXPECT_TRUE(near(v["normals"]["M_n"], {-2 * std::sin(rad(45)), 0.5 * std::cos(rad(45)), 0}, 1e-5));
    EXPECT_NEAR(v["det_M"].num(), 2 * 0.5 * 1, 1e-5);  // det R = 1
}

// The step list's buttons are actions (app/record.hpp) that write the step parameters: applied as
// --set, each must give the list the button names (↑ swaps with the step before, × moves the
// later steps up, + H appends), written out here on the list of symbols.
TEST(Report, TransformsStepButtonsWriteTheStepList) {
    const std::map<std::string, std::string> four = {
        {"step1", "T"}, {"step2", "Ri"}, {"step3", "Rk"}, {"step4", "H"}};
    auto run = [](const std::map<std::string, std::string>& set, const std::string& name) {
        std::vector<std::string> args;
        for (const auto& [k, v] : set) args.insert(args.end(), {"--set", k + "=" + v});
        return report("transforms", args, name);
    };
    auto symbols = [](const Json& r) {
        std::vector<std::string> s;
        for (const Json& step : r["values"]["steps"].items) s.push_back(step["symbol"].string);
        return s;
    };
    const Json r = run(four, "steps-four");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    const std::vector<std::string> before = symbols(r);
    ASSERT_EQ(before, (std::vector<std::string>{"T", "R_i(α)", "R_k(γ)", "H"}));
    // The button's action, {set: {NAME: VALUE}}, over the four steps.
    auto pressed = [&](const std::string& row, size_t button) {
        std::map<std::string, std::string> set = four;
        const Json& b = r["panel"][row]["buttons"][button];
        EXPECT_EQ(b["action"].kind, Json::Kind::Object) << row << " " << button;
        if (b["action"].kind == Json::Kind::Object)
            for (const auto& [k, v] : b["action"]["set"].fields) set[k] = v.string;
        return set;
    };
    EXPECT_EQ(r["panel"]["step_1"]["buttons"][0]["action"].kind, Json::Kind::Null);  // S1's ↑: nowhere to go
    EXPECT_EQ(r["panel"]["step_4"]["buttons"][1]["action"].kind, Json::Kind::Null);  // S4's ↓: nowhere to go
    EXPECT_EQ(symbols(run(pressed("step_3", 0), "steps-up")),
              (std::vector<std::string>{before[0], before[2], before[1], before[3]}));
    EXPECT_EQ(symbols(run(pressed("step_2", 2), "steps-remove")),
              (std::vector<std::string>{before[0], before[2], before[3]}));
    std::vector<std::string> added = before;
    added.push_back("H");
    EXPECT_EQ(symbols(run(pressed("add_step", 4), "steps-add")), added);
    // Five steps: no room for a sixth, no + row.
    EXPECT_FALSE(run(pressed("add_step", 4), "steps-five")["panel"].has("add_step"));
}

// ---- 1.3 projections ------------------------------------------------------------------------
TEST(Report, ProjectionsPerspectiveProbe) {
    const Json r = report("projections", {"--preset", "perspective"}, "perspective");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    expectFrameworkKeys(r, "projections", "perspective");
    const Json& v = r["values"];
    const double f = r["params"]["f"].num();
    const glm::dvec3 p = vec3(r["params"]["probe"]);
    // M = [1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1/f 0]: M·p = (x, y, z, z/f), then (f·x/z, f·y/z, f).
    EXPECT_TRUE(nearRows(v["seed"]["M"], {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 1 / f, 0}}, 1e-6));
    EXPECT_TRUE(near(v["probe"]["homogeneous"], {p.x, p.y, p.z, p.z / f}, 1e-5));
    EXPECT_TRUE(near(v["probe"]["divided"], {f * p.x / p.z, f * p.y / p.z, f}, 1e-5));
    EXPECT_EQ(v["probe"]["status"].string, "ok");
    // The rails' direction d = (0, sin α, cos α) in the eye's frame (tilt α = 15°): vanishing point (0, f·tan α, f).
    EXPECT_TRUE(near(v["vanishing"]["d"], {0, std::sin(rad(15)), std::cos(rad(15))}, 1e-5));
    EXPECT_TRUE(near(v["vanishing"]["point"], {0, f * std::tan(rad(15)), f}, 1e-5));
    EXPECT_GT(v["meshes"]["corridor"]["triangles"].num(), 0);
}

// OpenGL's planes are near and far, its window left, right, bottom, top (f is the slide's
// image-plane distance only, t the blend only); cot(fovy/2) under its new key and its old one.
// The report is the same in both languages.
TEST(Report, ProjectionsOpenGLNamesAndTheOldKey) {
    for (const char* lang : {"en", "fr"}) {
        const Json r =
            report("projections", {"--preset", "perspective", "--lang", lang}, std::string("opengl-names-") + lang);
        ASSERT_EQ(r.kind, Json::Kind::Object);
        const Json& gl = r["values"]["opengl"];
        const double fovy = rad(r["params"]["fovy"].num()), near = r["params"]["near"].num(),
                     far = r["params"]["far"].num();
        EXPECT_NEAR(gl["cot_half_fovy"].num(), 1.0 / std::tan(fovy / 2), 1e-5) << lang;
        EXPECT_NEAR(gl["focal_from_fovy"].num(), 1.0 / std::tan(fovy / 2), 1e-5)
            << "the old key stays readable, " << lang;
        // gluPerspective = glFrustum(−right, right, −top, top, near, far), top = near·tan(fovy/2), right = top·aspect.
        const Json& w = gl["frustum"];
        const double top = near * std::tan(fovy / 2), right = top * gl["image_aspect"].num();
        EXPECT_NEAR(w["top"].num(), top, 1e-6) << lang;
        EXPECT_NEAR(w["bottom"].num(), -top, 1e-6) << lang;
        EXPECT_NEAR(w["right"].num(), right, 1e-6) << lang;
        EXPECT_NEAR(w["left"].num(), -right, 1e-6) << lang;
        EXPECT_EQ(w["near"].num(), near);
        EXPECT_EQ(w["far"].num(), far);
        // P's depth row from near and far alone: −(far + near)/(far − near), −2·far·near/(far − near).
        EXPECT_NEAR(gl["P"][2][2].num(), -(far + near) / (far - near), 1e-5);
        EXPECT_NEAR(gl["P"][2][3].num(), -2 * far * near / (far - near), 1e-5);
    }
}

TEST(Report, ProjectionsShortFocalDepthAndCases) {
    const Json s = report("projections", {"--preset", "short-f"}, "short-f");
    ASSERT_EQ(s.kind, Json::Kind::Object);
    EXPECT_TRUE(near(s["values"]["probe"]["divided"], {0.5 * 0.6 / 4, 0.5 * 0.4 / 4, 0.5}, 1e-6));
    // depth: near = 0.5, far = 40, z = 4: z_ndc = (far + near)/(far − near) − 2·far·near/((far − near)·z).
    const Json d = report("projections", {"--preset", "depth"}, "depth");
    ASSERT_EQ(d.kind, Json::Kind::Object);
    const double n = 0.5, fa = 40, z = 4, zNdc = (fa + n) / (fa - n) - 2 * fa * n / ((fa - n) * z);
    EXPECT_NEAR(d["values"]["opengl"]["probe"]["z_ndc"].num(), zNdc, 1e-5);
    EXPECT_NEAR(d["values"]["opengl"]["probe"]["depth"].num(), (zNdc + 1) / 2, 1e-5);
    // Orthographic: M = [1 0 0 0; 0 1 0 0; 0 0 0 f; 0 0 0 1]: (x, y, z, 1) → (x, y, f).
    const Json o = report("projections", {"--preset", "orthographic"}, "orthographic");
    ASSERT_EQ(o.kind, Json::Kind::Object);
    EXPECT_TRUE(near(o["values"]["probe"]["divided"], {0.6, 0.4, 1}, 1e-6));
    const Json b = report("projections", {"--preset", "behind-eye"}, "behind-eye");
    ASSERT_EQ(b.kind, Json::Kind::Object);
    EXPECT_EQ(b["values"]["probe"]["status"].string, "behind_eye");
    EXPECT_NEAR(b["values"]["probe"]["homogeneous"][3].num(), -2.0, 1e-6);  // w = z/f < 0
}

// The pixel probe: a pixel of the image view, its depth read back, taken back through P to
// the point of the eye's frame seen there, which must satisfy the projection's own relations.
TEST(Report, ProjectionsPixelProbe) {
    const std::string dir = ms::test::outputDir("render/report");
    const ms::test::ProcessResult p =
        ms::test::runProcess({std::string(MATHSYNTH_BIN_DIR) + "/projections", "--backend", "egl", "--size", "640x360",
                              "--no-ui", "--preset", "perspective", "--probe", "420,340", "--report",
                              dir + "/projections-pixel.json", "--screenshot", dir + "/projections-pixel.png"});
    ASSERT_EQ(p.exitCode, 0) << p.err;
    EXPECT_NE(p.out.find("pixel (420, 340)"), std::string::npos) << p.out;
    const Json r = ms::test::readJsonFile(dir + "/projections-pixel.json");
    const Json& pp = r["values"]["pixel_probe"];
    ASSERT_TRUE(pp["hit"].boolean) << "the ground in front of the eye";
    // The image view is the right half: x from 320, 320 x 360 pixels; NDC of the pixel's centre.
    const double xNdc = (420.5 - 320) / 320 * 2 - 1, yNdc = 1 - 340.5 / 360 * 2, aspect = 320.0 / 360.0;
    EXPECT_TRUE(near(pp["pos_ndc"], {xNdc, yNdc, 2 * pp["depth"].num() - 1}, 1e-5));
    // Seen from the eye (i to the left on screen, GL looks along −z): x_ndc = −(x/z)/(tan(fovy/2)·aspect),
    // y_ndc = (y/z)/tan(fovy/2).
    const glm::dvec3 q = vec3(pp["p_eye"]);
    const double tanHalf = std::tan(rad(60) / 2);
    EXPECT_NEAR(-(q.x / q.z) / (tanHalf * aspect), xNdc, 2e-3);
    EXPECT_NEAR((q.y / q.z) / tanHalf, yNdc, 2e-3);
    // Its depth: z_ndc = (far + near)/(far − near) − 2·far·near/((far − near)·z), near = 0.1, far = 40.
    const double n = 0.1, fa = 40;
    EXPECT_NEAR(2 * pp["depth"].num() - 1, (fa + n) / (fa - n) - 2 * fa * n / ((fa - n) * q.z), 2e-4);
    // The eye is 1 above the ground (y = −1): the point is on the ground, a sleeper or a rail.
    EXPECT_GT(pp["p_world"][1].num(), -1.001);
    EXPECT_LT(pp["p_world"][1].num(), -0.89);
}

// ---- 2 rotations ----------------------------------------------------------------------------
namespace {
glm::dmat3 rotZ(double a) {
    return glm::transpose(glm::dmat3(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1));
}
glm::dmat3 rotY(double a) {
    return glm::transpose(glm::dmat3(std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)));
}
glm::dmat3 rotX(double a) {
    return glm::transpose(glm::dmat3(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)));
}
std::vector<std::vector<double>> rowsOf(const glm::dmat3& m) {
    return {{m[0][0], m[1][0], m[2][0]}, {m[0][1], m[1][1], m[2][1]}, {m[0][2], m[1][2], m[2][2]}};
}
}  // namespace

TEST(Report, RotationsYawPitchRoll) {
    const Json r = report("rotations", {"--preset", "yaw-pitch-roll"}, "yaw-pitch-roll");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    expectFrameworkKeys(r, "rotations", "yaw-pitch-roll");
    const Json& o = r["values"]["orientation"];
    // Z-Y-X intrinsic: R = R_k(γ)·R_j(β)·R_i(α) with (γ, β, α) = (30°, 20°, 10°).
    const glm::dmat3 want = rotZ(rad(30)) * rotY(rad(20)) * rotX(rad(10));
    EXPECT_TRUE(nearRows(o["matrix"], rowsOf(want), 1e-5));
    EXPECT_NEAR(o["det"].num(), 1.0, 1e-5);
    // Q = cos(θ/2) + sin(θ/2)·u with the trace: w = √(1 + tr R) / 2 (R is far from a half turn).
    const double tr = want[0][0] + want[1][1] + want[2][2];
    EXPECT_NEAR(std::fabs(o["quaternion"][0].num()), std::sqrt(1 + tr) / 2, 1e-5);
    EXPECT_NEAR(o["angle_deg"].num(), 180.0 / kPi * std::acos((tr - 1) / 2), 1e-3);
    EXPECT_EQ(r["values"]["jacobian"]["rank"].num(), 3);
    // J = [u1 u2 u3], unit columns, u1 ⊥ u2 ⊥ u3, and u1·u3 = −sin θ: |det J| = cos θ.
    EXPECT_NEAR(std::fabs(r["values"]["jacobian"]["det"].num()), std::cos(rad(20)), 1e-4);
}

// The Euler angles in the slide's letters of "Les rotations" (α about i, β about j, γ about k),
// in the order euler_deg holds them, and the product they make, in both languages.
TEST(Report, RotationsEulerAnglesInTheSlidesLetters) {
    struct Want {
        std::vector<std::string> set, symbols;
        std::string product;
    };
    const std::vector<Want> wants = {
        {{}, {"γ", "β", "α"}, "R = R_k(γ)·R_j(β)·R_i(α)"},
        {{"--set", "convention=xyz"}, {"α", "β", "γ"}, "R = R_i(α)·R_j(β)·R_k(γ)"},
        {{"--set", "convention=zxz"}, {"γ", "α", "γ′"}, "R = R_k(γ)·R_i(α)·R_k(γ′)"},
        {{"--set", "frame=extrinsic"},
         {"γ", "β", "α"},
         "R = R_i(α)·R_j(β)·R_k(γ)"},  // fixed axes: the product reversed
    };
    int n = 0;
    for (const Want& want : wants)
        for (const char* lang : {"en", "fr"}) {
            std::vector<std::string> args = {"--lang", lang};
            args.insert(args.end(), want.set.begin(), want.set.end());
            const Json r = report("rotations", args, "letters-" + std::to_string(n++));
            ASSERT_EQ(r.kind, Json::Kind::Object);
            const Json& o = r["values"]["orientation"];
            ASSERT_EQ(o["euler_symbols"].items.size(), 3u);
            for (size_t k = 0; k < 3; ++k)
                EXPECT_EQ(o["euler_symbols"][k].string, want.symbols[k]) << want.product << ", " << lang;
            EXPECT_EQ(o["euler_product"].string, want.product) << lang;
        }
}

TEST(Report, RotationsGimbalLockRank) {
    const Json r = report("rotations", {"--preset", "gimbal-lock"}, "gimbal-lock");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    EXPECT_EQ(r["values"]["jacobian"]["rank"].num(), 2);  // pitch 90°: u1 ∥ u3
    EXPECT_NEAR(r["values"]["jacobian"]["det"].num(), 0.0, 1e-5);
    EXPECT_TRUE(r["values"]["orientation"]["gimbal_lock"].boolean);
    const Json a = report("rotations", {"--preset", "gimbal-away"}, "gimbal-away");
    ASSERT_EQ(a.kind, Json::Kind::Object);
    EXPECT_EQ(a["values"]["jacobian"]["rank"].num(), 3);
    EXPECT_NEAR(std::fabs(a["values"]["jacobian"]["det"].num()), std::cos(rad(30)), 1e-4);
}

TEST(Report, RotationsInterpolatedOrientations) {
    // Yaw −100° to +100°: Q0·Q1 = cos(100°) < 0, so the shortest path goes through 180°; at
    // t = 0.5 slerp is the half turn about k, diag(−1, −1, 1), and Ω = 80°.
    const Json s = report("rotations", {"--preset", "shortest-path"}, "shortest-path");
    ASSERT_EQ(s.kind, Json::Kind::Object);
    const Json& in = s["values"]["interpolation"];
    EXPECT_NEAR(in["t"].num(), 0.5, 0);
    EXPECT_NEAR(in["q0_dot_q1"].num(), std::cos(rad(100)), 1e-5);
    EXPECT_TRUE(in["flipped"].boolean);
    EXPECT_NEAR(in["omega_deg"].num(), 80.0, 1e-3);
    EXPECT_TRUE(nearRows(in["methods"]["slerp"]["matrix"], {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}, 1e-5));
    // The long way round: halfway is yaw 0, the identity.
    const Json l = report("rotations", {"--preset", "long-path"}, "long-path");
    ASSERT_EQ(l.kind, Json::Kind::Object);
    EXPECT_FALSE(l["values"]["interpolation"]["flipped"].boolean);
    EXPECT_TRUE(
        nearRows(l["values"]["interpolation"]["methods"]["slerp"]["matrix"], {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1e-5));
    // Element-wise lerp of I and R_z(90°) at t = 0.5: [.5 −.5 0; .5 .5 0; 0 0 1], det = 0.5.
    const Json m = report("rotations", {"--preset", "matrix-lerp"}, "matrix-lerp");
    ASSERT_EQ(m.kind, Json::Kind::Object);
    const Json& ml = m["values"]["interpolation"]["methods"]["matrix_lerp"];
    EXPECT_TRUE(nearRows(ml["matrix"], {{0.5, -0.5, 0}, {0.5, 0.5, 0}, {0, 0, 1}}, 1e-5));
    EXPECT_NEAR(ml["det"].num(), 0.5, 1e-5);
}

// ---- 3.2 lighting ---------------------------------------------------------------------------
TEST(Report, LightingProbeTermsFollowTheModel) {
    const Json r = report("lighting", {"--preset", "probe"}, "probe");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    expectFrameworkKeys(r, "lighting", "probe");
    const Json& v = r["values"];
    ASSERT_TRUE(v.has("probe"));
    const Json& pr = v["probe"];
    ASSERT_TRUE(pr["hit"].boolean) << "the preset's pixel shows the object";
    ASSERT_EQ(pr["lights"].items.size(), 1u);
    const Json& t = pr["lights"][0];
    const Json& p = r["params"];
    const glm::dvec3 n = vec3(pr["n"]), P = vec3(pr["P"]), eye = vec3(r["camera"]["eye"]);
    const glm::dvec3 d = glm::normalize(vec3(p["light1_position"]) - P);  // a point light: d towards it
    const glm::dvec3 view = glm::normalize(eye - P);
    EXPECT_TRUE(near(t["d"], {d.x, d.y, d.z}, 1e-4));
    EXPECT_TRUE(near(pr["v"], {view.x, view.y, view.z}, 1e-4));
    const double nd = glm::dot(n, d);
    EXPECT_NEAR(t["n_dot_d"].num(), nd, 1e-4);
    const glm::dvec3 Ca = vec3(p["C_a"]), Cd = vec3(p["C_d"]), Cs = vec3(p["C_s"]);
    const glm::dvec3 Ia = vec3(p["light1_I_a"]), Id = vec3(p["light1_I_d"]), Is = vec3(p["light1_I_s"]);
    const double alpha = p["alpha"].num();
    const glm::dvec3 ambient = Ca * Ia, diffuse = Cd * Id * std::max(nd, 0.0);  // C_af = C_a·I_a, C_df = C_d·I_d·(n•d)
    const glm::dvec3 refl = 2.0 * nd * n - d;                                      // r = 2·(n•d)·n − d
    const double vr = glm::dot(view, refl);
    const glm::dvec3 specular =
        nd > 0 ? Cs * Is * std::pow(std::max(vr, 0.0), alpha) : glm::dvec3(0.0);  // C_sf = C_s·I_s·(v•r)^α
    EXPECT_TRUE(near(t["C_af"], {ambient.x, ambient.y, ambient.z}, 1e-5));
    EXPECT_TRUE(near(t["C_df"], {diffuse.x, diffuse.y, diffuse.z}, 1e-4));
    EXPECT_TRUE(near(t["r"], {refl.x, refl.y, refl.z}, 1e-4));
    EXPECT_NEAR(t["v_dot_r"].num(), vr, 1e-4);
    EXPECT_TRUE(near(t["C_sf"], {specular.x, specular.y, specular.z}, 2e-3));
    const glm::dvec3 cf = glm::clamp(ambient + diffuse + specular, 0.0, 1.0);
    EXPECT_TRUE(near(pr["C_f"], {cf.x, cf.y, cf.z}, 2e-3));
    EXPECT_TRUE(near(pr["rendered"], {cf.x, cf.y, cf.z}, 3.0 / 255.0 + 2e-3)) << "the pixel as drawn";
    EXPECT_EQ(v["mesh"]["triangles"].num(),
              2 * 32 * (16 - 1));  // the sphere: 32 segments, 16 rings, one triangle per polar cell
}

TEST(Report, LightingProbeFlag) {
    // --probe X,Y: the report carries the pixel and the same readout the command prints.
    const std::string dir = ms::test::outputDir("render/report");
    const ms::test::ProcessResult p = ms::test::runProcess(
        {std::string(MATHSYNTH_BIN_DIR) + "/lighting", "--backend", "egl", "--size", "640x360", "--no-ui", "--probe",
         "320,180", "--report", dir + "/lighting-flag.json", "--screenshot", dir + "/lighting-flag.png"});
    ASSERT_EQ(p.exitCode, 0) << p.err;
    const Json r = ms::test::readJsonFile(dir + "/lighting-flag.json");
    EXPECT_TRUE(near(r["probe"]["pixel"], {320, 180}, 0));
    EXPECT_NE(p.out.find(r["probe"]["readout"].string), std::string::npos);
    EXPECT_TRUE(near(r["values"]["probe"]["pixel"], {320, 180}, 0));
    EXPECT_TRUE(r["values"]["probe"]["hit"].boolean);  // the sphere's centre
}

// The panel's model section (--report's "panel_lines", the lines the panel draws) holds the
// slides' symbols and groupings, in each language.
std::string joined(const Json& lines) {
    std::string all;
    for (const Json& l : lines.items) all += l.string + "\n";
    return all;
}

TEST(Report, LightingPanelPrintsTheSlidesNotation) {
    struct Case {
        const char* lang;
        std::vector<std::string> words;  // the slide's, as the panel must print them
    };
    const std::vector<Case> cases = {
        {"en",
         {"Common properties (object and light source)", "Intrinsic to the objects",
          "Properties of the surrounding light", "d direction of the light source", "light 1 (directional)"}},
        {"fr",
         {"Propriétés communes (objet et source de lumière)", "Propriétés intrinsèques aux objets",
          "Propriétés propres à la lumière environnante", "d direction de la source de lumière", "vecteurs normalisés",
          "source 1 (directionnelle)"}},
    };
    for (const Case& c : cases) {
        const Json r =
            report("lighting", {"--preset", "directional", "--lang", c.lang}, std::string("notation-") + c.lang);
        ASSERT_EQ(r.kind, Json::Kind::Object) << c.lang;
        const std::string panel = joined(r["values"]["panel_lines"]);
        std::vector<std::string> want = c.words;
        for (const char* symbol :
             {"‖n‖ = ‖d‖ = ‖v‖ = 1", "C_af = C_a · I_a", "C_df = C_d · I_d · (n • d)", "C_sf = C_s · I_s · (v • r)^α",
              "r = 2 · (n • d) n − d", "I_a = ", "I_d = ", "I_s = ", "d = −direction / ‖direction‖", "max(0, n • d)"})
            want.push_back(symbol);
        for (const std::string& w : want)
            EXPECT_NE(panel.find(w), std::string::npos) << c.lang << ": no «" << w << "» in\n" << panel;
        EXPECT_EQ(panel.find("(n.d)"), std::string::npos) << "a product written with '.'";
        // The light's parameters are labelled with the slide's « source » in French, never their raw names.
        EXPECT_EQ(panel.find("light1_"), std::string::npos) << panel;
    }
}

// --list-params labels the lights' parameters in the slide's words: « source 1 : type » and its
// I_a, I_d, I_s in French, "light 1: type" in English; the direction is the light's direction of
// travel, said so, and d is defined from it.
TEST(Report, LightingListParamsSpeaksTheSlides) {
    const std::string bin = std::string(MATHSYNTH_BIN_DIR) + "/lighting";
    const ms::test::ProcessResult fr = ms::test::runProcess({bin, "--list-params", "--lang", "fr"});
    ASSERT_EQ(fr.exitCode, 0) << fr.err;
    for (const char* w :
         {"source 1\u202f: type", "source 1\u202f: I_a", "source 4\u202f: I_s",
          "source 2\u202f: direction de la lumière (sens de propagation)",
          "d, vers la source, = −direction / ‖direction‖", "«\u202fcouleur intrinsèque de la lumière\u202f»"})
        EXPECT_NE(fr.out.find(w), std::string::npos) << "no «" << w << "» in\n" << fr.out;
    const ms::test::ProcessResult en = ms::test::runProcess({bin, "--list-params", "--lang", "en"});
    ASSERT_EQ(en.exitCode, 0) << en.err;
    for (const char* w : {"light 1: type", "light 3: I_d", "light 1: direction of the light (where it travels)",
                          "d, towards the source, = −direction / ‖direction‖"})
        EXPECT_NE(en.out.find(w), std::string::npos) << "no «" << w << "» in\n" << en.out;
}

// d is the slide's, towards the source: −direction / ‖direction‖ for a directional light; the old
// key "direction" (where the light travels) is still written, with the value it always had.
TEST(Report, LightingDirectionalLightHasTheSlidesD) {
    const Json r = report("lighting", {"--preset", "directional"}, "directional-d");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    const glm::dvec3 travel = vec3(r["params"]["light1_direction"]);
    ASSERT_TRUE(near(r["values"]["lights"][0]["direction"], {travel.x, travel.y, travel.z}, 1e-6)) << "the old key";
    const glm::dvec3 d = -travel / glm::length(travel);
    EXPECT_TRUE(near(r["values"]["lights"][0]["d"], {d.x, d.y, d.z}, 1e-6));
    EXPECT_EQ(r["values"]["lights"][0]["type"].string, "directional");
    // A point light's d depends on the point: none in the light's record, one per light at the probe.
    const Json p = report("lighting", {"--preset", "probe"}, "probe-d");
    ASSERT_EQ(p.kind, Json::Kind::Object);
    EXPECT_EQ(p["values"]["lights"][0]["d"].kind, Json::Kind::Null);
    EXPECT_EQ(p["values"]["probe"]["lights"][0]["d"].kind, Json::Kind::Array);
}

// A teacher's presets file written before the slides' notation (light1_direction, light1_I_a,
// shading's light_dir: the names are unchanged) still loads, and gives the slide's d.
TEST(Report, OldPresetsFilesStillLoad) {
    const std::string dir = ms::test::outputDir("render/report");
    {
        std::ofstream f(dir + "/old-lighting.presets");
        f << "# written with the old parameter names\n[old "
             "sun]\nlight1_type=directional\nlight1_direction=-1,-2,-1\nlight1_I_a=0.5,0.5,0.5\n";
        std::ofstream g(dir + "/old-shading.presets");
        g << "[old light]\nlight_dir=0,-1,0\nC_d=0.5,0.5,0.5\n";
    }
    const Json l =
        report("lighting", {"--presets", dir + "/old-lighting.presets", "--preset", "old sun"}, "old-presets");
    ASSERT_EQ(l.kind, Json::Kind::Object);
    const double k = 1.0 / std::sqrt(6.0);
    EXPECT_TRUE(near(l["values"]["lights"][0]["d"], {k, 2 * k, k}, 1e-6));  // −(−1, −2, −1) / √6
    EXPECT_TRUE(near(l["values"]["lights"][0]["I_a"], {0.5, 0.5, 0.5}, 1e-6));
    const Json s =
        report("shading", {"--presets", dir + "/old-shading.presets", "--preset", "old light"}, "old-presets");
    ASSERT_EQ(s.kind, Json::Kind::Object);
    EXPECT_TRUE(near(s["values"]["light"]["d"], {0, 1, 0}, 1e-6));
    EXPECT_TRUE(near(s["values"]["light"]["direction"], {0, -1, 0}, 1e-6));
}

// Beyond the slide (its one source, one C_af = C_a·I_a): with two lights each light's ambient term
// is added, C_f = Σ_k (C_a·I_a,k + C_d·I_d,k·max(0, n•d_k) + C_s·I_s,k·max(0, v•r_k)^α), written
// out here from the two lights' positions.
TEST(Report, LightingTwoLightsSumTheirTerms) {
    const Json r =
        report("lighting",
               {"--preset", "probe", "--set", "light_count=2", "--set", "light2_I_a=0.3,0.2,0.1", "--set",
                "light2_position=2,2,3", "--set", "light2_I_d=0.5,0.5,0.5", "--set", "light2_I_s=0.4,0.4,0.4"},
               "two-lights");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    const Json& pr = r["values"]["probe"];
    ASSERT_TRUE(pr["hit"].boolean);
    ASSERT_EQ(pr["lights"].items.size(), 2u);
    const Json& p = r["params"];
    const glm::dvec3 n = vec3(pr["n"]), P = vec3(pr["P"]), eye = vec3(r["camera"]["eye"]);
    const glm::dvec3 v = glm::normalize(eye - P);
    const glm::dvec3 Ca = vec3(p["C_a"]), Cd = vec3(p["C_d"]), Cs = vec3(p["C_s"]);
    const double alpha = p["alpha"].num();
    glm::dvec3 sum(0.0);
    for (int k = 1; k <= 2; ++k) {
        const std::string l = "light" + std::to_string(k) + "_";
        const glm::dvec3 d = glm::normalize(vec3(p[l + "position"]) - P);
        const double nd = glm::dot(n, d);
        const glm::dvec3 refl = 2.0 * nd * n - d;
        const glm::dvec3 ambient = Ca * vec3(p[l + "I_a"]);
        EXPECT_TRUE(near(pr["lights"][k - 1]["C_af"], {ambient.x, ambient.y, ambient.z}, 1e-5)) << "light " << k;
        sum += ambient + Cd * vec3(p[l + "I_d"]) * std::max(nd, 0.0) +
               (nd > 0 ? Cs * vec3(p[l + "I_s"]) * std::pow(std::max(glm::dot(v, refl), 0.0), alpha) : glm::dvec3(0.0));
    }
    EXPECT_TRUE(near(pr["C_f_unclamped"], {sum.x, sum.y, sum.z}, 3e-3));
    EXPECT_GT(vec3(p["light2_I_a"]).x, 0.0);  // so that the second ambient term counts
}

// ---- 3.3 shading ----------------------------------------------------------------------------
TEST(Report, ShadingTriangleLambda) {
    const Json r = report("shading", {"--preset", "triangle"}, "triangle");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    expectFrameworkKeys(r, "shading", "triangle");
    const Json& pr = r["values"]["probe"];
    ASSERT_TRUE(pr["inside"].boolean);
    const glm::dvec3 l = vec3(pr["screen_lambda"]), w = vec3(pr["w"]);
    EXPECT_NEAR(l.x + l.y + l.z, 1.0, 1e-5);
    // λi' = (λi / wi) / Σ (λj / wj).
    const glm::dvec3 q = l / w;
    const glm::dvec3 corrected = q / (q.x + q.y + q.z);
    EXPECT_TRUE(near(pr["corrected_lambda"], {corrected.x, corrected.y, corrected.z}, 1e-5));
    // Unlit Gouraud with C1 = red, C2 = green, C3 = blue: C = Σ λi'·Ci = λ' itself.
    EXPECT_TRUE(near(pr["expected"], {corrected.x, corrected.y, corrected.z}, 1e-5));
    EXPECT_TRUE(near(pr["rendered"], {corrected.x, corrected.y, corrected.z}, 3.0 / 255.0));
    EXPECT_EQ(r["values"]["mesh"]["triangles"].num(), 1);

    const Json lin = report("shading", {"--preset", "triangle-linear"}, "triangle-linear");
    ASSERT_EQ(lin.kind, Json::Kind::Object);
    const Json& pl = lin["values"]["probe"];
    const glm::dvec3 ls = vec3(pl["screen_lambda"]);
    EXPECT_TRUE(near(pl["expected"], {ls.x, ls.y, ls.z}, 1e-5));  // noperspective: the screen λ

    const Json flat = report("shading", {"--preset", "triangle-flat"}, "triangle-flat");
    ASSERT_EQ(flat.kind, Json::Kind::Object);
    EXPECT_TRUE(near(flat["values"]["probe"]["expected"], {1.0 / 3, 1.0 / 3, 1.0 / 3}, 1e-5));  // (C1 + C2 + C3) / 3
}

TEST(Report, ShadingMeshTessellation) {
    // The sphere of `segments` S has S/2 rings R: (R + 1)(S + 1) vertices, 2·S·(R − 1) triangles.
    for (const int s : {16, 64}) {
        const Json r =
            report("shading", {"--preset", s == 16 ? "three-modes" : "fine-mesh"}, "mesh" + std::to_string(s));
        ASSERT_EQ(r.kind, Json::Kind::Object);
        const Json& m = r["values"]["mesh"];
        const int rings = s / 2;
        EXPECT_EQ(m["segments"].num(), s);
        EXPECT_EQ(m["vertices"].num(), (rings + 1) * (s + 1));
        EXPECT_EQ(m["triangles"].num(), 2 * s * (rings - 1));
        EXPECT_EQ(r["values"]["panels"].items.size(), 3u);
        // Flat: the mean of the three vertex colours.
        const Json& t = r["values"]["largest_triangle"];
        const glm::dvec3 mean =
            (vec3(t["vertex_colors"][0]) + vec3(t["vertex_colors"][1]) + vec3(t["vertex_colors"][2])) / 3.0;
        EXPECT_TRUE(near(t["flat"], {mean.x, mean.y, mean.z}, 1e-5));
        EXPECT_TRUE(
            near(t["provoking"],
                 {t["vertex_colors"][2][0].num(), t["vertex_colors"][2][1].num(), t["vertex_colors"][2][2].num()}, 0));
    }
}

// The shading light's d is the slide's (−light_dir / ‖light_dir‖, old key "direction" kept), C_a is
// a colour of its own, and the `cost` preset counts the model's evaluations: Gouraud once per
// vertex sent (3 per triangle of the soup: 2·S·(R − 1) triangles), Phong once per fragment.
TEST(Report, ShadingLightAndCost) {
    const Json r = report("shading", {"--preset", "cost", "--set", "C_a=0.3,0.2,0.1"}, "cost");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    const glm::dvec3 travel = vec3(r["params"]["light_dir"]);
    const glm::dvec3 unit = travel / glm::length(travel), d = -unit;
    EXPECT_TRUE(near(r["values"]["light"]["direction"], {unit.x, unit.y, unit.z}, 1e-6));
    EXPECT_TRUE(near(r["values"]["light"]["d"], {d.x, d.y, d.z}, 1e-6));
    EXPECT_TRUE(near(r["values"]["material"]["C_a"], {0.3, 0.2, 0.1}, 1e-6)) << "C_a is not tied to C_d";
    const Json& cost = r["values"]["cost"];
    const int s = 16, rings = s / 2, triangles = 2 * s * (rings - 1);
    EXPECT_EQ(cost["triangles"].num(), triangles);
    EXPECT_EQ(cost["vertices"].num(), 3 * triangles);
    EXPECT_EQ(cost["modes"]["gouraud"]["evaluations"].num(), 3 * triangles);
    EXPECT_EQ(cost["modes"]["flat"]["evaluations"].num(), 3 * triangles);
    const Json& phong = cost["modes"]["phong"];
    EXPECT_EQ(phong["per"].string, "fragment");
    EXPECT_EQ(phong["evaluations"].num(), phong["fragments"].num());
    // At 640x360 the sphere's disc in a third of the scene holds thousands of pixels, several times
    // the 672 vertices, and never more than its panel: at most 640·360/3 fragments.
    EXPECT_GT(phong["fragments"].num(), 3.0 * 3 * triangles);
    EXPECT_LT(phong["fragments"].num(), 640.0 * 360.0 / 3.0);
    // The same sphere from the same camera in each panel: the same fragments.
    EXPECT_EQ(cost["modes"]["gouraud"]["fragments"].num(), phong["fragments"].num());
    EXPECT_FALSE(report("shading", {"--preset", "three-modes"}, "no-cost")["values"].has("cost"))
        << "counted only when asked";
}

// Shading's panel quotes the slides: what Phong interpolates, since when graphics cards do it, and d.
TEST(Report, ShadingPanelQuotesTheSlides) {
    const Json fr = report("shading", {"--lang", "fr"}, "notation-fr");
    ASSERT_EQ(fr.kind, Json::Kind::Object);
    const std::string f = joined(fr["values"]["panel_lines"]);
    for (const char* w :
         {"«\u202finterpolation des couleurs et des normales\u202f»",
          "«\u202fsur les cartes graphiques depuis 2003\u202f»", "«\u202fsur les cartes graphiques depuis 1999\u202f»",
          "«\u202fla couleur moyenne des 3 sommets\u202f»", "d = −direction / ‖direction‖", "max(0, n • d)", "C_a = "})
        EXPECT_NE(f.find(w), std::string::npos) << "no «" << w << "» in\n" << f;
    const Json en = report("shading", {"--lang", "en"}, "notation-en");
    ASSERT_EQ(en.kind, Json::Kind::Object);
    const std::string e = joined(en["values"]["panel_lines"]);
    for (const char* w : {"(on graphics cards since 2003)", "(on graphics cards since 1999)",
                          "« interpolation des couleurs et des normales »"})
        EXPECT_NE(e.find(w), std::string::npos) << "no «" << w << "» in\n" << e;
}

// The PNG metadata gains the camera: the same numbers as the report's.
TEST(Report, ScreenshotMetadataHasTheCamera) {
    const Json r = report("homogeneous", {}, "default");
    ASSERT_EQ(r.kind, Json::Kind::Object);
    EXPECT_EQ(r["preset"].kind, Json::Kind::Null);
    std::map<std::string, std::string> meta;
    for (const auto& [k, v] : ms::image::readPngText(ms::test::outputDir("render/report") + "/homogeneous-default.png"))
        meta[k] = v;
    for (const char* key : {"fovy_deg", "near", "far", "aspect"}) {
        ASSERT_TRUE(meta.count(std::string("camera.") + key)) << key;
        EXPECT_NEAR(std::stod(meta[std::string("camera.") + key]), r["camera"][key].num(),
                    1e-5 * std::fabs(r["camera"][key].num()))
            << key;
    }
    EXPECT_EQ(meta["camera.fovy_deg"], "45");
}
