#version 330 core
in vec3 color;
in vec3 normalWorld;

uniform bool show_depth;  // the depth buffer's value instead of the colour

out vec4 fragColor;

// A fixed light from above and behind the eye, so that the faces of the boxes read.
const vec3 lightDir = normalize(vec3(0.35, 0.9, -0.45));

void main() {
    if (show_depth) {
        // depth = (z_ndc + 1) / 2 in [0, 1]: black at near, white at far
        fragColor = vec4(vec3(gl_FragCoord.z), 1.0);
        return;
    }
    // ambient
    float ambient = 0.45;
    // diffuse
    float diffuse = 0.55 * max(dot(normalize(normalWorld), lightDir), 0.0);
    fragColor = vec4(color * (ambient + diffuse), 1.0);
}
