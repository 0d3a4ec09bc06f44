// Chapter 3.3 — Gouraud's interpolation, written out: the reference of the student exercise
// exercises/06_shading/gouraud.glsl (common/math/interpolation.hpp, interpolate()).
//   C(P) = λ1·C1 + λ2·C2 + λ3·C3,  λ1 + λ2 + λ3 = 1

vec3 gouraudColor(vec3 lambda, vec3 C1, vec3 C2, vec3 C3) {
    return lambda.x * C1 + lambda.y * C2 + lambda.z * C3;
}
