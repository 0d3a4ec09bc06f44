// Baseline for `lighting` (chapter 3.2): presets default and four-panels.
// The same sphere (32 x 16), camera (yaw 25°, pitch 20°, distance 6; 4.5 for four-panels),
// one point light and its small gizmo sphere, shaded per pixel by the shortest GLSL that
// gives the demo's picture: C_f = C_a·I_a + C_d·I_d·max(n.d, 0) + C_s·I_s·(v.r)^α.
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "app/camera.hpp"
#include "bare.hpp"

namespace {
const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 model, viewProj;
out vec3 posWorld, normalWorld;
void main() {
    posWorld = (model * vec4(aPosition, 1.0)).xyz;
    normalWorld = mat3(model) * aNormal;  // uniform scale only
    gl_Position = viewProj * vec4(posWorld, 1.0);
})";
// TERMS = (ambient, diffuse, specular) switched on or off: one panel each, or all three. A
// constant, so that each panel's program computes only its terms, as the demo's variants do
// (shaders/common/lighting.glsl, LIGHTING_OPTIONS): the ambient panel has no pow to pay for.
const char* kFrag = R"(
in vec3 posWorld, normalWorld;
uniform vec3 eyePos, lightPos;
uniform vec3 ambientColor, diffuseColor, specularColor;  // C·I of each term: uniforms, as the sliders make them
const vec3 terms = TERMS;
uniform float alpha;  // a uniform, as the demo's slider: pow stays a real pow
out vec4 fragColor;
void main() {
    vec3 n = normalize(normalWorld), d = normalize(lightPos - posWorld), v = normalize(eyePos - posWorld);
    float nDotD = dot(n, d);
    vec3 r = 2.0 * nDotD * n - d;
    float spec = nDotD > 0.0 ? pow(max(dot(v, r), 0.0), alpha) : 0.0;
    vec3 c = vec3(0.0);
    if (terms.x > 0.0) c += ambientColor;
    if (terms.y > 0.0) c += diffuseColor * max(nDotD, 0.0);
    if (terms.z > 0.0) c += specularColor * spec;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
})";
// The gizmo sphere: head-light shading, as shaders/common/gizmo.frag.
const char* kGizmoFrag = R"(#version 330 core
in vec3 posWorld, normalWorld;
uniform vec3 eyePos, lightPos;
out vec4 fragColor;
void main() {
    float facing = abs(dot(normalize(normalWorld), normalize(eyePos - posWorld)));
    fragColor = vec4(vec3(0.35 + 0.65 * facing), 1.0);
})";
}  // namespace

int main(int argc, char** argv) {
    const bare::Args args = bare::parseArgs(argc, argv, {"default", "four-panels"});
    const bool four = args.preset == "four-panels";
    bare::openContext(args.size);
    // One program per panel: ambient, diffuse, specular, final.
    GLuint lit[4];
    for (int panel = 0; panel < 4; ++panel) {
        const std::string terms = panel == 3   ? "vec3(1.0)"
                                  : panel == 0 ? "vec3(1.0, 0.0, 0.0)"
                                  : panel == 1 ? "vec3(0.0, 1.0, 0.0)"
                                               : "vec3(0.0, 0.0, 1.0)";
        lit[panel] = bare::program(kVert, ("#version 330 core\n#define TERMS " + terms + "\n" + kFrag).c_str());
    }
    const GLuint gizmo = bare::program(kVert, kGizmoFrag);
    const bare::Mesh sphere = bare::upload(ms::geometry::makeSphere(32, 16));
    const bare::Mesh small = bare::upload(ms::geometry::makeSphere(24, 12));
    ms::OrbitCamera camera;
    camera.yawDeg = 25.0f;
    camera.pitchDeg = 20.0f;
    camera.distance = four ? 4.5f : 6.0f;
    const glm::vec3 lightPos(1.8f, 1.5f, 2.2f), eye = camera.eye();
    const glm::mat4 lightModel = glm::scale(glm::translate(glm::mat4(1.0f), lightPos), glm::vec3(0.08f));
    const glm::ivec2 s = args.size;
    return bare::run("bare_lighting", args, [&] {
        bare::clear();
        for (int panel = four ? 0 : 3; panel < 4; ++panel) {
            // four-panels: ambient | diffuse (top), specular | final (bottom)
            const glm::ivec4 vp = four ? glm::ivec4((panel % 2) * (s.x / 2), panel < 2 ? s.y / 2 : 0, s.x / 2, s.y / 2)
                                       : glm::ivec4(0, 0, s.x, s.y);
            glViewport(vp.x, vp.y, vp.z, vp.w);
            const glm::mat4 viewProj = camera.projection(float(vp.z) / float(vp.w)) * camera.view();
            for (const GLuint p : {lit[panel], gizmo}) {
                glUseProgram(p);
                glUniformMatrix4fv(bare::uniform(p, "viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
                glUniformMatrix4fv(bare::uniform(p, "model"), 1, GL_FALSE,
                                   glm::value_ptr(p == gizmo ? lightModel : glm::mat4(1.0f)));
                glUniform3fv(bare::uniform(p, "eyePos"), 1, glm::value_ptr(eye));
                glUniform3fv(bare::uniform(p, "lightPos"), 1, glm::value_ptr(lightPos));
                glUniform1f(bare::uniform(p, "alpha"), 32.0f);
                glUniform3f(bare::uniform(p, "ambientColor"), 0.25f, 0.1f, 0.1f);
                glUniform3f(bare::uniform(p, "diffuseColor"), 0.8f, 0.3f, 0.25f);
                glUniform3f(bare::uniform(p, "specularColor"), 0.9f, 0.9f, 0.9f);
                (p == gizmo ? small : sphere).draw();
            }
        }
    });
}
