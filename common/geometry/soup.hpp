// A triangle soup (chapter 3.3): every triangle owns its three corners, so that a triangle's
// provoking vertex can carry values of the whole triangle (flat shading's mean, the face
// normal) and a vertex shader can read its two partners. No GL here, so tests can inspect it.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "geometry/mesh_data.hpp"
#include "math/interpolation.hpp"

namespace ms::geometry {

struct TriangleSoup {
    std::vector<math::Triangle> triangles;  // counter-clockwise seen from outside
    MeshData mesh;                          // soup vertices 3t, 3t+1, 3t+2 are triangle t
};

// The soup of an indexed triangle mesh. A triangle whose face normal points against its
// vertices' mean normal has its last two corners swapped, so that every face normal
// normalize((B - A) x (C - A)) points outwards.
TriangleSoup makeSoup(const MeshData& indexed);

// The corners as RGBA texels for a samplerBuffer: soup vertex i is texels 3i, 3i+1, 3i+2 =
// (position, 1), (normal, 0), (colour, 1).
std::vector<glm::vec4> cornerTexels(const MeshData& soup);

// Triangle `t` under `model`: positions by model, normals by its inverse transpose (unit).
math::Triangle transformed(math::Triangle t, const glm::mat4& model);

// The front-facing (counter-clockwise on screen) triangle that covers most of the screen
// under `viewProj`, by its area in normalised device coordinates; 0 when none faces it.
int largestFacingTriangle(const std::vector<math::Triangle>& triangles, const glm::mat4& viewProj);

}  // namespace ms::geometry
