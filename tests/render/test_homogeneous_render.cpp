// Analytic render tests for the homogeneous demo: the GPU's division by w
// (shaders/01_homogeneous/homogeneous.vert) against the C++ normalisation
// (common/math/homogeneous), through rendered pixels.
#include <gtest/gtest.h>

#include "math/homogeneous.hpp"
#include "math/rows.hpp"
#include "process.hpp"
#include "render_check.hpp"
#include "test_config.hpp"

using namespace ms;

namespace {

const std::string kDemo = std::string(MATHSYNTH_BIN_DIR) + "/homogeneous";
constexpr glm::ivec2 kSize{1280, 720};

// A camera the test fixes on the command line, so it knows where points land.
const test::FixedCamera kCamera{30.0f, 20.0f, 12.0f, {0.0f, 1.0f, 0.0f}};

glm::ivec2 pixelOf(const glm::vec3& p) { return kCamera.pixelOf(p, kSize); }

image::Image render(const std::string& name, std::vector<std::string> args, const std::string& backend = "egl") {
    const auto cam = kCamera.args();
    args.insert(args.end(), cam.begin(), cam.end());
    return test::renderDemo(kDemo, backend, args, test::outputDir("render/homogeneous") + "/" + name + ".png", kSize);
}

const glm::vec3 kGpuYellow{1.0f, 1.0f, 0.2f};

}  // namespace

// (2, 4, 6, 2) handed to the GPU as it is lands where C++ puts (1, 2, 3).
TEST(HomogeneousRender, GpuDivisionMatchesCppNormalisation) {
    const glm::vec4 a{2, 4, 6, 2};
    const glm::vec3 expected = math::toCartesian(a).point;
    ASSERT_EQ(expected, glm::vec3(1, 2, 3));
    const image::Image img =
        render("seed", {"--set", "x_A=2", "--set", "y_A=4", "--set", "z_A=6", "--set", "w_A=2", "--set", "k=1"});
    EXPECT_TRUE(test::pixelNear(img, pixelOf(expected), kGpuYellow, 3, 1));
}

// Every representative k·A lands on the same pixel: A ≡ k·A.
TEST(HomogeneousRender, EveryRepresentativeLandsOnOnePixel) {
    const glm::vec3 expected = math::toCartesian({1, 2, -1, 1}).point;
    for (const char* k : {"0.25", "1", "3"}) {
        const image::Image img = render(std::string("k") + k, {"--set", "x_A=1", "--set", "y_A=2", "--set", "z_A=-1",
                                                               "--set", "w_A=1", "--set", std::string("k=") + k});
        EXPECT_TRUE(test::pixelNear(img, pixelOf(expected), kGpuYellow, 3, 1)) << "k = " << k;
    }
}

// A representative with w < 0 (GL would clip it) is still drawn at the same point, on both backends.
TEST(HomogeneousRender, NegativeWRepresentative) {
    const glm::vec4 a{-3, -1, -2, -1};
    const glm::vec3 expected = math::toCartesian(a).point;  // (3, 1, 2)
    for (const char* backend : {"egl", "osmesa"}) {
        if (std::string(backend) == "osmesa" && !MATHSYNTH_HAVE_OSMESA) continue;
        const image::Image img = render(
            std::string("negw-") + backend,
            {"--set", "x_A=-3", "--set", "y_A=-1", "--set", "z_A=-2", "--set", "w_A=-1", "--set", "k=1"}, backend);
        EXPECT_TRUE(test::pixelNear(img, pixelOf(expected), kGpuYellow, 3, 1)) << backend;
    }
}

// q = T·p: the translated point is drawn where the slide's matrix sends it.
TEST(HomogeneousRender, TranslatedPointLandsAtTp) {
    const glm::mat4 t = math::mat4FromRows(1, 0, 0, 2, 0, 1, 0, -1, 0, 0, 1, 0, 0, 0, 0, 1);
    const glm::vec3 q = math::toCartesian(math::apply(t, {1, 2, 3, 1})).point;  // (3, 1, 3)
    const image::Image img = render("translate", {"--preset", "translate-point"});
    // The q marker is a head-lit sphere: at its centre the shading factor is 1.
    EXPECT_TRUE(test::pixelNear(img, pixelOf(q), {0.35f, 1.0f, 0.4f}, 3, 1));
}

// w = 0: no point is drawn at a finite place, and no NaN reaches the screen (the run succeeds).
TEST(HomogeneousRender, PointAtInfinityDrawsNoPoint) {
    const image::Image img = render("infinity", {"--preset", "infinity"});
    ASSERT_GT(img.width, 0);
    const glm::ivec2 px = pixelOf({1, 2, 3});  // where A was with w = 1
    const auto m = image::patchMedian(img, px.x, px.y, 1);
    EXPECT_FALSE(m[0] > 240 && m[1] > 240 && m[2] < 80) << "a GPU point was drawn for w = 0";
}
