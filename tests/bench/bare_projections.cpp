// Baseline for `projections` (chapter 1.3), preset perspective: the outside view (orbit camera
// yaw −165°, pitch 40°, distance 7) and the image view through M side by side, each drawing the
// corridor of 14 boxes, the ground, its grid and the 42 sleepers and 2 rails; the outside view
// adds the construction (eye frame arrows, the eye, the plane z = f blended, the frustum, the
// rays and their images, p, the vanishing point). Boxes lit per vertex, as the demo's projections.vert.
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "app/camera.hpp"
#include "bare.hpp"
#include "math/projections.hpp"
#include "math/transforms.hpp"

namespace mm = ms::math;

namespace {
const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
uniform mat4 model, viewProj;
out vec3 color;
void main() {
    color = aColor * (0.45 + 0.55 * max(dot(mat3(model) * aNormal, normalize(vec3(0.35, 0.9, -0.45))), 0.0));
    gl_Position = viewProj * model * vec4(aPosition, 1.0);
})";
const char* kFrag = R"(#version 330 core
in vec3 color;
out vec4 fragColor;
void main() { fragColor = vec4(color, 1.0); })";

void appendBox(ms::geometry::MeshData& mesh, const glm::vec3& centre, const glm::vec3& size, const glm::vec3& color) {
    ms::geometry::MeshData box = ms::geometry::makeCube(color);
    for (auto& v : box.vertices) v.position = centre + v.position * size;
    mesh.append(box);
}
}  // namespace

int main(int argc, char** argv) {
    const bare::Args args = bare::parseArgs(argc, argv, {"perspective"});
    bare::openContext(args.size);
    const GLuint scene = bare::program(kVert, kFrag);
    // The scene of demos/03_projections init(): the same boxes, rails, sleepers and grid.
    constexpr float kGroundY = -1.0f;
    ms::geometry::MeshData solids, rails;
    for (int i = 0; i < 7; ++i) {
        const float z = 3.0f + 3.0f * float(i);
        appendBox(solids, {-1.9f, kGroundY + 0.8f, z}, {0.7f, 1.6f, 0.7f}, {0.95f, 0.55f, 0.25f});
        appendBox(solids, {1.9f, kGroundY + 0.8f, z}, {0.7f, 1.6f, 0.7f}, {0.25f, 0.75f, 0.75f});
    }
    appendBox(solids, {0.0f, kGroundY - 0.05f, 17.0f}, {16.0f, 0.1f, 48.0f}, {0.22f, 0.25f, 0.22f});
    for (float x : {-0.5f, 0.5f}) appendBox(rails, {x, 0.05f, 21.0f}, {0.08f, 0.1f, 42.0f}, {0.8f, 0.8f, 0.85f});
    for (int i = 0; i < 42; ++i)
        appendBox(rails, {0.0f, 0.0f, 0.5f + float(i)}, {1.4f, 0.04f, 0.18f}, {0.45f, 0.3f, 0.2f});
    ms::geometry::MeshData gridData = ms::geometry::makeGrid(20, 1.0f, glm::vec3(0.36f), glm::vec3(0.5f));
    for (auto& v : gridData.vertices) v.position = {v.position.x * 0.4f, kGroundY + 0.005f, v.position.z + 20.0f};
    const bare::Mesh corridor = bare::upload(solids), railMesh = bare::upload(rails), grid = bare::upload(gridData);
    const glm::mat4 railsModel =
        glm::translate(glm::mat4(1.0f), {0.0f, kGroundY, 0.0f});  // β = 0: start (0, −1, 0.5) − 0.5 k

    // The two views and their matrices (f = 1, fovy 60°, near 0.1, far 40, tilt 15°).
    const glm::ivec2 s = args.size;
    const glm::ivec4 outsideVp(0, 0, s.x / 2, s.y), imageVp(s.x / 2, 0, s.x - s.x / 2, s.y);
    ms::OrbitCamera camera;
    camera.yawDeg = -165.0f;
    camera.pitchDeg = 40.0f;
    camera.distance = 7.0f;
    camera.target = {0.3f, -0.3f, 2.0f};
    const glm::mat4 outsideProj = camera.projection(float(outsideVp.z) / float(outsideVp.w)), view = camera.view();
    const float f = 1.0f, aspect = float(imageVp.z) / float(imageVp.w);
    const glm::mat4 worldFromEye = mm::rotationI(glm::radians(15.0f)), eyeFromWorld = glm::transpose(worldFromEye);
    const glm::mat4 image = mm::imageViewMatrix({f, glm::radians(60.0f), aspect, 0.1f, 40.0f, 5.0f, 0.0f}).matrix;
    auto toWorld = [&](glm::vec3 p) { return glm::vec3(worldFromEye * glm::vec4(p, 1.0f)); };

    // The construction, in the outside view.
    bare::Sketch outside, inImage;
    const glm::vec3 axisColor[3] = {{0.95f, 0.3f, 0.3f}, {0.35f, 0.9f, 0.35f}, {0.35f, 0.55f, 1.0f}};
    for (int a = 0; a < 3; ++a) {
        glm::vec3 e(0.0f);
        e[a] = 0.7f;
        outside.arrow(toWorld(glm::vec3(0.0f)), toWorld(e), axisColor[a], 0.015f);
    }
    const glm::vec3 eye = toWorld(glm::vec3(0.0f));  // t = 0: the seed's eye at O, the plane at z = f
    outside.point(eye, glm::vec3(1.0f), 0.06f);
    const float halfH = f * std::tan(glm::radians(30.0f)), halfW = halfH * aspect;
    const glm::vec3 c[4] = {{-halfW, -halfH, f}, {halfW, -halfH, f}, {halfW, halfH, f}, {-halfW, halfH, f}};
    for (int i = 0; i < 4; ++i) outside.line(toWorld(c[i]), toWorld(c[(i + 1) % 4]), glm::vec3(0.6f, 0.8f, 1.0f));
    const glm::mat4 inv = glm::inverse(image * eyeFromWorld);
    glm::vec3 corner[8];
    for (int i = 0; i < 8; ++i)
        corner[i] = mm::divideByW(inv * glm::vec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1)).posProjected;
    const int edges[12][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7},
                              {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) outside.line(corner[e[0]], corner[e[1]], glm::vec3(0.45f, 0.75f, 1.0f));
    const glm::mat4 seedM = mm::seedPerspective(f).matrix;
    const glm::vec3 probe(0.6f, 0.4f, 4.0f);
    const glm::vec3 points[5] = {probe, glm::vec3(eyeFromWorld * glm::vec4(-1.55f, 0.6f, 2.65f, 1)),
                                 glm::vec3(eyeFromWorld * glm::vec4(-2.25f, 0.6f, 2.65f, 1)),
                                 glm::vec3(eyeFromWorld * glm::vec4(1.55f, 0.6f, 2.65f, 1)),
                                 glm::vec3(eyeFromWorld * glm::vec4(2.25f, 0.6f, 2.65f, 1))};
    for (int i = 0; i < 5; ++i) {  // rays to the eye, and from it to the image on the plane
        const glm::vec3 onPlane = toWorld(mm::projectPoint(seedM, points[i]).posProjected);
        const glm::vec3 color = (i == 0 ? glm::vec3(1.0f, 0.25f, 0.85f) : glm::vec3(0.95f, 0.85f, 0.35f)) * 0.85f;
        outside.dashedLine(toWorld(points[i]), eye, color);
        outside.dashedLine(eye, onPlane, color);
        outside.point(onPlane, color, 0.04f);
    }
    outside.point(toWorld(probe), {1.0f, 0.25f, 0.85f}, 0.08f);
    const glm::vec3 vanish =
        toWorld(mm::vanishingPoint(seedM, glm::vec3(eyeFromWorld * glm::vec4(0, 0, 1, 0))).posProjected);
    outside.dashedLine(eye, vanish + 2.0f * glm::vec3(0, 0, 1), {1.0f, 0.55f, 0.15f});
    outside.point(vanish, {1.0f, 0.55f, 0.15f}, 0.05f);
    inImage.point(toWorld(probe), {1.0f, 0.25f, 0.85f}, 0.08f);
    // The plane z = f: a translucent quad.
    const bare::Mesh quad = bare::upload(ms::geometry::makePlane(glm::vec3(1.0f)));
    const glm::mat4 plane = worldFromEye * glm::translate(glm::mat4(1.0f), {0, 0, f}) *
                            glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), {1, 0, 0}) *
                            glm::scale(glm::mat4(1.0f), {halfW, 1.0f, halfH});
    outside.solid(quad, plane, {0.55f, 0.75f, 1.0f}, 1.0f, 0.22f);

    auto drawScene = [&](const glm::mat4& viewProj) {
        glUseProgram(scene);
        glUniformMatrix4fv(bare::uniform(scene, "viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
        glUniformMatrix4fv(bare::uniform(scene, "model"), 1, GL_FALSE, glm::value_ptr(glm::mat4(1.0f)));
        glEnable(GL_CULL_FACE);
        corridor.draw();
        grid.draw();
        glUniformMatrix4fv(bare::uniform(scene, "model"), 1, GL_FALSE, glm::value_ptr(railsModel));
        railMesh.draw();
        glDisable(GL_CULL_FACE);
    };
    return bare::run("bare_projections", args, [&] {
        bare::clear();
        glViewport(outsideVp.x, outsideVp.y, outsideVp.z, outsideVp.w);
        drawScene(outsideProj * view);
        outside.draw(view, outsideProj);
        glEnable(GL_SCISSOR_TEST);
        glScissor(imageVp.x, imageVp.y, imageVp.z, imageVp.w);
        glClearColor(0.16f, 0.17f, 0.2f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        glViewport(imageVp.x, imageVp.y, imageVp.z, imageVp.w);
        drawScene(image * eyeFromWorld);
        inImage.draw(mm::seedToGlEye() * eyeFromWorld, image * mm::seedToGlEye());
    });
}
