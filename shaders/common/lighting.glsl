// Chapter 3.1–3.2 — the illumination model in GLSL: the same model, names and options as
// common/math/lighting.hpp (read that header for the full notes).
//
//   ambient                C_af = C_a · I_a
//   diffuse  (Lambert)     C_df = C_d · I_d · (n • d)
//   specular (Phong)       C_sf = C_s · I_s · (v • r)^α      r = 2 · (n • d) n − d
//   final                  C_f  = C_af + C_df + C_sf          (+ C_e, the emitted colour)
//   d: "la direction de la source de lumière", from the point towards the light; ‖n‖ = ‖d‖ = ‖v‖ = 1.
//   Beyond the slide's one source: each light's three terms, its ambient C_a · I_a too, are summed.
//
// Use: #include "common/lighting.glsl", declare the uniforms you need, e.g.
//   uniform Material material; uniform Light lights[kMaxLights]; uniform int lightCount;
//   uniform LightingOptions options;
// and call shade(material, lights, lightCount, position, normal, viewDir, options).color.
// All vectors in one space (the demos use world space).
//
// Variants: a program loaded with gl::lightingDefines (gl/lighting_uniforms.hpp) gets the light
// count, each light's type and the specular model as constants (LIGHT_COUNT, LIGHT_TYPES,
// SPECULAR_MODEL) and the options (LIGHTING_OPTIONS, a LightingOptions value) as constants, so
// that the compiler drops the lights that are off and the branches the constants decide. The
// formulas are the same; on llvmpipe, which runs both sides of a branch and all four unrolled
// lights, the Phong shader of one light costs about 40% less. A demo whose lights' intensities
// are not parameters adds gl::lightIntensityDefines: I_a, I_d and I_s become constants too
// (LIGHT_AMBIENT, LIGHT_DIFFUSE, LIGHT_SPECULAR), since llvmpipe checks the bounds of every
// uniform float a fragment shader reads, for every 8 pixels.
//
// Written for a software rasteriser, which runs the shader on 8 or 16 pixels at once and pays
// for control flow: choices are selects (a ? b : c) where both sides are cheap, not early returns.

const int kMaxLights = 4;
#ifdef LIGHT_TYPES
const int kLightTypes[kMaxLights] = LIGHT_TYPES;
#endif
#ifdef LIGHT_AMBIENT
const vec3 kLightAmbient[kMaxLights] = LIGHT_AMBIENT;     // I_a of each light
const vec3 kLightDiffuse[kMaxLights] = LIGHT_DIFFUSE;     // I_d
const vec3 kLightSpecular[kMaxLights] = LIGHT_SPECULAR;   // I_s
#endif

const int kLightPoint = 0;        // LightType::Point
const int kLightDirectional = 1;  // LightType::Directional
const int kLightSpot = 2;         // LightType::Spot

const int kSpecularPhong = 0;       // SpecularModel::Phong
const int kSpecularBlinnPhong = 1;  // SpecularModel::BlinnPhong

struct Material {
    vec3 ambient;     // C_a
    vec3 diffuse;     // C_d
    vec3 specular;    // C_s
    vec3 emitted;     // C_e
    float shininess;  // α, the shininess (the slider `alpha`)
};

struct Light {
    int type;             // kLightPoint, kLightDirectional, kLightSpot
    vec3 position;        // point, spot
    vec3 direction;       // "direction de la lumière", where it travels: directional, spot axis (d = −direction)
    vec3 ambient;         // I_a
    vec3 diffuse;         // I_d
    vec3 specular;        // I_s
    float spotCosCutoff;  // cos of the cone's half-angle (ms::math::spotCosCutoff)
    float spotExponent;   // falloff inside the cone
};

struct LightingOptions {
    bool ambient;              // add C_af
    bool diffuse;              // add C_df
    bool specular;             // add C_sf
    bool emitted;              // add C_e
    bool clampNDotD;           // use max(n • d, 0) in C_df
    bool specularBehindGuard;  // C_sf = 0 when n • d <= 0
    int specularModel;         // kSpecularPhong or kSpecularBlinnPhong
    bool clampFinal;           // C_f clamped to [0, 1]
};

struct LightTerms {
    vec3 ambient;   // C_a · I_a
    vec3 diffuse;   // C_d · I_d · (n • d) · spot factor
    vec3 specular;  // C_s · I_s · (v • r)^α · spot factor
};

struct LightingResult {
    vec3 ambient;    // Σ C_af   (zero when toggled off)
    vec3 diffuse;    // Σ C_df
    vec3 specular;   // Σ C_sf
    vec3 emitted;    // C_e
    vec3 unclamped;  // C_e + Σ (C_af + C_df + C_sf)
    vec3 color;      // C_f
};

// base^exponent for base >= 0; base <= 0 gives 0 (1 when exponent is 0). GLSL's pow is
// undefined for base <= 0, hence the guard (the C++ side has the same).
float powNonNegative(float base, float exponent) {
    return exponent <= 0.0 ? 1.0 : base <= 0.0 ? 0.0 : pow(base, exponent);
}

// Unit vector, or zero when a has (almost) no length.
vec3 unitOrZero(vec3 a) {
    float lengthSquared = dot(a, a);
    return lengthSquared > 1e-16 ? a * inversesqrt(lengthSquared) : vec3(0.0);  // ||a|| > 1e-8
}

LightTerms shadeLight(Material material, Light light, vec3 position, vec3 normal, vec3 viewDir,
                      LightingOptions options) {
#ifdef LIGHTING_OPTIONS
    options = LIGHTING_OPTIONS;
#endif
    LightTerms t;
    // ambient
    t.ambient = material.ambient * light.ambient;  // C_af = C_a · I_a
    t.diffuse = vec3(0.0);
    t.specular = vec3(0.0);

    vec3 n = unitOrZero(normal);
    vec3 v = unitOrZero(viewDir);
    vec3 toward = light.type == kLightDirectional ? -light.direction : light.position - position;
    vec3 lightDir = unitOrZero(toward);  // d
    // n or d of zero length: only the ambient term (below). With the guard on, n • d = 0 does that already.
    bool noDirection = !options.specularBehindGuard && (n == vec3(0.0) || lightDir == vec3(0.0));

    float spotFactor = 1.0;
    if (light.type == kLightSpot) {
        vec3 axis = unitOrZero(light.direction);
        float cosTheta = dot(-lightDir, axis);
        spotFactor = (axis == vec3(0.0) || cosTheta < light.spotCosCutoff)
                         ? 0.0
                         : powNonNegative(cosTheta, max(light.spotExponent, 0.0));
    }

    // diffuse
    float nDotD = dot(n, lightDir);
    float nDotDUsed = options.clampNDotD ? max(nDotD, 0.0) : nDotD;
    t.diffuse = material.diffuse * light.diffuse * nDotDUsed * spotFactor;  // C_df = C_d · I_d · (n • d)

    // specular
    vec3 reflectDir = 2.0 * nDotD * n - lightDir;  // r = 2 · (n • d) n − d
#ifdef SPECULAR_MODEL
    const int specularModel = SPECULAR_MODEL;
#else
    int specularModel = options.specularModel;
#endif
    float base;
    if (specularModel == kSpecularPhong) {
        base = dot(v, reflectDir);  // v • r
    } else {
        vec3 halfDir = unitOrZero(lightDir + v);  // h = (d + v) / ||d + v||
        if (halfDir == vec3(0.0)) halfDir = n;
        base = dot(n, halfDir);  // n • h
    }
    bool guarded = options.specularBehindGuard && nDotD <= 0.0;
    float specularFactor = guarded ? 0.0 : powNonNegative(base, material.shininess);  // 0 for v • r <= 0, 1 for α <= 0
    t.specular = material.specular * light.specular * specularFactor * spotFactor;  // C_sf = C_s · I_s · (v • r)^α
    if (noDirection) {
        t.diffuse = vec3(0.0);
        t.specular = vec3(0.0);
    }
    return t;
}

// The three terms one function each (common/lighting_terms.glsl): the references of the student
// exercise lighting_terms. `./run exercise lighting_terms` reads the student's file in their place
// and defines MS_EXERCISE_LIGHTING_TERMS, which makes shade() take the point and directional
// lights' terms from those functions (spot lights and the non-default options keep shadeLight's).
#ifndef TODO
#define TODO() msTodo = true
#endif
bool msTodo = false;  // set by an exercise stub's TODO()
#include "common/lighting_terms.glsl"
#ifdef MS_EXERCISE_LIGHTING_TERMS
LightTerms exerciseTerms(LightTerms t, Material material, Light light, vec3 position, vec3 normal, vec3 viewDir,
                         LightingOptions options) {
    bool courseModel = options.clampNDotD && options.specularBehindGuard && options.specularModel == kSpecularPhong;
    if (light.type == kLightSpot || !courseModel) return t;
    vec3 n = unitOrZero(normal);
    vec3 v = unitOrZero(viewDir);
    vec3 d = unitOrZero(light.type == kLightDirectional ? -light.direction : light.position - position);
    if (n == vec3(0.0) || d == vec3(0.0)) return t;
    t.ambient = ambientTerm(material.ambient, light.ambient);
    t.diffuse = diffuseTerm(material.diffuse, light.diffuse, n, d);
    t.specular = specularTerm(material.specular, light.specular, n, d, v, material.shininess);
    return t;
}
#endif

LightingResult shade(Material material, Light lights[kMaxLights], int lightCount, vec3 position,
                     vec3 normal, vec3 viewDir, LightingOptions options) {
#ifdef LIGHTING_OPTIONS
    options = LIGHTING_OPTIONS;
#endif
    LightingResult res;
    res.ambient = vec3(0.0);
    res.diffuse = vec3(0.0);
    res.specular = vec3(0.0);
    for (int i = 0; i < kMaxLights; ++i) {
#ifdef LIGHT_COUNT
        if (i >= LIGHT_COUNT) break;
#else
        if (i >= lightCount) break;
#endif
        Light light = lights[i];
#ifdef LIGHT_TYPES
        light.type = kLightTypes[i];
#endif
#ifdef LIGHT_AMBIENT
        light.ambient = kLightAmbient[i];
        light.diffuse = kLightDiffuse[i];
        light.specular = kLightSpecular[i];
#endif
        LightTerms t = shadeLight(material, light, position, normal, viewDir, options);
#ifdef MS_EXERCISE_LIGHTING_TERMS
        t = exerciseTerms(t, material, light, position, normal, viewDir, options);
#endif
        if (options.ambient) res.ambient += t.ambient;
        if (options.diffuse) res.diffuse += t.diffuse;
        if (options.specular) res.specular += t.specular;
    }
    // emitted
    res.emitted = options.emitted ? material.emitted : vec3(0.0);

    // final: C_f = C_af + C_df + C_sf (+ C_e)
    res.unclamped = res.emitted + res.ambient + res.diffuse + res.specular;
    res.color = options.clampFinal ? clamp(res.unclamped, 0.0, 1.0) : res.unclamped;
    return res;
}
