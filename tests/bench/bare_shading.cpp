// Baseline for `shading` (chapter 3.3), preset "phong single" (--set layout=single shading=phong):
// the same sphere (16 segments, 8 rings), camera (yaw 20°, pitch 15°, distance 3.4), back faces
// culled, one directional light, Phong shading: the normal interpolated and C_f computed per pixel.
#include <glm/gtc/type_ptr.hpp>

#include "app/camera.hpp"
#include "bare.hpp"

namespace {
const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 viewProj;
out vec3 posWorld, normalWorld;
void main() {
    posWorld = aPosition;  // model = identity
    normalWorld = aNormal;
    gl_Position = viewProj * vec4(aPosition, 1.0);
})";
// C_a = 0.2·C_d, C_d = (0.8, 0.3, 0.2), C_s = 0.8, α = 32, I_a = I_d = I_s = 1. Uniforms, as
// the demo's sliders make them (a constant would let the compiler fold what a slider can change):
// each term's colour C·I is one uniform, multiplied once on the CPU.
const char* kFrag = R"(#version 330 core
in vec3 posWorld, normalWorld;
uniform vec3 eyePos, lightDir, ambientColor, diffuseColor, specularColor;
uniform float alpha;  // pow stays a real pow
out vec4 fragColor;
void main() {
    vec3 n = normalize(normalWorld), d = -lightDir, v = normalize(eyePos - posWorld);
    float nDotD = dot(n, d);
    vec3 r = 2.0 * nDotD * n - d;
    float spec = nDotD > 0.0 ? pow(max(dot(v, r), 0.0), alpha) : 0.0;
    fragColor = vec4(clamp(ambientColor + diffuseColor * max(nDotD, 0.0) + specularColor * spec, 0.0, 1.0), 1.0);
})";
}  // namespace

int main(int argc, char** argv) {
    const bare::Args args = bare::parseArgs(argc, argv, {"phong-single"});
    bare::openContext(args.size);
    const GLuint phong = bare::program(kVert, kFrag);
    const bare::Mesh sphere = bare::upload(ms::geometry::makeSphere(16, 8));
    ms::OrbitCamera camera;
    camera.yawDeg = 20.0f;
    camera.pitchDeg = 15.0f;
    camera.distance = 3.4f;
    const glm::mat4 viewProj = camera.projection(float(args.size.x) / float(args.size.y)) * camera.view();
    const glm::vec3 eye = camera.eye(), lightDir = glm::normalize(glm::vec3(-0.5f, -0.6f, -1.0f));
    return bare::run("bare_shading", args, [&] {
        bare::clear();
        glEnable(GL_CULL_FACE);
        glUseProgram(phong);
        glUniformMatrix4fv(bare::uniform(phong, "viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
        glUniform3fv(bare::uniform(phong, "eyePos"), 1, glm::value_ptr(eye));
        glUniform3fv(bare::uniform(phong, "lightDir"), 1, glm::value_ptr(lightDir));
        glUniform1f(bare::uniform(phong, "alpha"), 32.0f);
        const glm::vec3 cd(0.8f, 0.3f, 0.2f);
        glUniform3fv(bare::uniform(phong, "ambientColor"), 1, glm::value_ptr(0.2f * cd));
        glUniform3fv(bare::uniform(phong, "diffuseColor"), 1, glm::value_ptr(cd));
        glUniform3fv(bare::uniform(phong, "specularColor"), 1, glm::value_ptr(glm::vec3(0.8f)));
        sphere.draw();
        glDisable(GL_CULL_FACE);
    });
}
