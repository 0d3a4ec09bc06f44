#version 330 core
// The GPU's own homogeneous division: the 4-vector k·A goes to the pipeline
// as it is (no division on the CPU). Clip space keeps it homogeneous, and the
// rasteriser divides by w, so every representative of A lands on one pixel.
uniform mat4 viewProj;
uniform vec4 point;      // a representative (x, y, z, w) of the point, w > 0
uniform float sizePx;

void main() {
    gl_Position = viewProj * point;  // = w · (viewProj · normalised point)
    gl_PointSize = sizePx;
}
