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

// The modes, numbered as ms::math::ShadingMode. Each program is compiled for one mode
// (SHADING_MODE, set by flat.vert, gouraud.frag, ...): llvmpipe, like many GPUs, runs both
// sides of a branch on a uniform, so one program for all modes would cost them all the same.
#define FLAT_MEAN 0         // course: mean of the three vertex colours
#define GOURAUD 1           // course: lit at the vertices, colours interpolated
#define PHONG 2             // course: normals and colours interpolated, lit per fragment
#define FLAT_PROVOKING 3    // OpenGL `flat`: the provoking (last) vertex's colour
#define FLAT_FACE_NORMAL 4  // lit per fragment with the face normal
#define OVERLAY 5           // not a mode: the wireframe / λ iso-line pass (overlay.vert)

// C = lighting(P, n) with the vertex's intrinsic colour as C_a and C_d.
vec3 shadeAt(vec3 position, vec3 normal, vec3 color) {
    Material m = material;
    m.ambient *= color;
    m.diffuse *= color;
    // shade() makes n and v unit
    vec3 c = shade(m, lights, lightCount, position, normal, eyePos - position, options).color;
    return lit ? c : color;  // a select: no branch around the lighting
}
