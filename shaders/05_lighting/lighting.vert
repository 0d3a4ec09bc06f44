// Chapter 3.2 — the lit object: world-space position and normal for the fragment shader.
#version 330 core

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

uniform mat4 model;
uniform mat3 normalMatrix;  // inverse transpose of model's 3x3: normals stay perpendicular
uniform mat4 view;
uniform mat4 proj;

out vec3 posWorld;
out vec3 normalWorld;

void main() {
    vec4 p = model * vec4(inPosition, 1.0);
    posWorld = p.xyz;
    normalWorld = normalMatrix * inNormal;
    gl_Position = proj * view * p;
}
