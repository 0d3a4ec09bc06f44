#version 330 core
// Rotations: the aircraft and the gimbal rings, under a model matrix that may not be a
// rotation (element-wise matrix lerp), hence a normal matrix given by the C++ side.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;

uniform mat4 model;
uniform mat3 cofactor;  // the cofactor matrix of the model's 3x3 block: det·M^-T, defined even when det = 0
uniform mat4 view;
uniform mat4 proj;

out vec3 normalView;
out vec3 baseColor;

void main() {
    normalView = mat3(view) * (cofactor * inNormal);
    baseColor = inColor;
    gl_Position = proj * view * model * vec4(inPosition, 1.0);
}
