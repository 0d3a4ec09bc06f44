#version 330 core
// The F-shaped object under the composition M = S1·S2·…·Sn (chapter 1.2, "Appliquer une
// transformation": q = T·p). M comes from ms::math::compose, written out in C++.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;

uniform mat4 model;           // M, the product of the steps
uniform mat3 cofactor;        // cofactor of M's 3x3 block: defined even when det M = 0
uniform mat4 view;
uniform mat4 proj;

out vec3 normalWorld;
out vec3 faceColor;

void main() {
    vec4 q = model * vec4(inPosition, 1.0);  // q = M·p, p with w = 1
    normalWorld = cofactor * inNormal;
    faceColor = inColor;
    gl_Position = proj * view * q;
}
