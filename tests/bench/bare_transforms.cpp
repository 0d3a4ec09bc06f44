// Baseline for `transforms` (chapter 1.2), preset default: M = T·R_k·H with t = (1.5, 0, 0.5),
// γ = 30°, h = 1.2. The grid, the world axes, the letter F under M and faint where it stood,
// its frame i', j', k', the probe p's path step by step and the arc of γ; camera yaw 28°,
// pitch 22°, distance 10.5.
#include <glm/gtc/type_ptr.hpp>

#include "app/camera.hpp"
#include "bare.hpp"
#include "math/homogeneous.hpp"
#include "math/transforms.hpp"

namespace math = ms::math;

namespace {
const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
uniform mat4 model, viewProj;
out vec3 normalWorld, faceColor;
void main() {
    normalWorld = transpose(inverse(mat3(model))) * aNormal;
    faceColor = aColor;
    gl_Position = viewProj * model * vec4(aPosition, 1.0);
})";
const char* kFrag = R"(#version 330 core
in vec3 normalWorld, faceColor;
uniform float opacity;
out vec4 fragColor;
void main() {
    vec3 d = normalize(vec3(0.4, 0.8, 0.45));
    fragColor = vec4(0.4 * faceColor + 0.6 * faceColor * abs(dot(normalize(normalWorld), d)), opacity);
})";

// The demo's letter F: three boxes placed by T(centre)·H(size) (demos/02_transforms makeLetterF).
ms::geometry::MeshData makeLetterF() {
    const glm::vec3 boxes[3][2] = {{{0.0f, 0.0f, 0.0f}, {0.4f, 2.0f, 0.4f}},
                                   {{0.4f, 1.6f, 0.0f}, {1.4f, 2.0f, 0.4f}},
                                   {{0.4f, 0.8f, 0.0f}, {1.0f, 1.2f, 0.4f}}};
    ms::geometry::MeshData letter;
    for (const auto& box : boxes) {
        ms::geometry::MeshData cube = ms::geometry::makeCube();
        const glm::mat4 place =
            math::product(math::translation(0.5f * (box[0] + box[1])), math::homothety(box[1] - box[0]));
        for (auto& v : cube.vertices) v.position = glm::vec3(math::apply(place, glm::vec4(v.position, 1.0f)));
        letter.append(cube);
    }
    return letter;
}
}  // namespace

int main(int argc, char** argv) {
    const bare::Args args = bare::parseArgs(argc, argv, {"default"});
    bare::openContext(args.size);
    const GLuint object = bare::program(kVert, kFrag);
    const bare::Mesh letter = bare::upload(makeLetterF());
    const glm::mat4 t = math::translation({1.5f, 0.0f, 0.5f}), r = math::rotationK(glm::radians(30.0f));
    const glm::mat4 h = math::homothety(glm::vec3(1.2f)), m = math::product(math::product(t, r), h);
    bare::Sketch sketch;
    sketch.grid(6, 1.0f);
    sketch.axes({0, 0, 0}, 3.0f);
    const glm::vec3 origin(math::apply(m, {0, 0, 0, 1}));
    const glm::vec3 axisColors[3] = {{1.0f, 0.45f, 0.45f}, {0.45f, 1.0f, 0.45f}, {0.5f, 0.6f, 1.0f}};
    for (int a = 0; a < 3; ++a) {
        glm::vec4 e(0.0f);
        e[a] = 1.0f;
        sketch.arrow(origin, origin + 2.4f * glm::normalize(glm::vec3(math::apply(m, e))), axisColors[a], 0.015f);
    }
    // p, then after H, R_k and T: the steps applied right to left.
    const glm::vec4 p(1.4f, 2.0f, 0.4f, 1.0f);
    const glm::vec3 trace[4] = {glm::vec3(p), glm::vec3(math::apply(h, p)), glm::vec3(math::apply(r * h, p)),
                                glm::vec3(math::apply(m, p))};
    for (int k = 0; k < 4; ++k) {
        sketch.point(trace[k], k == 3 ? glm::vec3(0.35f, 1.0f, 0.4f) : glm::vec3(1.0f, 0.85f, 0.2f),
                     k == 3 ? 0.09f : 0.06f);
        if (k > 0) sketch.dashedLine(trace[k - 1], trace[k], glm::vec3(0.8f, 0.68f, 0.16f), 0.1f);
    }
    glm::vec3 prev(1.3f, 0.0f, 0.0f);  // the arc of γ about k, from i
    sketch.line({0, 0, 0}, prev, glm::vec3(0.7f, 0.42f, 0.63f));
    for (int k = 1; k <= 32; ++k) {
        const glm::vec3 next =
            1.3f * glm::vec3(math::apply(math::rotationK(glm::radians(30.0f * float(k) / 32.0f)), {1, 0, 0, 0}));
        sketch.line(prev, next, {1.0f, 0.6f, 0.9f});
        prev = next;
    }
    sketch.line({0, 0, 0}, prev, glm::vec3(0.7f, 0.42f, 0.63f));
    ms::OrbitCamera camera;
    camera.yawDeg = 28.0f;
    camera.pitchDeg = 22.0f;
    camera.distance = 10.5f;
    camera.target = {0.6f, 1.0f, 0.0f};
    const glm::mat4 view = camera.view(), proj = camera.projection(float(args.size.x) / float(args.size.y));
    const glm::mat4 viewProj = proj * view;
    return bare::run("bare_transforms", args, [&] {
        bare::clear();
        sketch.draw(view, proj);
        glUseProgram(object);
        glUniformMatrix4fv(bare::uniform(object, "viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
        for (const float opacity : {1.0f, 0.2f}) {  // the F under M, then faint where it stood
            glUniformMatrix4fv(bare::uniform(object, "model"), 1, GL_FALSE,
                               glm::value_ptr(opacity < 1.0f ? glm::mat4(1.0f) : m));
            glUniform1f(bare::uniform(object, "opacity"), opacity);
            if (opacity < 1.0f) {
                glEnable(GL_BLEND);
                glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
                glDepthMask(GL_FALSE);
            }
            letter.draw();
        }
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    });
}
