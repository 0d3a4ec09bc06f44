#version 330 core
// Chapter 3.3 — the face normal program's vertex stage (see shading_vert.glsl).
#define SHADING_MODE FLAT_FACE_NORMAL
#include "common/lighting.glsl"
#include "06_shading/surface.glsl"
#include "06_shading/shading_vert.glsl"
