#version 330 core
// Rotations: the aircraft and the gimbal rings, under a model matrix that may not be a
// rotation (element-wise matrix lerp), hence a normal matrix given by the C++ side.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;

uniform mat4 u_model;
uniform mat3 u_normalMatrix;  // cofactor matrix of the model's 3x3 block: det·M^-T, defined even when det = 0
uniform mat4 u_view;
uniform mat4 u_proj;

out vec3 normalView;
out vec3 baseColor;

void main() {
    normalView = mat3(u_view) * (u_normalMatrix * inNormal);
    baseColor = inColor;
    gl_Position = u_proj * u_view * u_model * vec4(inPosition, 1.0);
}
