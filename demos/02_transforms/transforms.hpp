// mathsynth 1.2 — Transformations: the pieces transforms.cpp draws with, free functions of M,
// its steps and the probe (no state of their own):
//   transforms.cpp  the parameters (presets.ini: the presets), the State derived from them, the scene,
//                   the panel record (--report's values)
//   scene.cpp       the letter F, the object's axes i' j' k', the arcs of α β γ, p's path, the normals
//   steps.cpp       the record's step list (its buttons set the step parameters), the slide's matrices
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "app/params.hpp"
#include "app/record.hpp"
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

// What the scene, the panel and --report show, derived from the parameters once per change
// (Transforms::paramsChanged); they read it and compute nothing again.
struct State {
    std::array<bool, kSlotCount> used{};  // M has a step of this kind (its sliders show)
    bool showHyz = false;                 // h_y, h_z shown: an H step, not uniform
    int kindsUsed = 0;
    std::vector<math::Step> steps;        // S1..Sn, as written
    std::vector<std::string> symbols;     // "T", "R_k(γ)"... of each step
    std::vector<glm::mat4> stepMatrices;  // each step's matrix (the course's table)
    std::array<std::string, kSlotCount> kindSymbols;   // per kind: its step's symbol...
    std::array<glm::mat4, kSlotCount> kindMatrices{};  // ...and matrix (one kind's steps share them)
    std::string product, ghostProduct;    // "T·R_k(γ)·H", and the product in reverse order
    glm::mat4 M{1.0f}, ghostM{1.0f};
    glm::mat3 cofactor{1.0f}, ghostCofactor{1.0f}, originalCofactor{1.0f};  // det·M^-T, for the shader
    float detM = 1.0f, ghostDifference = 0.0f;    // det M; the largest |M − M'|
    std::vector<glm::vec4> trace;                 // p, after each step (Sn first), q
    glm::vec3 origin{0.0f}, ghostLabelAt{0.0f};   // M·O (H's label); where the ghost's label goes
    math::ScaleClass scale;                       // h's kind (an H step)
    NormalsReadout normals;                       // normals on
    std::array<unsigned, kSlotCount> masks{};     // per kind: the cells of M its slider changes
};
// The top bar's top face under M, with M^-T·n (perpendicular to it) and M·n (tilted by a dilation),
// `r` being normalsReadout(m).
void drawNormals(gl::Gizmos& g, const glm::mat4& m, const NormalsReadout& r);

// ---- steps.cpp
// Removing a step leaves no hole: the later steps move up.
Slots compacted(const Slots& slots);
// The list S1..Sn with ↑ ↓ × per step and + per kind, each button an action that writes the
// step parameters it changes; values.steps.
void describeStepList(panel::Record& r, const Slots& slots, const State& d);
// The slide's matrices of the kinds in use, in symbols, each with today's numbers; before them
// the remark "matrices de taille 4×4" and, for a rotation, the slide's M = [R₃ₓ₃ 0₃ₓ₁; 0₁ₓ₃ 1].
void describeSlideMatrices(panel::Record& r, const State& d);

}  // namespace ms::transforms
