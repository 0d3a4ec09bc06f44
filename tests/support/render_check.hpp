// Helpers for render tests: render a demo offscreen, probe pixels against
// values computed in C++, compare with goldens and write a report on failure.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "app/camera.hpp"
#include "image/image.hpp"

namespace ms::test {

// Renders `demo` offscreen with `args` added (e.g. {"--preset", "x"}) into
// `outPng`; fails the current test with the demo's stderr if it does not exit 0.
image::Image renderDemo(const std::string& demo, const std::string& backend, const std::vector<std::string>& args,
                        const std::string& outPng, glm::ivec2 size = {640, 360});

// The analytic probe: median of a (2r+1)² patch at `pixel` (top-left origin)
// equals `expected` (RGB in 0..1) within `tolerance` /255 per channel. The
// failure message names the pixel, the expected and the observed values.
::testing::AssertionResult pixelNear(const image::Image& img, glm::ivec2 pixel, const glm::vec3& expected,
                                     int tolerance = 3, int r = 2);

// Where a world point lands on screen (top-left origin pixel) for a view-projection and viewport (GL origin).
glm::vec2 projectToPixel(const glm::mat4& viewProj, const glm::vec3& p, const glm::ivec4& viewport,
                         glm::ivec2 framebuffer);

// A camera a render test fixes on the demo's command line, so it knows where
// points land: `args()` gives --no-ui and the camera_* --set flags, `pixelOf`
// where a world point is drawn in a size-pixel frame without the panel.
struct FixedCamera {
    float yawDeg, pitchDeg, distance;
    glm::vec3 target;
    std::vector<std::string> args() const;
    OrbitCamera camera() const;
    glm::ivec2 pixelOf(const glm::vec3& world, glm::ivec2 size) const;
};

// Writes actual, expected, a x16 difference and an HTML page into `dir`; returns the page path.
std::string writeFailureReport(const std::string& dir, const std::string& name, const image::Image& actual,
                               const image::Image& expected, const image::CompareResult& result);

}  // namespace ms::test
