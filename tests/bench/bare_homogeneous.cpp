// Baseline for `homogeneous` (chapter 1.1), preset default: A = (1, 2, 3, 1), k = 2. The grid,
// the axes, the dashed line through the origin along (x, y, z), the point A with its drop
// line, and k·A handed to the GPU as a point sprite; camera yaw 35°, pitch 22°, distance 11.
#include <glm/gtc/type_ptr.hpp>

#include "app/camera.hpp"
#include "bare.hpp"

namespace {
const char* kPointVert = R"(#version 330 core
uniform mat4 viewProj;
uniform vec4 point;
void main() { gl_Position = viewProj * point; gl_PointSize = 14.0; })";
const char* kPointFrag = R"(#version 330 core
out vec4 fragColor;
void main() {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
    fragColor = vec4(1.0, 1.0, 0.2, 1.0);
})";
}  // namespace

int main(int argc, char** argv) {
    const bare::Args args = bare::parseArgs(argc, argv, {"default"});
    bare::openContext(args.size);
    const GLuint sprite = bare::program(kPointVert, kPointFrag);
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    const glm::vec3 a(1.0f, 2.0f, 3.0f), colorA(1.0f, 0.55f, 0.1f);
    bare::Sketch sketch;
    sketch.grid(6, 1.0f);
    sketch.axes({0, 0, 0}, 1.5f);
    sketch.dashedLine({0, 0, 0}, 30.0f * glm::normalize(a), colorA * 0.45f, 0.25f);
    sketch.point(a, colorA, 0.12f);
    sketch.dashedLine(a, {a.x, 0.0f, a.z}, colorA * 0.6f, 0.1f);
    ms::OrbitCamera camera;
    camera.yawDeg = 35.0f;
    camera.pitchDeg = 22.0f;
    camera.distance = 11.0f;
    camera.target = {0.5f, 1.0f, 0.5f};
    const glm::mat4 view = camera.view(), proj = camera.projection(float(args.size.x) / float(args.size.y));
    const glm::mat4 viewProj = proj * view;
    return bare::run("bare_homogeneous", args, [&] {
        bare::clear();
        sketch.draw(view, proj);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glUseProgram(sprite);
        glUniformMatrix4fv(bare::uniform(sprite, "viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
        glUniform4f(bare::uniform(sprite, "point"), 2.0f, 4.0f, 6.0f, 2.0f);  // k·A
        glBindVertexArray(vao);
        glDrawArrays(GL_POINTS, 0, 1);
        glEnable(GL_DEPTH_TEST);
    });
}
