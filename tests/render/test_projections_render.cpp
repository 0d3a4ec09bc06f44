// Analytic render tests for the projections demo (chapter 1.3): what OpenGL draws in the image
// view lands where the seed's formulas say, and its depth buffer holds the NDC depth mapping
// written out in common/math/projections.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <string>

#include "math/projections.hpp"
#include "math/transforms.hpp"
#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;
namespace mm = ms::math;

namespace {

const std::string kDemo = std::string(MATHSYNTH_BIN_DIR) + "/projections";
constexpr glm::ivec2 kSize{1280, 720};
// --no-ui: the scene takes the whole frame, the image view is its right half.
constexpr glm::ivec4 kImageViewport{640, 0, 640, 720};
constexpr float kImageAspect = 640.0f / 720.0f;
constexpr glm::vec3 kProbeColor{1.0f, 0.25f, 0.85f};   // the demo's p
constexpr glm::vec3 kImageClear{0.16f, 0.17f, 0.2f};   // the image view's background

// The demo's parameters that place things, with the demo's defaults.
struct ViewSetup {
    float f = 1.0f, fovyDeg = 60.0f, zNear = 0.1f, zFar = 40.0f, orthoWidth = 5.0f, blend = 0.0f, tiltDeg = 15.0f;
    glm::vec3 probe{0.6f, 0.4f, 4.0f};
    bool orthographic = false, showDepth = false;

    float t() const { return orthographic ? 1.0f : blend; }
    std::vector<std::string> args() const {
        auto n = [](float v) { return std::to_string(v); };
        return {"--no-ui", "--set", "f=" + n(f), "--set", "fovy=" + n(fovyDeg), "--set", "near=" + n(zNear),
                "--set", "far=" + n(zFar), "--set", "ortho_width=" + n(orthoWidth), "--set", "blend=" + n(blend),
                "--set", "tilt=" + n(tiltDeg), "--set", "probe=" + n(probe.x) + "," + n(probe.y) + "," + n(probe.z),
                "--set", std::string("orthographic=") + (orthographic ? "true" : "false"),
                "--set", std::string("show_depth=") + (showDepth ? "true" : "false")};
    }
};

image::Image render(const std::string& name, const std::vector<std::string>& args, const std::string& backend = "egl") {
    return test::renderDemo(kDemo, backend, args, test::outputDir("render/projections") + "/" + name + ".png", kSize);
}

// NDC of the image view -> framebuffer pixel (top-left origin).
glm::ivec2 pixelOfNdc(glm::vec2 ndc) {
    const glm::ivec4 vp = kImageViewport;
    return glm::ivec2(
        glm::round(glm::vec2(vp.x + (ndc.x * 0.5f + 0.5f) * vp.z, kSize.y - (vp.y + (ndc.y * 0.5f + 0.5f) * vp.w))));
}

// Where the seed puts p: the (blended) seed matrix, divided by w, then the picture window
// on z = f scaled to [-1, 1] (x flipped: seen from the eye, i points left).
glm::vec2 seedNdc(const ViewSetup& s) {
    const float t = s.t();
    const glm::mat4 m = mm::blendProjection(mm::seedPerspective(s.f).matrix, mm::seedOrthographic(s.f).matrix, t);
    const mm::Projected image = mm::projectPoint(m, s.probe);
    EXPECT_EQ(image.status, mm::ProjectionCase::Ok);
    const float perspHalfH = s.f * std::tan(0.5f * glm::radians(s.fovyDeg));
    const float halfH = mm::blendHalfExtent(perspHalfH, 0.5f * s.orthoWidth / kImageAspect, t);
    const float halfW = mm::blendHalfExtent(perspHalfH * kImageAspect, 0.5f * s.orthoWidth, t);
    return {-image.posProjected.x / halfW, image.posProjected.y / halfH};
}

// The probe is a head-lit sphere: at the pixel of its centre the surface faces the eye, so the
// gizmo shader's factor is 0.35 + 0.65·cos(angle between k and the ray to the eye).
// The sphere is tessellated (24 x 12): its interpolated normals miss the true one by a few
// degrees, hence kSphereTolerance /255 instead of the usual 3.
constexpr int kSphereTolerance = 6;
glm::vec3 probeColorSeenFromEye(const ViewSetup& s) {
    const float t = s.t();
    float eyeBack = 0.0f;
    float facing = 1.0f;  // orthographic: every ray is parallel to k
    if (mm::seedBlendEyeBack(s.f, t, &eyeBack)) {
        const glm::vec3 toEye = glm::vec3(0.0f, 0.0f, -eyeBack) - s.probe;
        facing = std::fabs(toEye.z) / glm::length(toEye);
    }
    return kProbeColor * (0.35f + 0.65f * facing);
}

// The world point of the ground y = -1 written in the eye's frame (tilted by α about i).
glm::vec3 groundInEye(const ViewSetup& s, float x, float z) {
    const glm::mat4 eyeFromWorld = glm::transpose(mm::rotationI(glm::radians(s.tiltDeg)));
    return glm::vec3(eyeFromWorld * glm::vec4(x, -1.0f, z, 1.0f));
}

glm::vec2 ndcOf(const ViewSetup& s, const glm::vec3& pEye) {
    const mm::FlaggedMatrix m =
        mm::imageViewMatrix({s.f, glm::radians(s.fovyDeg), kImageAspect, s.zNear, s.zFar, s.orthoWidth, s.t()});
    EXPECT_TRUE(m.ok());
    return glm::vec2(mm::projectPoint(m.matrix, pEye).posProjected);
}

}  // namespace

// (x, y, z) -> (f·x/z, f·y/z, f): the probe is drawn where the seed's perspective sends it.
TEST(ProjectionsRender, ProbeLandsWhereTheSeedPerspectiveSays) {
    const ViewSetup cases[] = {
        {},
        {.f = 2.0f, .fovyDeg = 40.0f, .probe = {-0.5f, 0.2f, 3.0f}},
        {.f = 0.5f, .fovyDeg = 90.0f, .tiltDeg = 0.0f, .probe = {0.3f, -0.4f, 6.0f}},
    };
    int n = 0;
    for (const ViewSetup& s : cases) {
        const image::Image img = render("probe-" + std::to_string(n++), s.args());
        EXPECT_TRUE(test::pixelNear(img, pixelOfNdc(seedNdc(s)), probeColorSeenFromEye(s), kSphereTolerance, 1))
            << "f = " << s.f << ", fovy = " << s.fovyDeg << ", p = (" << s.probe.x << ", " << s.probe.y << ", "
            << s.probe.z << ")";
    }
}

// The blend and the orthographic end: the image is the blended seed matrix's, in the blended window.
TEST(ProjectionsRender, ProbeLandsWhereTheBlendAndTheOrthographicSay) {
    ViewSetup half;
    half.blend = 0.5f;
    half.probe = {0.8f, 0.5f, 5.0f};
    ViewSetup ortho;
    ortho.orthographic = true;
    ortho.probe = {-0.9f, 0.6f, 3.0f};  // above the ground once tilted (y_world = -0.2)
    for (const ViewSetup& s : {half, ortho}) {
        const image::Image img = render(std::string("blend-") + (s.orthographic ? "ortho" : "half"), s.args());
        EXPECT_TRUE(test::pixelNear(img, pixelOfNdc(seedNdc(s)), probeColorSeenFromEye(s), kSphereTolerance, 1))
            << "t = " << s.t();
    }
}

// Same image on the other headless backend.
TEST(ProjectionsRender, ProbeLandsTheSameOnOsMesa) {
    if (!MATHSYNTH_HAVE_OSMESA) GTEST_SKIP() << "OSMesa not built";
    const ViewSetup s;
    const image::Image img = render("probe-osmesa", s.args(), "osmesa");
    EXPECT_TRUE(test::pixelNear(img, pixelOfNdc(seedNdc(s)), probeColorSeenFromEye(s), kSphereTolerance, 1));
}

// show_depth writes gl_FragCoord.z = (z_ndc + 1)/2: on the ground it equals the perspective
// mapping z_ndc = (far+near)/(far-near) - 2·far·near/((far-near)·d), d the distance along k.
TEST(ProjectionsRender, DepthBufferHoldsThePerspectiveMapping) {
    ViewSetup s;
    s.showDepth = true;
    s.zNear = 0.5f;
    const image::Image img = render("depth-perspective", s.args());
    float last = -1.0f;
    for (float z : {2.5f, 4.0f, 9.0f}) {  // bare ground, between the rails and the boxes
        const glm::vec3 pEye = groundInEye(s, -1.0f, z);
        const mm::Depth d = mm::depthPerspective(pEye.z, s.zNear, s.zFar);
        ASSERT_EQ(d.status, mm::ProjectionCase::Ok);
        EXPECT_TRUE(test::pixelNear(img, pixelOfNdc(ndcOf(s, pEye)), glm::vec3(d.window), 3, 1))
            << "ground at z = " << z;
        EXPECT_GT(d.window, last);
        last = d.window;
    }
}

// Orthographic depth is linear in the distance: z_ndc = (2·d - (far+near)) / (far-near).
TEST(ProjectionsRender, DepthBufferIsLinearInOrthographic) {
    ViewSetup s;
    s.showDepth = true;
    s.orthographic = true;
    s.zNear = 0.5f;
    s.zFar = 20.0f;
    const image::Image img = render("depth-ortho", s.args());
    for (float z : {2.0f, 4.0f, 8.0f}) {
        const glm::vec3 pEye = groundInEye(s, -1.0f, z);
        const mm::Depth d = mm::depthOrtho(pEye.z, s.zNear, s.zFar);
        ASSERT_EQ(d.status, mm::ProjectionCase::Ok);
        EXPECT_TRUE(test::pixelNear(img, pixelOfNdc(ndcOf(s, pEye)), glm::vec3(d.window), 3, 1))
            << "ground at z = " << z;
    }
}

// w < 0: dividing anyway would put p's image here, flipped through the eye; OpenGL clips it.
TEST(ProjectionsRender, PointBehindTheEyeIsNotDrawn) {
    ViewSetup s;
    s.probe = {0.6f, 0.4f, -2.0f};
    const mm::FlaggedMatrix m =
        mm::imageViewMatrix({s.f, glm::radians(s.fovyDeg), kImageAspect, s.zNear, s.zFar, s.orthoWidth, 0.0f});
    const mm::Projected q = mm::projectPoint(m.matrix, s.probe);
    ASSERT_EQ(q.status, mm::ProjectionCase::BehindEye);
    ASSERT_TRUE(q.divided);
    ASSERT_LT(std::fabs(q.posProjected.x), 1.0f);  // the ghost would be inside the picture
    ASSERT_LT(std::fabs(q.posProjected.y), 1.0f);
    const image::Image img = render("behind-eye", s.args());
    const glm::ivec2 px = pixelOfNdc(glm::vec2(q.posProjected));
    EXPECT_FALSE(test::pixelNear(img, px, kProbeColor, 40, 1)) << "a ghost of p was drawn at " << px.x << ", " << px.y;
}

// The hard cases of the matrices: no picture (only the explanation), no crash, no NaN on screen.
TEST(ProjectionsRender, FlaggedCamerasDrawNoImage) {
    for (const char* preset : {"negative-f", "f-zero", "near-after-far"}) {
        const image::Image img = render(std::string("flagged-") + preset, {"--no-ui", "--preset", preset});
        ASSERT_GT(img.width, 0) << preset;
        for (glm::vec2 ndc : {glm::vec2(0.5f, -0.6f), glm::vec2(-0.5f, -0.8f), glm::vec2(0.6f, 0.6f)})
            EXPECT_TRUE(test::pixelNear(img, pixelOfNdc(ndc), kImageClear, 3, 1)) << preset;
    }
}
