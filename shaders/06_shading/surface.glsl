// Chapter 3.3 — the lighting model of chapter 3.2 (common/lighting.glsl) evaluated at one
// surface point: the GLSL twin of the VertexShade the C++ side hands to ms::math::shadePoint.
// The shading modes differ only in *where* they call it: at the vertices or per fragment.
// Include after common/lighting.glsl.

uniform Material material;
uniform Light lights[kMaxLights];
uniform int lightCount;
uniform LightingOptions options;
uniform vec3 eyePos;
uniform bool lit;  // false: the intrinsic colour itself (the single-triangle view)

// The modes, numbered as ms::math::ShadingMode.
const int kFlatMean = 0;        // course: mean of the three vertex colours
const int kGouraud = 1;         // course: lit at the vertices, colours interpolated
const int kPhong = 2;           // course: normals and colours interpolated, lit per fragment
const int kFlatProvoking = 3;   // OpenGL `flat`: the provoking (last) vertex's colour
const int kFlatFaceNormal = 4;  // lit per fragment with the face normal

// C = lighting(P, n) with the vertex's intrinsic colour as C_a and C_d.
vec3 shadeAt(vec3 position, vec3 normal, vec3 color) {
    if (!lit) return color;
    Material m = material;
    m.ambient *= color;
    m.diffuse *= color;
    return shade(m, lights, lightCount, position, normal, unitOrZero(eyePos - position), options).color;
}
