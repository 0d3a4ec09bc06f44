// Baseline for `rotations` (chapter 2), preset interpolate-all: Euler lerp, slerp, nlerp and
// matrix lerp side by side. The same four aircraft at t = 0.5 between the default keys
// (−60°, 10°, 0°) and (80°, 50°, 70°), Z-Y-X intrinsic, their nose trails, the three great
// circles of each station, the key and current points; camera yaw 8°, pitch 12°, distance 10.5.
#include <glm/gtc/matrix_transform.hpp>

#include "app/camera.hpp"
#include "bare.hpp"
#include "geometry/bodies.hpp"
#include "math/rotations.hpp"

using namespace ms::math;

namespace {
// The course frame (i, j, k) is drawn with k up: GL = (x, z, −y).
glm::vec3 toGl(const glm::vec3& c) { return {c.x, c.z, -c.y}; }
const glm::mat4 kCourseToGl(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0),
                            glm::vec4(0, 0, 0, 1));

}  // namespace

int main(int argc, char** argv) {
    const bare::Args args = bare::parseArgs(argc, argv, {"interpolate-all"});
    bare::openContext(args.size);
    const bare::Mesh aircraft = bare::upload(ms::geometry::makeAircraft());  // the demo's own mesh
    bare::Sketch sketch;
    const EulerConvention c{EulerSequence::ZYX, EulerFrame::Intrinsic};
    const glm::vec3 key0 = glm::radians(glm::vec3(-60.0f, 10.0f, 0.0f)),
                    key1 = glm::radians(glm::vec3(80.0f, 50.0f, 70.0f));
    const glm::quat q0 = eulerToQuat(key0, c), q1 = eulerToQuat(key1, c);
    auto interpolated = [&](int method, float t) {
        if (method == 0) return eulerToMatrix(eulerLerp(key0, key1, t), c);
        if (method == 1) return quatToMatrix(slerp(q0, q1, t, true).q);
        if (method == 2) return quatToMatrix(nlerp(q0, q1, t, true).q);
        return matrixLerp(eulerToMatrix(key0, c), eulerToMatrix(key1, c), t);
    };
    const glm::vec3 colors[4] = {{1.0f, 0.6f, 0.2f}, {0.3f, 0.85f, 1.0f}, {0.75f, 0.5f, 1.0f}, {1.0f, 0.35f, 0.45f}};
    const float t = 0.5f;
    for (int k = 0; k < 4; ++k) {
        const glm::vec3 centre(k % 2 ? 1.6f : -1.6f, 0.0f, k < 2 ? 1.55f : -1.55f), color = colors[k];
        glm::vec3 prev = centre + 1.3f * (interpolated(k, 0.0f) * glm::vec3(1, 0, 0));
        for (int i = 1; i <= 64; ++i) {  // the nose's trail
            const glm::vec3 p = centre + 1.3f * (interpolated(k, float(i) / 64.0f) * glm::vec3(1, 0, 0));
            sketch.line(toGl(prev), toGl(p), color);
            prev = p;
        }
        sketch.point(toGl(centre + 1.3f * (interpolated(k, 0.0f) * glm::vec3(1, 0, 0))), glm::vec3(0.85f), 0.05f);
        sketch.point(toGl(centre + 1.3f * (interpolated(k, 1.0f) * glm::vec3(1, 0, 0))), glm::vec3(0.85f), 0.05f);
        sketch.point(toGl(centre + 1.3f * (interpolated(k, t) * glm::vec3(1, 0, 0))), color, 0.07f);
        const glm::mat4 model = glm::translate(glm::mat4(1.0f), toGl(centre)) * kCourseToGl *
                                glm::mat4(interpolated(k, t)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.85f));
        sketch.solid(aircraft, model, color, 0.3f);
        for (int plane = 0; plane < 3; ++plane) {  // three great circles of radius 1.3
            glm::vec3 a(0.0f), b(0.0f);
            a[plane] = 1.0f;
            b[(plane + 1) % 3] = 1.0f;
            for (int i = 0; i < 64; ++i) {
                const float s0 = 6.2831853f * float(i) / 64.0f, s1 = 6.2831853f * float(i + 1) / 64.0f;
                sketch.line(toGl(centre + 1.3f * (std::cos(s0) * a + std::sin(s0) * b)),
                            toGl(centre + 1.3f * (std::cos(s1) * a + std::sin(s1) * b)), color * 0.4f);
            }
        }
    }
    ms::OrbitCamera camera;
    camera.yawDeg = 8.0f;
    camera.pitchDeg = 12.0f;
    camera.distance = 10.5f;
    const glm::mat4 view = camera.view(), proj = camera.projection(float(args.size.x) / float(args.size.y));
    return bare::run("bare_rotations", args, [&] {
        bare::clear();
        sketch.draw(view, proj);
    });
}
