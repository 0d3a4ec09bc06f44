// Colour as a reader sees it: WCAG's relative luminance and contrast ratio, CIELAB and ΔE,
// the common colour-vision deficiencies (Machado, Oliveira & Fernandes 2009) and a washed-out
// projector. The themes (core/theme.hpp) are chosen and checked with these. No GL, no UI.
#pragma once

#include <glm/glm.hpp>

namespace ms::colour {

// sRGB transfer function (IEC 61966-2-1): an encoded channel in [0, 1] to linear light, and back.
float toLinear(float encoded);
float toEncoded(float linear);  // clamped to [0, 1]
glm::vec3 toLinear(const glm::vec3& srgb);
glm::vec3 toEncoded(const glm::vec3& linear);

// WCAG 2.x: L = 0.2126 R + 0.7152 G + 0.0722 B (linear), ratio (L1 + 0.05) / (L2 + 0.05), L1 the lighter.
double relativeLuminance(const glm::vec3& srgb);
double contrastRatio(const glm::vec3& a, const glm::vec3& b);

// `top` with its alpha over an opaque `bottom`, as GL's SRC_ALPHA, ONE_MINUS_SRC_ALPHA blend
// computes it on encoded values.
glm::vec3 over(const glm::vec4& top, const glm::vec3& bottom);

// CIE 1976 L*a*b* (D65 white) and the Euclidean ΔE*ab between two sRGB colours.
glm::vec3 toLab(const glm::vec3& srgb);
double deltaE(const glm::vec3& a, const glm::vec3& b);

enum class Deficiency { Protanopia, Deuteranopia, Tritanopia };
// What a dichromat sees: Machado et al. 2009's severity-1.0 matrix applied in linear RGB.
glm::vec3 simulate(const glm::vec3& srgb, Deficiency d);

// A projector in a lit room: `level` of white added to every pixel's light (0.45: black at
// 45 % of white before renormalising), then scaled back into [0, 1].
glm::vec3 washOut(const glm::vec3& srgb, float level);

// `c` moved toward black or white (whichever of the two reaches it) until its contrast with
// `background` is at least `ratio`; `c` itself when it already is. Keeps the hue's direction.
glm::vec3 withContrast(const glm::vec3& c, const glm::vec3& background, double ratio);

}  // namespace ms::colour
