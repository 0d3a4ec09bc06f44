// Analytic render tests for the transforms demo: points of the F drawn by
// shaders/02_transforms/transforms.vert land where ms::math::compose sends them, with the
// shade its transformed normal gives (transforms.frag), on the pixels the camera predicts.
#include <gtest/gtest.h>

#include <cmath>

#include "app/camera.hpp"
#include "geometry/mesh_data.hpp"
#include "math/homogeneous.hpp"
#include "math/transforms.hpp"
#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;

namespace {

const std::string kDemo = std::string(MATHSYNTH_BIN_DIR) + "/transforms";
constexpr glm::ivec2 kSize{1280, 720};
// The demo's light d (transforms.cpp, kLightDir) and its q marker colour (kColorQ).
const glm::vec3 kLightDir = glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f));
const glm::vec3 kColorQ{0.35f, 1.0f, 0.4f};

const test::FixedCamera kCamera{25.0f, 15.0f, 9.0f, {0.5f, 1.0f, 0.0f}};

std::vector<std::string> fixedArgs() {
    std::vector<std::string> args = kCamera.args();
    for (const char* a : {"--set", "original=false", "--set", "ghost=false"}) args.emplace_back(a);
    return args;
}

glm::ivec2 pixelOf(const glm::vec3& p) { return kCamera.pixelOf(p, kSize); }

image::Image render(const std::string& name, std::vector<std::string> args, const std::string& backend = "egl") {
    const auto fixed = fixedArgs();
    args.insert(args.end(), fixed.begin(), fixed.end());
    return test::renderDemo(kDemo, backend, args, test::outputDir("render/transforms") + "/" + name + ".png", kSize);
}

// The colour geometry::makeCube gives the face with outward normal `n` (the F is built from cubes).
glm::vec3 faceColor(const glm::vec3& n) {
    for (const auto& v : geometry::makeCube().vertices)
        if (glm::length(v.normal - n) < 1e-5f) return v.color;
    ADD_FAILURE() << "no cube face with normal (" << n.x << ", " << n.y << ", " << n.z << ")";
    return glm::vec3(0.0f);
}

// transforms.frag: ambient 0.4·C plus two-sided diffuse 0.6·C·|n·d|, n the transformed normal.
glm::vec3 shaded(const glm::vec3& color, const glm::mat4& m, const glm::vec3& normal) {
    const glm::vec3 n =
        glm::normalize(glm::transpose(glm::inverse(glm::mat3(m))) * normal);  // oracle: inverse transpose
    return color * (0.4f + 0.6f * std::fabs(glm::dot(n, kLightDir)));
}

glm::vec3 transformed(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(math::apply(m, glm::vec4(p, 1.0f))); }

}  // namespace

// M = T: the front face of the F's stem is drawn at T·p, with its unchanged shade, on both backends.
TEST(TransformsRender, TranslatedFaceLandsAtTp) {
    const glm::mat4 m = math::translation({1.0f, 0.5f, -0.5f});
    const glm::vec3 p{0.2f, 0.6f, 0.4f};  // on the stem's front face (z = 0.4, normal +z)
    const glm::vec3 want = shaded(faceColor({0, 0, 1}), m, {0, 0, 1});
    for (const char* backend : {"egl", "osmesa"}) {
        if (std::string(backend) == "osmesa" && !MATHSYNTH_HAVE_OSMESA) continue;
        const image::Image img = render(std::string("translation-") + backend,
                                        {"--set", "step1=T", "--set", "step2=-", "--set", "step3=-", "--set", "t_x=1",
                                         "--set", "t_y=0.5", "--set", "t_z=-0.5"},
                                        backend);
        EXPECT_TRUE(test::pixelNear(img, pixelOf(transformed(m, p)), want)) << backend;
        EXPECT_FALSE(test::pixelNear(img, pixelOf(p), want, 12))
            << backend << ": the F should have left its original place";
    }
}

// M = R_k(γ)·H with an anisotropic H: the end face of the top bar lands at M·p and is shaded
// with the normal the inverse transpose gives (the demo uses the cofactor matrix).
TEST(TransformsRender, RotatedDilatedFaceHasTheTransformedNormal) {
    const glm::mat4 m = math::compose({math::rotationStep(math::Axis::K, 30.0f), math::scaleStep({1.2f, 0.8f, 1.0f})});
    const glm::vec3 p{1.4f, 1.8f, 0.2f};  // centre of the top bar's +x end face
    const image::Image img =
        render("rk-h", {"--set", "step1=Rk", "--set", "step2=H", "--set", "step3=-", "--set", "gamma=30", "--set",
                        "uniform=false", "--set", "h_x=1.2", "--set", "h_y=0.8", "--set", "h_z=1"});
    const glm::vec3 want = shaded(faceColor({1, 0, 0}), m, {1, 0, 0});
    EXPECT_TRUE(test::pixelNear(img, pixelOf(transformed(m, p)), want, 3, 1));
}

// The normal matrix: M = H·R_k(45°) with h = (2, 0.5, 1), so the rotated normal
// of the top bar's top face, R_k·j = (−s, s, 0), is not along an axis when H dilates it. The
// shade comes from glm::inverseTranspose; a shader that maps normals by mat3(M) shades this
// face 0.52·C instead of 0.81·C.
TEST(TransformsRender, DilatedRotatedNormalUsesTheInverseTranspose) {
    const test::FixedCamera top{25.0f, 60.0f, 9.0f, {0.0f, 1.0f, 0.0f}};  // from above: the top face is wide
    const glm::mat4 m = math::compose({math::scaleStep({2.0f, 0.5f, 1.0f}), math::rotationStep(math::Axis::K, 45.0f)});
    const glm::vec3 p{0.9f, 2.0f, 0.2f};  // centre of the top bar's +y face
    std::vector<std::string> args = {"--set", "step1=H", "--set", "step2=Rk", "--set", "step3=-", "--set", "gamma=45",
                                     "--set", "uniform=false", "--set", "h_x=2", "--set", "h_y=0.5", "--set", "h_z=1",
                                     "--set", "original=false", "--set", "ghost=false", "--set", "p=0,0,0"};
    const auto cam = top.args();
    args.insert(args.end(), cam.begin(), cam.end());
    const glm::vec3 color = faceColor({0, 1, 0});
    const glm::vec3 want = shaded(color, m, {0, 1, 0});
    const glm::vec3 nWrong = glm::normalize(glm::mat3(m) * glm::vec3(0, 1, 0));
    const glm::vec3 wrong = color * (0.4f + 0.6f * std::fabs(glm::dot(nWrong, kLightDir)));
    ASSERT_GT(glm::length(want - wrong), 0.1f) << "the probe must tell M^-T·n from M·n";
    for (const char* backend : {"egl", "osmesa"}) {
        if (std::string(backend) == "osmesa" && !MATHSYNTH_HAVE_OSMESA) continue;
        const image::Image img = test::renderDemo(
            kDemo, backend, args, test::outputDir("render/transforms") + "/normal-" + backend + ".png", kSize);
        EXPECT_TRUE(test::pixelNear(img, top.pixelOf(transformed(m, p), kSize), want, 3, 1)) << backend;
    }
}

// h_x = −1: the top bar now points to −x; its front face is still lit (two-sided), and the
// place where it was is empty.
TEST(TransformsRender, MirrorSendsTheTopBarToTheOtherSide) {
    const glm::mat4 m = math::homothety({-1.0f, 1.0f, 1.0f});
    ASSERT_TRUE(math::classifyScale({-1.0f, 1.0f, 1.0f}).mirror);
    const glm::vec3 p{1.1f, 1.8f, 0.4f};  // on the top bar's front face
    const image::Image img = render("mirror", {"--set", "step1=H", "--set", "step2=-", "--set", "step3=-", "--set",
                                               "uniform=false", "--set", "h_x=-1", "--set", "h_y=1", "--set", "h_z=1"});
    const glm::vec3 want = shaded(faceColor({0, 0, 1}), m, {0, 0, 1});
    EXPECT_TRUE(test::pixelNear(img, pixelOf(transformed(m, p)), want));
    EXPECT_FALSE(test::pixelNear(img, pixelOf(p), want, 12)) << "the unmirrored top bar is still drawn";
}

// The probe's q marker sits at q = T·R_k(γ)·H·p, the last point of the step-by-step trace.
// It is a head-lit gizmo sphere (gizmo.frag: 0.35 + 0.65·|n_z| in view space); on the ray
// through its centre the visible normal points back along that ray.
TEST(TransformsRender, ProbeMarkerLandsAtQ) {
    const std::vector<math::Step> steps = {math::translationStep({1.5f, 0.0f, 0.5f}),
                                           math::rotationStep(math::Axis::K, 30.0f), math::scaleStep(glm::vec3(1.2f))};
    const glm::vec3 p{1.4f, 2.0f, 0.4f};
    const std::vector<glm::vec4> trace = math::applyStepByStep(steps, glm::vec4(p, 1.0f));
    const glm::vec3 q(trace.back());
    const glm::vec3 viaProduct = transformed(math::compose(steps), p);
    ASSERT_LT(glm::length(q - viaProduct), 1e-5f);
    const image::Image img =
        render("probe", {"--set",   "step1=T",      "--set", "step2=Rk", "--set",   "step3=H",    "--set",
                         "t_x=1.5", "--set",        "t_y=0", "--set",    "t_z=0.5", "--set",      "gamma=30",
                         "--set",   "uniform=true", "--set", "h_x=1.2",  "--set",   "p=1.4,2,0.4"});
    const glm::vec3 centreView(kCamera.camera().view() * glm::vec4(q, 1.0f));
    const float facing = std::fabs(centreView.z) / glm::length(centreView);
    EXPECT_TRUE(test::pixelNear(img, pixelOf(q), kColorQ * (0.35f + 0.65f * facing), 3, 1));
}

// Reordering the same steps moves the F: T·R_k differs from R_k·T at a probed face point.
TEST(TransformsRender, OrderOfTheStepsMovesTheObject) {
    const std::vector<math::Step> tr = {math::translationStep({2.0f, 0.0f, 0.0f}),
                                        math::rotationStep(math::Axis::K, 90.0f)};
    const glm::vec3 p{0.2f, 0.6f, 0.4f};  // stem, front face
    const std::vector<std::string> values = {"--set", "t_x=2", "--set", "t_y=0", "--set", "t_z=0", "--set", "gamma=90"};
    for (const auto& steps : {tr, math::reversed(tr)}) {
        const bool translateFirst = steps.front().kind == math::StepKind::Translation;
        std::vector<std::string> args = {"--set", translateFirst ? "step1=T" : "step1=Rk",
                                         "--set", translateFirst ? "step2=Rk" : "step2=T",
                                         "--set", "step3=-"};
        args.insert(args.end(), values.begin(), values.end());
        const glm::mat4 m = math::compose(steps);
        const image::Image img = render(translateFirst ? "t-rk" : "rk-t", args);
        EXPECT_TRUE(test::pixelNear(img, pixelOf(transformed(m, p)), shaded(faceColor({0, 0, 1}), m, {0, 0, 1})))
            << math::productLabel(steps);
    }
}
