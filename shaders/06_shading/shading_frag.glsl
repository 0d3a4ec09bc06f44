// Chapter 3.3 — fragment stage: what each mode does with the interpolated values; included
// by <mode>.frag after it defines SHADING_MODE.

#include "06_shading/screen_linear.glsl"

uniform bool perspectiveCorrect;  // false: every value interpolated screen-linearly

smooth in vec3 posWorld;
smooth in vec3 normalWorld;
smooth in vec3 colorSmooth;
smooth in vec3 litSmooth;
SCREEN_LINEAR in vec3 posLinear;
SCREEN_LINEAR in vec3 normalLinear;
SCREEN_LINEAR in vec3 colorLinear;
SCREEN_LINEAR in vec3 litLinear;
flat in vec3 litMean;
flat in vec3 litVertex;
flat in vec3 faceNormal;
flat in vec3 litCorner1, litCorner2, litCorner3;
smooth in vec3 cornerLambda;       // λ of the fragment, perspective-correct
SCREEN_LINEAR in vec3 edgeLambda;  // λ of the fragment, screen-linear
#ifdef GL_ES
smooth in float clipW;  // screenLinear()'s divisor (screen_linear.glsl)
#endif
#if SHADING_MODE == GOURAUD
// gouraudColor(λ, C1, C2, C3): the course's interpolation, written out (the reference, or the
// student's exercises/06_shading/gouraud.glsl under ./run exercise gouraud).
#include "common/gouraud.glsl"
#endif

out vec4 fragColor;

vec3 pick(vec3 perspectiveValue, vec3 linearValue) {
#ifdef PERSPECTIVE_CORRECT  // a variant made for one choice (shading.cpp): the other values are not interpolated at all
    return PERSPECTIVE_CORRECT != 0 ? perspectiveValue : linearValue;
#else
    return perspectiveCorrect ? perspectiveValue : linearValue;
#endif
}

void main() {
    vec3 position = pick(posWorld, screenLinear(posLinear));
    vec3 color = pick(colorSmooth, screenLinear(colorLinear));
#if SHADING_MODE == FLAT_MEAN
    // flat: C = (C1 + C2 + C3) / 3, the same everywhere in the triangle
    vec3 c = litMean;
#elif SHADING_MODE == GOURAUD
    // Gouraud: C = λ1·C1 + λ2·C2 + λ3·C3, the λ of this fragment (perspective-correct or not)
    vec3 c = gouraudColor(pick(cornerLambda, screenLinear(edgeLambda)), litCorner1, litCorner2, litCorner3);
#elif SHADING_MODE == PHONG
    // Phong: n = normalize(λ1·n1 + λ2·n2 + λ3·n3), then the lighting here
    vec3 n = pick(normalWorld, screenLinear(normalLinear));
    n = dot(n, n) > 1e-12 ? n : faceNormal;  // ||n|| > 1e-6; shade() makes it unit
    vec3 c = shadeAt(position, n, color);
#elif SHADING_MODE == FLAT_PROVOKING
    // OpenGL `flat`: the provoking vertex's colour
    vec3 c = litVertex;
#else
    // face normal: the lighting here, with n = normalize((B - A) x (C - A))
    vec3 c = shadeAt(position, faceNormal, color);
#endif
    fragColor = vec4(c, 1.0);  // the wireframe and λ iso-lines come in a second pass: overlay.frag
}
