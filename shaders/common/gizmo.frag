#version 330 core
in vec3 normalView;
uniform vec4 color;
out vec4 fragColor;

void main() {
    // head-light: the viewer looks along -z in view space
    float facing = abs(normalize(normalView).z);
    fragColor = vec4(color.rgb * (0.35 + 0.65 * facing), color.a);
}
