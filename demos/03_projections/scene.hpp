// mathsynth 1.3 — Projections, the scene (scene.cpp): the corridor and the rails through a matrix,
// and the outside view's construction of the projection.
#pragma once

#include <glm/glm.hpp>

#include "gl/gizmos.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "rig.hpp"

namespace ms::projections {

struct SceneMeshes {
    ms::gl::Mesh corridor, rails, grid;
};

// The scene through viewProj (world to clip), with `program` (colours or the depth buffer).
void drawScene(ms::gl::Program& program, const SceneMeshes& meshes, const Rig& rig, const glm::mat4& viewProj);
// The eye, the image plane at f, the rays, OpenGL's frustum, the vanishing point: derived in the
// eye's frame (deriveMaths), queued on the gizmos in the world.
void drawConstruction(ms::gl::Gizmos& g, const Rig& rig, const Maths& m);

}  // namespace ms::projections
