// Chapter 3.2 — "Calcul d'illumination (2/2)", written out term by term.
#include "math/lighting.hpp"

#include "math/course.hpp"

#include <algorithm>
#include <cmath>

namespace ms::math {

namespace {

// Below this length a vector has no direction.
constexpr float kDirectionEps = 1e-8f;

float dot3(const glm::vec3& a, const glm::vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Unit vector, or zero when a has (almost) no length.
glm::vec3 unitOrZero(const glm::vec3& a) {
    const float len = std::sqrt(dot3(a, a));
    return len > kDirectionEps ? a / len : glm::vec3(0.0f);
}

// base^exponent for base >= 0; a base <= 0 gives 0 (1 when exponent is 0, as 0^0 = 1).
// The GLSL side has the same guard: GLSL's pow is undefined for base <= 0.
float powNonNegative(float base, float exponent) {
    if (exponent <= 0.0f) return 1.0f;
    if (base <= 0.0f) return 0.0f;
    return std::pow(base, exponent);
}

}  // namespace

glm::vec3 viewDirTowards(const glm::vec3& eyePos, const glm::vec3& position) {
    const glm::vec3 v = unitOrZero(eyePos - position);
    return v == glm::vec3(0.0f) ? glm::vec3(0.0f, 0.0f, 1.0f) : v;
}

glm::vec3 lightDirAt(const Light& light, const glm::vec3& position, LightFlag* flag) {
    // d points from the surface towards the source: towards its position for a point or spot,
    // against the direction of travel for a directional light.
    const glm::vec3 toward =
        light.type == LightType::Directional ? -light.direction : light.position - position;
    const glm::vec3 d = unitOrZero(toward);
    if (flag) {
        *flag = LightFlag::Ok;
        if (d == glm::vec3(0.0f))
            *flag = light.type == LightType::Directional ? LightFlag::DegenerateDirection
                                                         : LightFlag::LightAtPoint;
    }
    return d;
}

glm::vec3 ambientTerm(const glm::vec3& objectAmbient, const glm::vec3& lightAmbient) {
    return objectAmbient * lightAmbient;  // C_af = C_a · I_a
}

glm::vec3 reflectDirOf(const glm::vec3& normal, const glm::vec3& lightDir) {
    // r = 2 · (n • d) n − d
    return 2.0f * dot3(normal, lightDir) * normal - lightDir;
}

glm::vec3 halfDirOf(const glm::vec3& lightDir, const glm::vec3& viewDir, const glm::vec3& normal) {
    const glm::vec3 h = unitOrZero(lightDir + viewDir);
    return h == glm::vec3(0.0f) ? normal : h;
}

float spotCosCutoff(const Light& light) {
    const float cutoffDeg = std::clamp(light.spotCutoffDeg, 0.0f, 90.0f);
    return std::cos(glm::radians(cutoffDeg));
}

float spotFactorOf(const Light& light, const glm::vec3& lightDir, float* cosAngle) {
    if (cosAngle) *cosAngle = 1.0f;
    if (light.type != LightType::Spot) return 1.0f;
    // θ is the angle between the spot axis and the ray from the light to the point, −d.
    const glm::vec3 axis = unitOrZero(light.direction);
    const float cosTheta = dot3(-lightDir, axis);
    if (cosAngle) *cosAngle = cosTheta;
    if (axis == glm::vec3(0.0f) || lightDir == glm::vec3(0.0f)) return 0.0f;
    if (cosTheta < spotCosCutoff(light)) return 0.0f;  // outside the cone
    return powNonNegative(cosTheta, std::max(light.spotExponent, 0.0f));
}

LightTerms shadeLight(const Material& material, const Light& light, const SurfacePoint& point,
                      const LightingOptions& options) {
    LightTerms t;

    // ambient: C_af = C_a · I_a (no direction involved)
    t.ambient = ambientTerm(material.ambient, light.ambient);

    const glm::vec3 n = unitOrZero(point.normal);
    const glm::vec3 v = unitOrZero(point.viewDir);
    if (n == glm::vec3(0.0f)) {
        t.flag = LightFlag::DegenerateNormal;
        return t;
    }
    if (light.type == LightType::Spot && unitOrZero(light.direction) == glm::vec3(0.0f)) {
        t.flag = LightFlag::DegenerateDirection;
        return t;
    }
    t.lightDir = lightDirInCourse(light, point.position, &t.flag);  // the course's table, as below
    if (t.flag != LightFlag::Ok) return t;
    const glm::vec3& d = t.lightDir;

    t.ambient = course().ambientOf(material.ambient, light.ambient, n, d);
    t.spotFactor = spotFactorInCourse(light, d, &t.spotCosAngle);
    if (light.type == LightType::Spot && t.spotFactor == 0.0f &&
        t.spotCosAngle < spotCosCutoff(light))
        t.flag = LightFlag::OutsideSpotCone;

    // diffuse: C_df = C_d · I_d · (n • d)
    t.nDotD = dot3(n, d);
    t.nDotDUsed = options.clampNDotD ? std::max(t.nDotD, 0.0f) : t.nDotD;
    t.diffuse = material.diffuse * light.diffuse * t.nDotDUsed * t.spotFactor;

    // specular: C_sf = C_s · I_s · (v • r)^α, r = 2 · (n • d) n − d  (or Blinn-Phong: (n • h)^α)
    t.reflectDir = course().reflectDirOf(n, d);  // the course's table: ./run exercise reflect_dir
    t.halfDir = course().halfDirOf(d, v, n);
    t.vDotR = dot3(v, t.reflectDir);
    t.nDotH = dot3(n, t.halfDir);
    const float base = options.specularModel == SpecularModel::Phong ? t.vDotR : t.nDotH;
    t.specularBase = std::max(base, 0.0f);
    t.specularGuarded = options.specularBehindGuard && t.nDotD <= 0.0f;
    t.specularFactor =
        t.specularGuarded ? 0.0f : powNonNegative(t.specularBase, std::max(material.shininess, 0.0f));
    t.specular = material.specular * light.specular * t.specularFactor * t.spotFactor;
    return t;
}

LightingResult shade(const Material& material, std::span<const Light> lights,
                     const SurfacePoint& point, const LightingOptions& options) {
    LightingResult res;
    res.tooManyLights = lights.size() > static_cast<std::size_t>(kMaxLights);
    res.lightCount = static_cast<int>(std::min(lights.size(), static_cast<std::size_t>(kMaxLights)));
    for (int i = 0; i < res.lightCount; ++i) {
        const LightTerms& t = res.perLight[i] = shadeLight(material, lights[i], point, options);
        if (options.ambient) res.ambient += t.ambient;
        if (options.diffuse) res.diffuse += t.diffuse;
        if (options.specular) res.specular += t.specular;
    }
    // emitted: the object's own colour, added once, not per light
    if (options.emitted) res.emitted = material.emitted;

    // final: C_f = C_af + C_df + C_sf (+ C_e), per channel
    res.unclamped = res.emitted + res.ambient + res.diffuse + res.specular;
    res.saturated = glm::greaterThan(res.unclamped, glm::vec3(1.0f));
    res.negative = glm::lessThan(res.unclamped, glm::vec3(0.0f));
    res.color = options.clampFinal ? glm::clamp(res.unclamped, 0.0f, 1.0f) : res.unclamped;
    return res;
}

}  // namespace ms::math
