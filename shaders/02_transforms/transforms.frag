#version 330 core
// Flat colours per face, lit just enough to read the object's shape.
in vec3 normalWorld;
in vec3 faceColor;

uniform vec3 lightDir;  // d: unit vector towards the light, world space
uniform float opacity;  // 1 for the object, < 1 for the ghost in the other order

out vec4 fragColor;

void main() {
    // A flattening step (h = 0) leaves no normal: light such faces as if they faced d.
    float len = length(normalWorld);
    vec3 n = len > 1e-6 ? normalWorld / len : lightDir;
    // ambient
    vec3 ambient = 0.4 * faceColor;
    // diffuse, two-sided: a mirror (det M < 0) turns the faces inside out
    vec3 diffuse = 0.6 * faceColor * abs(dot(n, lightDir));
    fragColor = vec4(ambient + diffuse, opacity);
}
