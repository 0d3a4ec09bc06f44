#version 330 core
// The scene of chapter 1.3, given in the world; the eye's frame (O, i, j, k) is the world
// turned by the tilt about i, and the eye looks along k.
// viewProj is the whole projection: the orbit camera's proj·view in the outside view, and
// M·eyeFromWorld (world -> clip coordinates) in the image view.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;

uniform mat4 model;
uniform mat4 viewProj;

out vec3 color;

// A fixed light from above and behind the eye, so that the faces of the boxes read.
const vec3 lightDir = normalize(vec3(0.35, 0.9, -0.45));

void main() {
    // Every face is flat, so lighting per vertex equals lighting per pixel (and costs llvmpipe less).
    vec3 normalWorld = mat3(model) * inNormal;  // rotations only: no inverse-transpose needed
    // ambient
    float ambient = 0.45;
    // diffuse
    float diffuse = 0.55 * max(dot(normalWorld, lightDir), 0.0);
    color = inColor * (ambient + diffuse);
    vec4 posClip = viewProj * model * vec4(inPosition, 1.0);
    gl_Position = posClip;  // OpenGL then divides by posClip.w: posNdc = posClip.xyz / posClip.w
}
