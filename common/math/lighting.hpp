// Chapter 3.1–3.2 — the illumination model (slides "Modèle d'illumination (1/3)–(3/3)",
// "Calcul d'illumination (1/2)–(2/2)").
//
//   Notations: C_xf final colour, C_x object colour, I_x light colour,
//              n surface normal, d direction of the light source ("la direction de la source de
//              lumière": from the point towards the light), v direction of the viewpoint;
//              ‖n‖ = ‖d‖ = ‖v‖ = 1 and 0 ≤ C_x, I_x ≤ 1.
//
//   ambient                C_af = C_a · I_a
//   diffuse  (Lambert)     C_df = C_d · I_d · (n • d)
//   specular (Phong)       C_sf = C_s · I_s · (v • r)^α      r = 2 · (n • d) n − d
//   final                  C_f  = C_af + C_df + C_sf
//   computed per primary colour: red, green and blue (glm::vec3 products are per channel).
//
// What the slides leave implicit is an explicit option here, so that the demo can show it:
//   - the object's emitted colour C_e ("couleur émise", listed among the common properties),
//     added once as its own term, off by default;
//   - clamping n • d at 0 (without it, light "subtracts" on the dark side);
//   - the specular-behind guard: no highlight when the light is behind the surface (n • d <= 0);
//   - Blinn-Phong, (n • h)^α with h = (d + v) / ‖d + v‖, the half vector that fixed-function
//     OpenGL used, as an alternative to the course's Phong (v • r)^α;
//   - the final colour clamped to [0, 1] (result says which channels saturated).
// Always applied, because the alternative is undefined: v • r and n • h are clamped at 0
// before the power (a negative base to a fractional α has no real value).
//
// Light types ("ponctuelle, directionnelle, spot"): point (position), directional (direction),
// spot (position, direction, cutoff angle, falloff exponent). The spot factor follows
// fixed-function OpenGL: (cos θ)^exponent inside the cone (θ between the spot axis and the ray
// from the light to the point), 0 outside. It scales that light's diffuse and specular terms;
// the ambient term stays C_a · I_a, exactly as the slide writes it. No distance attenuation
// (the course has none). Beyond the slide's one source: shade() sums each light's three terms,
// its ambient C_a · I_a included (one ambient term per light; the demo says so where it shows it).
//
// All vectors are in one space of the caller's choosing (the demos use world space).
// shaders/common/lighting.glsl is the same model in GLSL, with the same names.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <span>

namespace ms::math {

// Up to this many lights are summed (the GLSL side has the same array size).
constexpr int kMaxLights = 4;

// The object's side of the "propriétés communes (objet et source de lumière)" (its colours C_x;
// the light has its I_x) and its shininess α. The slide's "propriétés intrinsèques aux objets" is
// the normal n, which comes with the SurfacePoint.
struct Material {
    glm::vec3 ambient{0.2f};   // C_a
    glm::vec3 diffuse{0.8f};   // C_d
    glm::vec3 specular{1.0f};  // C_s
    glm::vec3 emitted{0.0f};   // C_e
    float shininess = 32.0f;   // α, the shininess: "brillance de l'objet" (>= 0); the slider is `alpha`
};

// "Type de source lumineuse : ponctuelle, directionnelle, spot".
enum class LightType { Point = 0, Directional = 1, Spot = 2 };

// "Propriétés propres à la lumière environnante".
struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f, 0.0f, 5.0f};    // point, spot
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // "direction de la lumière", where it travels: directional, spot axis
                                             // (the slide's d, towards the source, is −direction for a
                                             // directional light)
    glm::vec3 ambient{1.0f};                 // I_a
    glm::vec3 diffuse{1.0f};                 // I_d
    glm::vec3 specular{1.0f};                // I_s
    float spotCutoffDeg = 30.0f;             // half-angle of the cone, in [0, 90]
    float spotExponent = 0.0f;               // falloff inside the cone (>= 0)
};

// The specular model selector.
enum class SpecularModel { Phong = 0, BlinnPhong = 1 };

// Which terms are added, and what is done about the cases the formula leaves implicit.
struct LightingOptions {
    bool ambient = true;                  // add C_af
    bool diffuse = true;                  // add C_df
    bool specular = true;                 // add C_sf
    bool emitted = false;                 // add C_e
    bool clampNDotD = true;               // use max(n • d, 0) in C_df
    bool specularBehindGuard = true;      // C_sf = 0 when n • d <= 0
    SpecularModel specularModel = SpecularModel::Phong;
    bool clampFinal = true;               // C_f clamped to [0, 1]
};

// Why a light contributed nothing, when it did not (the demo explains these).
enum class LightFlag {
    Ok = 0,
    DegenerateNormal,   // n had zero length: no direction to light
    LightAtPoint,       // point/spot light at the surface point: d undefined
    DegenerateDirection,  // directional/spot light with a zero direction
    OutsideSpotCone,    // spot: the point is outside the cone
};

// One light's terms and every intermediate quantity, for the probe readout.
// ambient/diffuse/specular are what the formula gives under the options' clamp, guard and
// model choices, whether or not the term toggles add them to the final colour.
struct LightTerms {
    LightFlag flag = LightFlag::Ok;
    glm::vec3 lightDir{0.0f};    // d, unit, from the surface point towards the light
    glm::vec3 reflectDir{0.0f};  // r = 2 · (n • d) n − d, with the raw n • d
    glm::vec3 halfDir{0.0f};     // h = (d + v) / ‖d + v‖ (n when d + v = 0)
    float nDotD = 0.0f;          // n • d, raw (negative when the light is behind)
    float nDotDUsed = 0.0f;      // the factor C_df used: max(n • d, 0) or the raw value
    float vDotR = 0.0f;          // v • r, raw
    float nDotH = 0.0f;          // n • h, raw
    float specularBase = 0.0f;   // max(v • r, 0) or max(n • h, 0), the base raised to α
    float specularFactor = 0.0f;  // specularBase^α, or 0 if the behind-guard fired
    bool specularGuarded = false;  // true when the behind-guard zeroed the specular term
    float spotFactor = 1.0f;     // 1 for point and directional lights
    float spotCosAngle = 1.0f;   // spot: cos θ between the axis and the ray light -> point
    glm::vec3 ambient{0.0f};     // C_a · I_a
    glm::vec3 diffuse{0.0f};     // C_d · I_d · (n • d) · spotFactor
    glm::vec3 specular{0.0f};    // C_s · I_s · specularFactor · spotFactor
};

// The sum over lights, term by term, and the final colour.
// ambient/diffuse/specular/emitted are the contributions actually added (zero when toggled off).
struct LightingResult {
    int lightCount = 0;                        // lights evaluated (at most kMaxLights)
    bool tooManyLights = false;                // more than kMaxLights were passed; extras ignored
    std::array<LightTerms, kMaxLights> perLight{};
    glm::vec3 ambient{0.0f};    // Σ C_af
    glm::vec3 diffuse{0.0f};    // Σ C_df
    glm::vec3 specular{0.0f};   // Σ C_sf
    glm::vec3 emitted{0.0f};    // C_e
    glm::vec3 unclamped{0.0f};  // C_e + Σ (C_af + C_df + C_sf), before any final clamp
    glm::vec3 color{0.0f};      // C_f: unclamped, clamped to [0, 1] if options.clampFinal
    glm::bvec3 saturated{false};  // per channel: unclamped > 1
    glm::bvec3 negative{false};   // per channel: unclamped < 0 (only without the n • d clamp)
};

// The surface point as the lighting model sees it.
struct SurfacePoint {
    glm::vec3 position{0.0f};  // where the point is
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // n (normalised here; need not be unit)
    glm::vec3 viewDir{0.0f, 0.0f, 1.0f};  // v, towards the viewer (normalised here)
};

// v for a viewer at eyePos: the unit vector from the point to the eye (+z if they coincide).
glm::vec3 viewDirTowards(const glm::vec3& eyePos, const glm::vec3& position);

// d for a light at a surface point (unit, towards the light). Sets *flag when undefined, and
// then returns the zero vector.
glm::vec3 lightDirAt(const Light& light, const glm::vec3& position, LightFlag* flag = nullptr);

// "Éclairage ambiant": C_af = C_a · I_a, per channel. No n, no d: the ambient light comes from
// everywhere (the exercise ambient_term gives the student both, to see whether they are used).
glm::vec3 ambientTerm(const glm::vec3& objectAmbient, const glm::vec3& lightAmbient);

// r = 2 · (n • d) n − d: the mirror of d about n (n and d unit).
glm::vec3 reflectDirOf(const glm::vec3& normal, const glm::vec3& lightDir);

// h = (d + v) / ‖d + v‖; n when d + v = 0 (light exactly opposite the viewer).
glm::vec3 halfDirOf(const glm::vec3& lightDir, const glm::vec3& viewDir, const glm::vec3& normal);

// cos of the spot cutoff: the one place where the cutoff's degrees become radians.
float spotCosCutoff(const Light& light);

// Spot factor at a point, given d: (cos θ)^exponent inside the cone, 0 outside; 1 for the
// other light types. Writes cos θ to *cosAngle when given.
float spotFactorOf(const Light& light, const glm::vec3& lightDir, float* cosAngle = nullptr);

// One light: all terms and intermediates.
LightTerms shadeLight(const Material& material, const Light& light, const SurfacePoint& point,
                      const LightingOptions& options = {});

// Up to kMaxLights lights summed, plus the emitted colour, toggles and final clamp applied.
LightingResult shade(const Material& material, std::span<const Light> lights,
                     const SurfacePoint& point, const LightingOptions& options = {});

}  // namespace ms::math
