// Chapter 3.2 — the illumination model per fragment (shaders/common/lighting.glsl).
// Output 0 is the colour; outputs 1 and 2 (world position and normal) are read back by the
// pixel probe, which renders into float targets with the variant that defines PROBE_OUTPUTS;
// the screen has only output 0.
#version 330 core

#include "common/lighting.glsl"

in vec3 posWorld;
in vec3 normalWorld;

uniform Material material;
uniform Light lights[kMaxLights];
uniform int lightCount;
uniform LightingOptions options;
uniform vec3 eyePos;

layout(location = 0) out vec4 fragColor;
#ifdef PROBE_OUTPUTS
layout(location = 1) out vec4 probePosition;
layout(location = 2) out vec4 probeNormal;
#endif

void main() {
    vec3 n = normalize(normalWorld);
    vec3 viewDir = unitOrZero(eyePos - posWorld);  // v
    LightingResult res = shade(material, lights, lightCount, posWorld, n, viewDir, options);
    vec3 color = res.color;
#ifdef SHOW_SATURATION
    // diagonal hatching: magenta where a channel exceeds 1, cyan where one is below 0 (the parameter
    // show_saturation picks the variant: llvmpipe runs the body of an `if` on a uniform that is
    // false all the same, 3.6 M instructions a frame at 1920x1080)
    bool stripe = mod(gl_FragCoord.x + gl_FragCoord.y, 8.0) < 3.0;
    if (stripe && any(greaterThan(res.unclamped, vec3(1.0)))) color = vec3(1.0, 0.0, 1.0);
    if (stripe && any(lessThan(res.unclamped, vec3(0.0)))) color = vec3(0.0, 1.0, 1.0);
#endif
    fragColor = vec4(color, 1.0);
#ifdef PROBE_OUTPUTS
    probePosition = vec4(posWorld, 1.0);
    probeNormal = vec4(n, 0.0);
#endif
}
