#include "core/colour.hpp"

#include <algorithm>
#include <cmath>

namespace ms::colour {

float toLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

float toEncoded(float l) {
    l = std::clamp(l, 0.0f, 1.0f);
    return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 toLinear(const glm::vec3& c) { return {toLinear(c.r), toLinear(c.g), toLinear(c.b)}; }
glm::vec3 toEncoded(const glm::vec3& l) { return {toEncoded(l.r), toEncoded(l.g), toEncoded(l.b)}; }

double relativeLuminance(const glm::vec3& srgb) {
    const glm::vec3 l = toLinear(glm::clamp(srgb, 0.0f, 1.0f));
    return 0.2126 * l.r + 0.7152 * l.g + 0.0722 * l.b;
}

double contrastRatio(const glm::vec3& a, const glm::vec3& b) {
    const double la = relativeLuminance(a), lb = relativeLuminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

glm::vec3 over(const glm::vec4& top, const glm::vec3& bottom) {
    return glm::vec3(top) * top.a + bottom * (1.0f - top.a);
}

glm::vec3 toLab(const glm::vec3& srgb) {
    const glm::vec3 l = toLinear(glm::clamp(srgb, 0.0f, 1.0f));
    // sRGB primaries to XYZ (D65), normalised by the white point.
    const double x = (0.4124 * l.r + 0.3576 * l.g + 0.1805 * l.b) / 0.95047;
    const double y = 0.2126 * l.r + 0.7152 * l.g + 0.0722 * l.b;
    const double z = (0.0193 * l.r + 0.1192 * l.g + 0.9505 * l.b) / 1.08883;
    auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
    const double fx = f(x), fy = f(y), fz = f(z);
    return {float(116.0 * fy - 16.0), float(500.0 * (fx - fy)), float(200.0 * (fy - fz))};
}

double deltaE(const glm::vec3& a, const glm::vec3& b) { return double(glm::length(toLab(a) - toLab(b))); }

glm::vec3 simulate(const glm::vec3& srgb, Deficiency d) {
    // Machado, Oliveira & Fernandes, "A physiologically-based model for simulation of color
    // vision deficiency", IEEE TVCG 2009, severity 1.0 (rows as printed; glm is column-major).
    static constexpr float kMatrix[3][3][3] = {
        {{0.152286f, 1.052583f, -0.204868f}, {0.114503f, 0.786281f, 0.099216f}, {-0.003882f, -0.048116f, 1.051998f}},
        {{0.367322f, 0.860646f, -0.227968f}, {0.280085f, 0.672501f, 0.047413f}, {-0.011820f, 0.042940f, 0.968881f}},
        {{1.255528f, -0.076749f, -0.178779f}, {-0.078411f, 0.930809f, 0.147602f}, {0.004733f, 0.691367f, 0.303900f}},
    };
    const auto& m = kMatrix[int(d)];
    const glm::vec3 l = toLinear(glm::clamp(srgb, 0.0f, 1.0f));
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) out[i] = m[i][0] * l.r + m[i][1] * l.g + m[i][2] * l.b;
    return toEncoded(out);
}

glm::vec3 washOut(const glm::vec3& srgb, float level) {
    return toEncoded((toLinear(glm::clamp(srgb, 0.0f, 1.0f)) + glm::vec3(level)) / (1.0f + level));
}

glm::vec3 withContrast(const glm::vec3& c, const glm::vec3& background, double ratio) {
    if (contrastRatio(c, background) >= ratio) return c;
    // Toward white when the background is dark, toward black when it is light; bisect the mix.
    const glm::vec3 target = relativeLuminance(background) < 0.18 ? glm::vec3(1.0f) : glm::vec3(0.0f);
    if (contrastRatio(target, background) < ratio) return target;  // the most there is
    float lo = 0.0f, hi = 1.0f;
    for (int i = 0; i < 24; ++i) {
        const float mid = 0.5f * (lo + hi);
        (contrastRatio(glm::mix(c, target, mid), background) >= ratio ? hi : lo) = mid;
    }
    return glm::mix(c, target, hi);
}

}  // namespace ms::colour
