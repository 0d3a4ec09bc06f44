// Chapter 3.3 — vertex stage of every shading mode, included by <mode>.vert after it
// defines SHADING_MODE. The modes that light at the vertices
// (flat, Gouraud, provoking vertex) do it here; Phong and face-normal light in shading_frag.glsl.
//
// The mesh is a triangle soup: soup vertices 3t, 3t+1, 3t+2 are triangle t, so each
// triangle's last (provoking) vertex can read its two partners from `corners` and carry
// per-triangle values through `flat` varyings.

#include "06_shading/screen_linear.glsl"

invariant gl_Position;  // the overlay pass must land on exactly the same depths

layout(location = 0) in vec3 inPosition;  // model space
layout(location = 1) in vec3 inNormal;    // unit, model space
layout(location = 2) in vec3 inColor;     // intrinsic colour of the vertex

uniform mat4 model;
uniform mat3 normalMatrix;  // inverse transpose of model's 3x3
uniform mat4 viewProj;
uniform TexelArray corners;
#if SHADING_MODE == FLAT_MEAN
uniform bool flatFromCpu;          // ./run exercise flat_mean: the triangle's colour from C++ ...
uniform TexelArray flatColors;  // ... one texel per triangle
#endif  // soup vertex i: texels 3i, 3i+1, 3i+2 = position, normal, colour

// Interpolated with perspective correction (smooth) and screen-linearly (noperspective);
// the fragment shader picks one set (perspective_correct).
smooth out vec3 posWorld;
smooth out vec3 normalWorld;
smooth out vec3 colorSmooth;
smooth out vec3 litSmooth;
SCREEN_LINEAR out vec3 posLinear;
SCREEN_LINEAR out vec3 normalLinear;
SCREEN_LINEAR out vec3 colorLinear;
SCREEN_LINEAR out vec3 litLinear;
// Per triangle: only the provoking vertex's value reaches the fragments.
flat out vec3 litMean;      // flat: (C1 + C2 + C3) / 3
flat out vec3 litVertex;    // provoking vertex: its own lit colour
flat out vec3 faceNormal;   // normalize((B - A) x (C - A)), world space
flat out vec3 litCorner1, litCorner2, litCorner3;  // Gouraud: C1, C2, C3, interpolated by gouraudColor per fragment
smooth out vec3 cornerLambda;       // λ of the fragment, perspective-correct
SCREEN_LINEAR out vec3 edgeLambda;  // λ of the fragment, screen-linear (also the wireframe's)
#ifdef GL_ES
smooth out float clipW;  // the w that screenLinear() divides by (screen_linear.glsl)
#endif

struct Corner {
    vec3 position;  // world space
    vec3 normal;
    vec3 color;
};

Corner cornerAt(int soupIndex) {
    Corner c;
    c.position = (model * vec4(texelAt(corners, 3 * soupIndex).xyz, 1.0)).xyz;
    c.normal = normalize(normalMatrix * texelAt(corners, 3 * soupIndex + 1).xyz);
    c.color = texelAt(corners, 3 * soupIndex + 2).rgb;
    return c;
}

void main() {
    vec3 position = (model * vec4(inPosition, 1.0)).xyz;
    vec3 normal = normalize(normalMatrix * inNormal);
    posWorld = position;
    posLinear = position;
    normalWorld = normal;
    normalLinear = normal;
    colorSmooth = inColor;
    colorLinear = inColor;

    // Provoking vertex: the lighting at this vertex (Gouraud lights its three corners below)
#if SHADING_MODE == FLAT_PROVOKING
    vec3 litHere = shadeAt(position, normal, inColor);
#else
    vec3 litHere = vec3(0.0);
#endif
    litSmooth = litHere;
    litLinear = litHere;
    litVertex = litHere;

    // flat and face normal: the whole triangle, computed once, by its provoking vertex
    int corner = gl_VertexID % 3;
    edgeLambda = vec3(corner == 0, corner == 1, corner == 2);
    cornerLambda = edgeLambda;
    litMean = vec3(0.0);
    faceNormal = vec3(0.0, 0.0, 1.0);
    litCorner1 = litCorner2 = litCorner3 = vec3(0.0);
    if (corner == 2) {
        Corner a = cornerAt(gl_VertexID - 2), b = cornerAt(gl_VertexID - 1), c = cornerAt(gl_VertexID);
        vec3 n = cross(b.position - a.position, c.position - a.position);
        if (length(n) > 0.0) faceNormal = normalize(n);
#if SHADING_MODE == GOURAUD
        litCorner1 = shadeAt(a.position, a.normal, a.color);
        litCorner2 = shadeAt(b.position, b.normal, b.color);
        litCorner3 = shadeAt(c.position, c.normal, c.color);
#endif
#if SHADING_MODE == FLAT_MEAN
        litMean = (shadeAt(a.position, a.normal, a.color) + shadeAt(b.position, b.normal, b.color) +
                   shadeAt(c.position, c.normal, c.color)) / 3.0;
        if (flatFromCpu) litMean = texelAt(flatColors, gl_VertexID / 3).rgb;
#endif
    }
    gl_Position = viewProj * vec4(position, 1.0);
#ifdef GL_ES  // no noperspective: each screen-linear value goes out times w (screen_linear.glsl)
    clipW = gl_Position.w;
    posLinear *= clipW;
    normalLinear *= clipW;
    colorLinear *= clipW;
    litLinear *= clipW;
    edgeLambda *= clipW;
#endif
}
