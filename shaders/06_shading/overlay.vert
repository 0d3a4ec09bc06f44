#version 330 core
// Chapter 3.3 — the overlay pass's vertex stage: the shading programs' own (shading_vert.glsl),
// with no lighting at the vertices, so that the overlay lands on the same pixels and depths.
#define SHADING_MODE OVERLAY
#include "common/lighting.glsl"
#include "06_shading/surface.glsl"
#include "06_shading/shading_vert.glsl"
