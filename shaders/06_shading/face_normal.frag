#version 330 core
// Chapter 3.3 — the face normal program's fragment stage (see shading_frag.glsl).
#define SHADING_MODE FLAT_FACE_NORMAL
#include "common/lighting.glsl"
#include "06_shading/surface.glsl"
#include "06_shading/shading_frag.glsl"
