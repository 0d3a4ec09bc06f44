#version 330 core
uniform vec3 color;
out vec4 fragColor;

void main() {
    // a round marker, flat colour (the analytic render test probes it)
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
    fragColor = vec4(color, 1.0);
}
