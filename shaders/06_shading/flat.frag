#version 330 core
// Chapter 3.3 — the flat program's fragment stage (see shading_frag.glsl).
#define SHADING_MODE FLAT_MEAN
#include "common/lighting.glsl"
#include "06_shading/surface.glsl"
#include "06_shading/shading_frag.glsl"
