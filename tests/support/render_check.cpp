#include "render_check.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "app/camera.hpp"
#include "process.hpp"

namespace ms::test {

image::Image renderDemo(const std::string& demo, const std::string& backend, const std::vector<std::string>& args,
                        const std::string& outPng, glm::ivec2 size) {
    std::vector<std::string> argv = {
        demo,     "--backend", backend,        "--size", std::to_string(size.x) + "x" + std::to_string(size.y),
        "--time", "0",         "--screenshot", outPng};
    argv.insert(argv.end(), args.begin(), args.end());
    const ProcessResult r = runProcess(argv);
    EXPECT_EQ(r.exitCode, 0) << demo << " failed: " << r.err;
    if (r.exitCode != 0) return {};
    return image::readPng(outPng);
}

::testing::AssertionResult pixelNear(const image::Image& img, glm::ivec2 px, const glm::vec3& expected, int tolerance,
                                     int r) {
    if (img.width == 0) return ::testing::AssertionFailure() << "no image";
    if (px.x < 0 || px.y < 0 || px.x >= img.width || px.y >= img.height)
        return ::testing::AssertionFailure()
               << "pixel (" << px.x << "," << px.y << ") is outside the " << img.width << "x" << img.height << " image";
    const auto m = image::patchMedian(img, px.x, px.y, r);
    int worst = 0;
    int want[3];
    for (int c = 0; c < 3; ++c) {
        want[c] = int(std::lround(std::clamp(expected[c], 0.0f, 1.0f) * 255.0f));
        worst = std::max(worst, std::abs(m[size_t(c)] - want[c]));
    }
    auto describe = [&](::testing::AssertionResult res) {
        return res << "pixel (" << px.x << "," << px.y << "), median of " << 2 * r + 1 << "x" << 2 * r + 1
                   << ": expected (" << want[0] << "," << want[1] << "," << want[2] << "), observed (" << m[0] << ","
                   << m[1] << "," << m[2] << "), worst channel off by " << worst << "/255 (tolerance " << tolerance
                   << ")";
    };
    return worst <= tolerance ? describe(::testing::AssertionSuccess()) : describe(::testing::AssertionFailure());
}

glm::vec2 projectToPixel(const glm::mat4& viewProj, const glm::vec3& p, const glm::ivec4& vp, glm::ivec2 fb) {
    const glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {vp.x + (ndc.x * 0.5f + 0.5f) * vp.z, fb.y - (vp.y + (ndc.y * 0.5f + 0.5f) * vp.w)};
}

std::vector<std::string> FixedCamera::args() const {
    auto f = [](float v) {
        char b[32];
        std::snprintf(b, sizeof b, "%g", double(v));
        return std::string(b);
    };
    return {"--no-ui", "--set", "camera_yaw=" + f(yawDeg), "--set", "camera_pitch=" + f(pitchDeg),
            "--set", "camera_distance=" + f(distance), "--set",
            "camera_target=" + f(target.x) + "," + f(target.y) + "," + f(target.z)};
}

OrbitCamera FixedCamera::camera() const {
    OrbitCamera c;  // the framework's own camera maths, as the demo uses it
    c.yawDeg = yawDeg;
    c.pitchDeg = pitchDeg;
    c.distance = distance;
    c.target = target;
    return c;
}

glm::ivec2 FixedCamera::pixelOf(const glm::vec3& world, glm::ivec2 size) const {
    const OrbitCamera c = camera();
    const glm::mat4 viewProj = c.projection(float(size.x) / float(size.y)) * c.view();
    return glm::ivec2(glm::round(projectToPixel(viewProj, world, {0, 0, size.x, size.y}, size)));
}

std::string writeFailureReport(const std::string& dir, const std::string& name, const image::Image& actual,
                               const image::Image& expected, const image::CompareResult& result) {
    const std::string a = name + ".actual.png", e = name + ".expected.png", d = name + ".diff.png",
                      m = name + ".marked.png";
    image::writePng(dir + "/" + a, actual);
    if (expected.width > 0) image::writePng(dir + "/" + e, expected);
    const bool comparable = !result.sizeMismatch && expected.width > 0;
    if (comparable) {
        const image::Image diff = image::differenceImage(actual, expected);
        image::writePng(dir + "/" + d, image::markClusters(diff, result));
        image::writePng(dir + "/" + m, image::markClusters(actual, result));
    }
    // One page lists every failure of the run: a section is appended per image.
    // The failing clusters are circled in red (the others in yellow) on the
    // actual image and on the difference, and listed below them.
    const std::string page = dir + "/index.html";
    std::ofstream html(page, std::ios::app);
    html << "<section style='font-family:sans-serif'><h2>" << name << "</h2><p>" << result.summary()
         << "</p><table><tr><th>actual, failing clusters circled in red</th><th>expected</th>"
            "<th>difference x16, circled</th></tr><tr><td><img src='"
         << (comparable ? m : a) << "'></td><td><img src='" << e << "'></td><td><img src='" << d
         << "'></td></tr></table>\n";
    if (!result.clusters.empty()) {
        html << "<table border='1' style='border-collapse:collapse'><tr><th>cluster</th><th>pixels</th>"
                "<th>bounds</th><th>worst after 3x3 allowance</th><th>verdict</th></tr>\n";
        const size_t shown = std::min<size_t>(result.clusters.size(), 50);
        for (size_t i = 0; i < shown; ++i) {
            const image::Cluster& c = result.clusters[i];
            html << "<tr><td>" << i + 1 << "</td><td>" << c.pixels << "</td><td>(" << c.x0 << "," << c.y0 << ")-("
                 << c.x1 << "," << c.y1 << ")</td><td>" << c.worst << "/255 at (" << c.worstX << "," << c.worstY
                 << ")</td><td>" << (c.failing ? "<b style='color:red'>fails</b>" : "tolerated") << "</td></tr>\n";
        }
        if (shown < result.clusters.size())
            html << "<tr><td colspan='5'>... " << result.clusters.size() - shown << " more</td></tr>\n";
        html << "</table>\n";
    }
    html << "</section>\n";
    return page;
}

}  // namespace ms::test
