// mathsynth 1.2 — Transformations: the pieces transforms.cpp draws with, free functions of M,
// its steps and the probe (no state of their own):
//   transforms.cpp  the parameters (presets.ini: the presets), M from the step list, the scene, the panel, --report
//   scene.cpp       the letter F, the object's axes i' j' k', the arcs of α β γ, p's path, the normals
//   steps.cpp       the step list in the panel, the slide's symbolic matrices
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "app/params.hpp"
#include "geometry/mesh_data.hpp"
#include "gl/gizmos.hpp"
#include "math/transforms.hpp"

namespace ms::transforms {

constexpr int kMaxSteps = 5;
// What a slot of the step list holds (the order of kSlotNames).
enum Slot { kEmpty, kSlotT, kSlotRi, kSlotRj, kSlotRk, kSlotH, kSlotCount };
inline const std::vector<std::string> kSlotNames = {"-", "T", "Ri", "Rj", "Rk", "H"};
using Slots = std::array<int, kMaxSteps>;

constexpr glm::vec3 kColorP{1.0f, 0.85f, 0.2f};  // the probe p and its path
constexpr glm::vec3 kColorQ{0.35f, 1.0f, 0.4f};  // q = M·p
constexpr glm::vec3 kColorArc{1.0f, 0.6f, 0.9f};  // the arcs that show α, β, γ, and H's kind

// ---- scene.cpp
// The letter F from three boxes: no symmetry, so every mirror shows.
geometry::MeshData makeLetterF();
// The object's own frame: the images of i, j, k under M, from M's origin.
void drawObjectAxes(gl::Gizmos& g, const glm::mat4& m);
// Each rotation's angle as an arc about its axis at the origin.
void drawRotationArcs(gl::Gizmos& g, const std::vector<math::Step>& steps);
// p, then the point after each step, then q.
void drawProbePath(gl::Gizmos& g, const std::vector<glm::vec4>& trace);
// The top face's normal n = (0, 1, 0) mapped both ways, and the angle each makes with the
// face's tangent M·t, t = (1, 0, 0) (90° is right).
struct NormalsReadout {
    glm::vec3 right{0.0f}, wrong{0.0f};  // M^-T·n, M·n
    float rightAngleDeg = 0.0f, wrongAngleDeg = 0.0f;
};
NormalsReadout normalsReadout(const glm::mat4& m);
// The top bar's top face under M, with M^-T·n (perpendicular to it) and M·n (tilted by a dilation),
// `r` being normalsReadout(m).
void drawNormals(gl::Gizmos& g, const glm::mat4& m, const NormalsReadout& r);

// ---- steps.cpp
// The slide's matrix of a slot kind, in symbols, row by row (16 cells).
const char* const* symbolicMatrix(int kind);
// The heading of the slide's matrices, the remark "matrices de taille 4×4", and for a rotation
// step the slide's block form M = [R₃ₓ₃ 0₃ₓ₁; 0₁ₓ₃ 1].
void drawSlideMatricesHeading(bool rotationUsed);
// Removing a step leaves no hole: the later steps move up.
Slots compacted(const Slots& slots);
// The list S1..Sn with ↑ ↓ × per step and + per kind; true when the user changed it.
bool drawStepList(Slots& slots, const std::vector<math::Step>& steps, int kindsUsed);

}  // namespace ms::transforms
