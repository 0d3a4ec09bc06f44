#version 330 core
// The scene of chapter 1.3, given in the seed's frame (O, i, j, k): the eye at O looks along k.
// u_viewProj is the whole projection: the orbit camera's proj·view in the outside view, and
// the image view's M (seed frame -> clip coordinates) in the image view.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;

uniform mat4 u_model;
uniform mat4 u_viewProj;

out vec3 color;
out vec3 normalWorld;

void main() {
    color = inColor;
    normalWorld = mat3(u_model) * inNormal;  // rotations only: no inverse-transpose needed
    vec4 posClip = u_viewProj * u_model * vec4(inPosition, 1.0);
    gl_Position = posClip;  // OpenGL then divides by posClip.w: posNdc = posClip.xyz / posClip.w
}
