// Chapter 3.2 — the three terms of the illumination model, one function each: the references
// of the student exercise exercises/05_lighting/lighting_terms.glsl (same names, same
// signatures). n, d, v unit; the two cases the slide leaves implicit are handled as
// common/math/lighting.hpp does by default: max(n • d, 0), and no highlight when n • d <= 0.
//   ambient   C_af = C_a · I_a
//   diffuse   C_df = C_d · I_d · (n • d)
//   specular  C_sf = C_s · I_s · (v • r)^α      r = 2 · (n • d) n − d

vec3 ambientTerm(vec3 C_a, vec3 I_a) {
    return C_a * I_a;
}

vec3 diffuseTerm(vec3 C_d, vec3 I_d, vec3 n, vec3 d) {
    return C_d * I_d * max(dot(n, d), 0.0);
}

vec3 specularTerm(vec3 C_s, vec3 I_s, vec3 n, vec3 d, vec3 v, float alpha) {
    float nDotD = dot(n, d);
    if (nDotD <= 0.0) return vec3(0.0);  // the light is behind the surface: no highlight
    vec3 r = 2.0 * nDotD * n - d;
    float vDotR = max(dot(v, r), 0.0);
    float factor = alpha <= 0.0 ? 1.0 : (vDotR <= 0.0 ? 0.0 : pow(vDotR, alpha));
    return C_s * I_s * factor;
}
