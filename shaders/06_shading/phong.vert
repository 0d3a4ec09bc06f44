#version 330 core
// Chapter 3.3 — the phong program's vertex stage (see shading_vert.glsl).
#define SHADING_MODE PHONG
#include "common/lighting.glsl"
#include "06_shading/surface.glsl"
#include "06_shading/shading_vert.glsl"
