// Chapter 3.3 — what the shading programs need that GLSL ES 3.00 (WebGL 2) lacks, written once for
// both GLSLs; included by shading_vert.glsl, shading_frag.glsl and overlay.frag. Desktop GLSL: the
// same tokens as before (noperspective, samplerBuffer, texelFetch).
//
// Screen-linear interpolation, the slide's λi without the w's. GLSL ES has no `noperspective`: a
// value v leaves the vertex stage as v·w, beside w (clipW), both interpolated with perspective
// correction, and the fragment stage divides: (Σ λi' vi·wi) / (Σ λi' wi) = Σ λi vi, since
// λi' = (λi / wi) / Σ (λj / wj). SCREEN_LINEAR qualifies those values, screenLinear(v) reads one.
//
// The soup's texels (buffer_texture.hpp): a buffer texture read by index. WebGL 2 has none: the
// same texels fill the rows of a 2D texture there, texel i at (i % width, i / width).
#ifdef GL_ES
#define SCREEN_LINEAR smooth
#define screenLinear(v) ((v) / clipW)
#define TexelArray highp sampler2D
vec4 texelAt(TexelArray texels, int i) {
    int width = textureSize(texels, 0).x;
    return texelFetch(texels, ivec2(i % width, i / width), 0);
}
#else
#define SCREEN_LINEAR noperspective
#define screenLinear(v) (v)
#define TexelArray samplerBuffer
#define texelAt texelFetch
#endif
