#version 330 core
// Gizmos: arrows, points, boxes. Shaded with a head-light so shapes read as 3D.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_proj;

out vec3 normalView;

void main() {
    vec4 posView = u_view * u_model * vec4(inPosition, 1.0);
    normalView = mat3(u_view) * (transpose(inverse(mat3(u_model))) * inNormal);
    gl_Position = u_proj * posView;
}
