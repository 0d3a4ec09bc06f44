#version 330 core
// show_depth: the depth buffer's value instead of the colour.
in vec3 color;
out vec4 fragColor;

void main() {
    // depth = (z_ndc + 1) / 2 in [0, 1]: black at near, white at far
    fragColor = vec4(vec3(gl_FragCoord.z), 1.0);
}
