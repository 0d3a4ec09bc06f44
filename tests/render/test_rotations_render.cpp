// Analytic render tests for the rotations demo: where the aircraft's nose lands on screen,
// predicted by the C++ conversions (common/math/rotations) for each representation, and
// pictures that the course says must be equal (Q and −Q, two Euler triplets, the gimbal lock).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>

#include "app/camera.hpp"
#include "math/rotations.hpp"
#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;
using namespace ms::math;

namespace {

const std::string kDemo = std::string(MATHSYNTH_BIN_DIR) + "/rotations";
constexpr glm::ivec2 kSize{960, 540};
constexpr float kBodyScale = 1.5f;                   // demos/04_rotations: the aircraft's scale
const glm::vec3 kNoseCentre{0.88f * kBodyScale, 0, 0};  // the yellow nose box, in the body frame

const test::FixedCamera kCamera{40.0f, 20.0f, 9.5f, glm::vec3(0.0f)};

// The demo draws the course frame with k up: GL = (x, z, −y).
glm::vec3 toGl(const glm::vec3& c) { return {c.x, c.z, -c.y}; }

glm::ivec2 pixelOf(const glm::vec3& course) { return kCamera.pixelOf(toGl(course), kSize); }

std::string vec(const glm::vec3& v) {
    return std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z);
}
float degToRad(float d) { return d * 3.14159265f / 180.0f; }

image::Image render(const std::string& name, std::vector<std::string> args, const std::string& backend = "egl") {
    const auto cam = kCamera.args();
    args.insert(args.end(), cam.begin(), cam.end());
    for (const char* a : {"--set", "show_gimbal=false", "--set", "show_axis=false"}) args.emplace_back(a);
    return test::renderDemo(kDemo, backend, args, test::outputDir("render/rotations") + "/" + name + ".png", kSize);
}

// The nose is yellow (1, 0.8, 0.2) under a head-light: whatever the shading, g/r ≈ 0.8, b/r ≈ 0.2.
::testing::AssertionResult noseAt(const image::Image& img, glm::ivec2 px) {
    if (img.width == 0) return ::testing::AssertionFailure() << "no image";
    const auto m = image::patchMedian(img, px.x, px.y, 1);
    const float r = float(m[0]), g = float(m[1]), b = float(m[2]);
    if (r > 60.0f && std::fabs(g / r - 0.8f) < 0.1f && b / r < 0.35f) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "pixel (" << px.x << ", " << px.y
                                         << "): expected the yellow nose (g/r 0.8, b/r 0.2), saw (" << m[0] << ", "
                                         << m[1] << ", " << m[2] << ")";
}

// The nose must face the camera for the probe to see it (not a property of the demo: of the test).
bool facesCamera(const glm::mat3& r) {
    const glm::vec3 eyeDir = glm::normalize(kCamera.camera().eye());
    return glm::dot(toGl(r * glm::vec3(1, 0, 0)), eyeDir) > 0.4f;
}

// One body drawn from two equal rotations computed along different float paths (Q and -Q, two
// Euler triplets): a lone edge pixel may round the other way (LLVM 19 flips one by 46/255), so
// here only a cluster of differing pixels fails; a wrong rotation moves thousands.
::testing::AssertionResult same(const image::Image& a, const image::Image& b) {
    image::CompareOptions opt;
    opt.largeDifference = 255;
    const image::CompareResult c = image::compare(a, b, opt);
    if (c.pass) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << c.summary();
}

}  // namespace

// Each representation, edited on its own, puts the nose where GLM (the independent oracle)
// says that rotation sends it: glm::rotate products for Euler angles and axis-angle,
// glm::mat3_cast for the quaternion; never the demo's own conversions.
TEST(RotationsRender, NoseLandsWhereEachRepresentationSendsIt) {
    const glm::vec3 eulerDeg(-50, -20, 30);
    auto rot = [](float deg, const glm::vec3& axis) {
        return glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(deg), axis));
    };
    const glm::vec3 kI(1, 0, 0), kJ(0, 1, 0), kK(0, 0, 1);
    // intrinsic Z-Y-X (yaw, pitch, roll): R = R_k(γ)·R_j(β)·R_i(α), the later rotations about the moved axes
    const glm::mat3 rEuler = rot(eulerDeg.x, kK) * rot(eulerDeg.y, kJ) * rot(eulerDeg.z, kI);
    ASSERT_TRUE(facesCamera(rEuler));
    const image::Image euler = render("nose-euler", {"--set", "edit=euler", "--set", "euler_deg=" + vec(eulerDeg)});
    EXPECT_TRUE(noseAt(euler, pixelOf(rEuler * kNoseCentre)));

    const AxisAngle aa{glm::normalize(glm::vec3(0.3f, 0.4f, -0.85f)), degToRad(60.0f)};
    const glm::mat3 rAxis = glm::mat3(glm::rotate(glm::mat4(1.0f), aa.angleRad, aa.axis));
    ASSERT_TRUE(facesCamera(rAxis));
    const image::Image axis = render(
        "nose-axis-angle", {"--set", "edit=axis_angle", "--set", "axis=" + vec(aa.axis), "--set", "angle_deg=60"});
    EXPECT_TRUE(noseAt(axis, pixelOf(rAxis * kNoseCentre)));

    const glm::quat q =
        eulerToQuat(glm::radians(glm::vec3(-35, -10, -40)), {EulerSequence::XYZ, EulerFrame::Extrinsic});
    ASSERT_TRUE(facesCamera(glm::mat3_cast(q)));
    const image::Image quat = render("nose-quaternion", {"--set", "edit=quaternion", "--set",
                                                         "quat=" + std::to_string(q.w) + "," + std::to_string(q.x) +
                                                             "," + std::to_string(q.y) + "," + std::to_string(q.z)});
    EXPECT_TRUE(noseAt(quat, pixelOf(glm::mat3_cast(q) * kNoseCentre)));

    // the matrix is typed in row by row: any rotation will do, here Z-X-Z Euler built with GLM
    const glm::mat3 rMat = rot(-65.0f, kK) * rot(40.0f, kI) * rot(-20.0f, kK);
    ASSERT_TRUE(facesCamera(rMat));
    std::vector<std::string> rows = {"--set", "edit=matrix"};
    for (int row = 0; row < 3; ++row)
        rows.insert(rows.end(), {"--set", "matrix_row" + std::to_string(row + 1) + "=" +
                                              vec({rMat[0][row], rMat[1][row], rMat[2][row]})});
    const image::Image mat = render("nose-matrix", rows);
    EXPECT_TRUE(noseAt(mat, pixelOf(rMat * kNoseCentre)));

    // The probe can fail: where the Euler case put the nose, the axis-angle case has none.
    ASSERT_GT(glm::distance(glm::vec2(pixelOf(rEuler * kNoseCentre)), glm::vec2(pixelOf(rAxis * kNoseCentre))), 20.0f);
    EXPECT_FALSE(noseAt(axis, pixelOf(rEuler * kNoseCentre)));
}

// Q and −Q: one rotation, one picture, on both backends.
TEST(RotationsRender, QAndMinusQDrawTheSameBody) {
    const glm::quat q = quatNormalize(glm::quat(0.8f, 0.2f, -0.4f, -0.4f));
    auto arg = [](const glm::quat& v) {
        return "quat=" + std::to_string(v.w) + "," + std::to_string(v.x) + "," + std::to_string(v.y) + "," +
               std::to_string(v.z);
    };
    for (const char* backend : {"egl", "osmesa"}) {
        if (std::string(backend) == "osmesa" && !MATHSYNTH_HAVE_OSMESA) continue;
        const image::Image plus =
            render(std::string("q-") + backend, {"--set", "edit=quaternion", "--set", arg(q)}, backend);
        const image::Image minus =
            render(std::string("minus-q-") + backend,
                   {"--set", "edit=quaternion", "--set", arg(glm::quat(-q.w, -q.x, -q.y, -q.z))}, backend);
        EXPECT_TRUE(same(plus, minus)) << backend;
    }
}

// (θ1, θ2, θ3) and (θ1 + π, π − θ2, θ3 + π): one matrix, one picture; extrinsic Z-Y-X is intrinsic X-Y-Z reversed.
TEST(RotationsRender, TwoEulerTripletsDrawTheSameBody) {
    const glm::vec3 e(30, 20, 10);
    const glm::vec3 alt = glm::degrees(alternativeEuler(glm::radians(e), EulerSequence::ZYX));
    const image::Image a = render("triplet-a", {"--set", "euler_deg=" + vec(e)});
    const image::Image b = render("triplet-b", {"--set", "euler_deg=" + vec(alt)});
    EXPECT_TRUE(same(a, b));
    const image::Image ex = render("extrinsic", {"--set", "frame=extrinsic", "--set", "euler_deg=" + vec(e)});
    const image::Image in =
        render("intrinsic-xyz", {"--set", "convention=xyz", "--set", "euler_deg=" + vec({e.z, e.y, e.x})});
    EXPECT_FALSE(same(a, ex));  // the same numbers about the fixed axes: another rotation
    EXPECT_TRUE(same(ex, in));
}

// At the lock, moving θ1 by δ or θ3 by −δ draws the same body; away from it, two different bodies.
TEST(RotationsRender, AtTheLockTheFirstAndThirdAnglesMoveTheBodyAlike) {
    const float d = 25.0f;
    for (float pitch : {90.0f, 30.0f}) {
        const glm::vec3 first(30 + d, pitch, 10), third(30, pitch, 10 - d);
        const EulerConvention zyx{EulerSequence::ZYX, EulerFrame::Intrinsic};
        const bool lock = atGimbalLock(glm::radians(glm::vec3(30, pitch, 10)), zyx);
        const image::Image a = render("first-" + std::to_string(int(pitch)), {"--set", "euler_deg=" + vec(first)});
        const image::Image b = render("third-" + std::to_string(int(pitch)), {"--set", "euler_deg=" + vec(third)});
        if (lock) EXPECT_TRUE(same(a, b)) << "pitch " << pitch;
        else EXPECT_FALSE(same(a, b)) << "pitch " << pitch;
        EXPECT_EQ(lock, pitch == 90.0f);
    }
}

// The panel's cache draws again only the bands of rows whose triangles changed (ui/ui_layer.cpp).
// While the interpolation plays, the panel's numbers change every frame: the twelfth frame of a
// run that played from t = 0 (its panel redrawn band by band eleven times) is the picture of a
// single frame at t = 11/60 s (its panel drawn whole), byte for byte; and not the one at 12/60 s
// (the test can tell two moments apart).
TEST(RotationsRender, APanelRedrawnInPartsIsThePanelDrawnWhole) {
    const std::string out = test::outputDir("render/rotations");
    const std::vector<std::string> playing = {"--preset", "interpolate_all", "--set", "play=true"};
    auto with = [&](std::vector<std::string> more) {
        more.insert(more.begin(), playing.begin(), playing.end());
        return more;
    };
    const image::Image played =
        test::renderDemo(kDemo, "egl", with({"--frames", "12"}), out + "/panel-played.png", kSize);
    const image::Image whole =
        test::renderDemo(kDemo, "egl", with({"--time", "0.18333333"}), out + "/panel-whole.png", kSize);
    const image::Image later = test::renderDemo(kDemo, "egl", with({"--time", "0.2"}), out + "/panel-later.png", kSize);
    ASSERT_EQ(played.rgba.size(), whole.rgba.size());
    ASSERT_FALSE(played.rgba.empty());
    EXPECT_TRUE(played.rgba == whole.rgba) << same(played, whole).message();
    EXPECT_FALSE(played.rgba == later.rgba);
}
