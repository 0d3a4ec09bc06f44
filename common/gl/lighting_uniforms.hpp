// Uploads the lighting model's inputs (common/math/lighting.hpp) to the uniforms that
// shaders/common/lighting.glsl declares: `material`, `lights[i]`, `lightCount`, `options`.
// One place for the C++ -> GLSL names, so the two implementations cannot drift apart.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>

#include "gl/program.hpp"
#include "math/lighting.hpp"

namespace ms::gl {

inline void setLightingUniforms(Program& p, const math::Material& material, std::span<const math::Light> lights,
                                const math::LightingOptions& options) {
    p.set("material.ambient", material.ambient);
    p.set("material.diffuse", material.diffuse);
    p.set("material.specular", material.specular);
    p.set("material.emitted", material.emitted);
    p.set("material.shininess", material.shininess);
    const int count = int(std::min(lights.size(), std::size_t(math::kMaxLights)));
    for (int i = 0; i < count; ++i) {
        const math::Light& l = lights[size_t(i)];
        const std::string n = "lights[" + std::to_string(i) + "].";
        p.set((n + "type").c_str(), int(l.type));
        p.set((n + "position").c_str(), l.position);
        p.set((n + "direction").c_str(), l.direction);
        p.set((n + "ambient").c_str(), l.ambient);
        p.set((n + "diffuse").c_str(), l.diffuse);
        p.set((n + "specular").c_str(), l.specular);
        p.set((n + "spotCosCutoff").c_str(), math::spotCosCutoff(l));  // degrees -> cos, in C++
        p.set((n + "spotExponent").c_str(), l.spotExponent);
    }
    p.set("lightCount", count);
    p.set("options.ambient", options.ambient);
    p.set("options.diffuse", options.diffuse);
    p.set("options.specular", options.specular);
    p.set("options.emitted", options.emitted);
    p.set("options.clampNDotD", options.clampNDotD);
    p.set("options.specularBehindGuard", options.specularBehindGuard);
    p.set("options.specularModel", int(options.specularModel));
    p.set("options.clampFinal", options.clampFinal);
}

// The defines of a lighting.glsl variant for these lights and options (see its header): the
// light count, the lights' types, the specular model and every option become constants. The uniforms above
// are still uploaded; the variant ignores those it made constant.
inline std::string lightingDefines(std::span<const math::Light> lights, const math::LightingOptions& options) {
    const std::size_t count = std::min(lights.size(), std::size_t(math::kMaxLights));
    std::string types;
    for (std::size_t i = 0; i < std::size_t(math::kMaxLights); ++i)
        types += (i ? ", " : "") + std::to_string(i < count ? int(lights[i].type) : 0);
    auto b = [](bool on) { return on ? std::string("true") : std::string("false"); };
    // In LightingOptions' order (shaders/common/lighting.glsl).
    const std::string optionValues = b(options.ambient) + ", " + b(options.diffuse) + ", " + b(options.specular) +
                                     ", " + b(options.emitted) + ", " + b(options.clampNDotD) + ", " +
                                     b(options.specularBehindGuard) + ", " +
                                     std::to_string(int(options.specularModel)) + ", " + b(options.clampFinal);
    return "#define LIGHT_COUNT " + std::to_string(count) + "\n#define LIGHT_TYPES int[kMaxLights](" + types +
           ")\n#define SPECULAR_MODEL " + std::to_string(int(options.specularModel)) +
           "\n#define LIGHTING_OPTIONS LightingOptions(" + optionValues + ")\n";
}

// For a demo whose lights' intensities are not parameters (shading's one light of I = 1): I_a,
// I_d and I_s of each light become constants as well (LIGHT_AMBIENT, LIGHT_DIFFUSE,
// LIGHT_SPECULAR), to add to lightingDefines. A program compiled with them ignores the
// intensities uploaded, so a demo uses this only for lights whose intensities never change.
inline std::string lightIntensityDefines(std::span<const math::Light> lights) {
    const std::size_t count = std::min(lights.size(), std::size_t(math::kMaxLights));
    auto number = [](float x) {  // the shortest exact form, with a decimal point whatever LC_NUMERIC says
        // (printf's fewest digits that read back: the browser's libc++ has no floating to_chars)
        char text[32];
        for (int digits = 6; digits <= 9; ++digits) {
            std::snprintf(text, sizeof text, "%.*g", digits, double(x));
            for (char* c = text; *c; ++c)
                if (*c == ',') *c = '.';
            if (std::strtof(text, nullptr) == x) break;
        }
        return std::string(text);
    };
    auto list = [&](glm::vec3 math::Light::*intensity) {
        std::string s = "vec3[kMaxLights](";
        for (std::size_t i = 0; i < std::size_t(math::kMaxLights); ++i) {
            const glm::vec3 v = i < count ? lights[i].*intensity : glm::vec3(0.0f);
            s += (i ? ", vec3(" : "vec3(") + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")";
        }
        return s + ")";
    };
    return "#define LIGHT_AMBIENT " + list(&math::Light::ambient) + "\n#define LIGHT_DIFFUSE " +
           list(&math::Light::diffuse) + "\n#define LIGHT_SPECULAR " + list(&math::Light::specular) + "\n";
}

}  // namespace ms::gl
