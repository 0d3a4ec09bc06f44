#version 330 core
// Chapter 3.3 — the provoking program's vertex stage (see shading_vert.glsl).
#define SHADING_MODE FLAT_PROVOKING
#include "common/lighting.glsl"
#include "06_shading/surface.glsl"
#include "06_shading/shading_vert.glsl"
