#version 330 core
// Gizmos: arrows, points, boxes. Shaded with a head-light so shapes read as 3D.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 proj;

out vec3 normalView;

void main() {
    vec4 posView = view * model * vec4(inPosition, 1.0);
    normalView = mat3(view) * (transpose(inverse(mat3(model))) * inNormal);
    gl_Position = proj * posView;
}
