// Bodies to turn and to light: the rotations chapter's aircraft and gimbal ring (also the bare
// benchmark's), the lighting chapter's knot.
#pragma once

#include "geometry/mesh_data.hpp"

namespace ms::geometry {

// Appends a box of `size` centred at `centre`, flat-shaded, of one colour.
void appendBox(MeshData& mesh, const glm::vec3& centre, const glm::vec3& size, const glm::vec3& color);

// An asymmetric aircraft in the course frame (k up): nose along i (yellow tip), left wing +j
// (red), right wing −j (green), fin along +k (blue), tailplane; about 1.8 long.
MeshData makeAircraft();

// A gimbal ring: a torus of radius 1 in the local xz plane, with knobs at +x (its own pivot)
// and +z (the next ring's pivot) that show how far it has turned: without them a ring turned
// by 180° looks the same (the second Euler triplet). One mesh, one draw call.
MeshData makeGimbalRing();

// A trefoil knot tube, the lighting chapter's "richer" shape: normals from the Frenet frame of
// its centre line.
MeshData makeKnot(int segments = 128, int sides = 12, float tube = 0.16f);

}  // namespace ms::geometry
