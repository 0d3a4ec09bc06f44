#version 330 core
in vec3 normalView;
in vec3 baseColor;

uniform vec3 tint;      // a method's or a ring's colour
uniform float tintMix;  // 0: the mesh's own colours, 1: the tint
uniform float opacity;    // < 1 for ghosts

out vec4 fragColor;

void main() {
    // head-light: the viewer looks along -z in view space; a flattened body has no normal
    float len = length(normalView);
    float facing = len > 1e-8 ? abs(normalView.z) / len : 1.0;
    vec3 color = mix(baseColor, tint, tintMix);
    fragColor = vec4(color * (0.35 + 0.65 * facing), opacity);
}
