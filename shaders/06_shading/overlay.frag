#version 330 core
// Chapter 3.3 — the overlays, blended over the shaded mesh in a second pass at the same depths:
// the wireframe and the iso-lines λi = 0.1, 0.2, ... They are kept out of the shading programs
// because llvmpipe runs the body of a branch on a uniform even when the uniform turns it off.

#include "06_shading/screen_linear.glsl"

uniform bool perspectiveCorrect;  // which λ the iso-lines follow
uniform bool wireframe;
uniform vec3 wireColor;
uniform bool lambdaLines;

smooth in vec3 cornerLambda;        // λ, perspective-correct
SCREEN_LINEAR in vec3 edgeLambda;   // λ, screen-linear
#ifdef GL_ES
smooth in float clipW;  // screenLinear()'s divisor (screen_linear.glsl)
#endif

out vec4 fragColor;  // premultiplied: blended with glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)

void main() {
    // λ iso-lines: evenly spaced on the surface with perspective correction, on the screen without
    float lineAlpha = 0.0;
    if (lambdaLines) {
        vec3 tenths = 10.0 * (perspectiveCorrect ? cornerLambda : screenLinear(edgeLambda));
        vec3 distPx = abs(fract(tenths - 0.5) - 0.5) / fwidth(tenths);
        lineAlpha = 0.7 * (1.0 - clamp(min(min(distPx.x, distPx.y), distPx.z), 0.0, 1.0));
    }
    // wireframe: dark where a screen-space λ is within about a pixel of 0
    float wireAlpha = 0.0;
    if (wireframe) {
        vec3 inside = smoothstep(vec3(0.0), 1.5 * fwidth(screenLinear(edgeLambda)), screenLinear(edgeLambda));
        wireAlpha = 1.0 - min(min(inside.x, inside.y), inside.z);
    }
    // mix(mix(C, white, lineAlpha), wireColor, wireAlpha) written as src + (1 − alpha)·C
    vec3 src = vec3(1.0) * lineAlpha * (1.0 - wireAlpha) + wireColor * wireAlpha;
    fragColor = vec4(src, 1.0 - (1.0 - lineAlpha) * (1.0 - wireAlpha));
}
