// Chapter 1.2 — transformations (slides "Appliquer une transformation", "Les translations",
// "Les rotations", "Les homothéties").
//
//   q = T·p                                  (4x4 matrices for 3D space)
//   translation by t = (t_x, t_y, t_z)'      rows: [1 0 0 t_x] [0 1 0 t_y] [0 0 1 t_z] [0 0 0 1]
//   rotation alpha about i                   rows: [1 0 0 0] [0 cos a -sin a 0] [0 sin a cos a 0] [0 0 0 1]
//   rotation beta about j                    rows: [cos b 0 sin b 0] [0 1 0 0] [-sin b 0 cos b 0] [0 0 0 1]
//   rotation gamma about k                   rows: [cos g -sin g 0 0] [sin g cos g 0 0] [0 0 1 0] [0 0 0 1]
//   homothety (h_x, h_y, h_z)                rows: [h_x 0 0 0] [0 h_y 0 0] [0 0 h_z 0] [0 0 0 1]
//   remark: h_x = h_y = h_z -> homothety, otherwise anisotropic dilation
//
// A composition is an ordered list of steps written the way the product is written:
// steps {S1, S2, ..., Sn} mean M = S1·S2·...·Sn, so Sn is the first to act on p.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ms::math {

// Slide "Les translations": M with t = (t_x, t_y, t_z)' in its last column.
glm::mat4 translation(const glm::vec3& t);

// Slide "Les rotations", elementary rotations in the frame (O, i, j, k).
glm::mat4 rotationI(float alphaRad);  // angle alpha about i
glm::mat4 rotationJ(float betaRad);   // angle beta about j
glm::mat4 rotationK(float gammaRad);  // angle gamma about k

// Slide "Les homothéties": diag(h_x, h_y, h_z, 1).
glm::mat4 homothety(const glm::vec3& h);

// The slide's remark, plus the cases a reader of the demo must be told about.
enum class ScaleKind {
    Homothety,            // h_x = h_y = h_z
    AnisotropicDilation,  // otherwise
    Invalid,              // a factor is NaN or infinite: nothing is classified
};
struct ScaleClass {
    ScaleKind kind = ScaleKind::Invalid;
    bool identity = false;  // every factor is 1
    bool mirror = false;    // an odd number of negative factors: orientation flips (det < 0)
    bool flattens = false;  // a factor is 0: the matrix has no inverse, space collapses
    float determinant = 0.0f;  // h_x·h_y·h_z (0 when Invalid)
};
// Factors closer than `tol` (relative to the largest |h|) count as equal.
ScaleClass classifyScale(const glm::vec3& h, float tol = 1e-6f);
// Its name as a person reads it: ui::scaleKindName (ui/math_names.hpp).

// One step of a composition.
enum class StepKind { Translation, RotationI, RotationJ, RotationK, Scale };
struct Step {
    StepKind kind = StepKind::Translation;
    glm::vec3 t{0.0f};      // Translation: (t_x, t_y, t_z)
    float angleDeg = 0.0f;  // RotationI/J/K: alpha, beta or gamma, in degrees
    glm::vec3 h{1.0f};      // Scale: (h_x, h_y, h_z)
};
Step translationStep(const glm::vec3& t);
enum class Axis { I, J, K };
Step rotationStep(Axis axis, float angleDeg);
Step scaleStep(const glm::vec3& h);

// The step's 4x4 matrix; the one place where a step's degrees become radians.
glm::mat4 stepMatrix(const Step& step);

// The course's symbol for a step: "T", "R_i(α)", "R_j(β)", "R_k(γ)", "H" (UTF-8).
std::string stepSymbol(const Step& step);
// The product as written, e.g. "T·R_k(γ)·H"; "I" for an empty list.
std::string productLabel(const std::vector<Step>& steps);

// a·b, the 4x4 product written out (row i of a against column j of b).
glm::mat4 product(const glm::mat4& a, const glm::mat4& b);

// M = S1·S2·...·Sn (the identity for an empty list).
glm::mat4 compose(const std::vector<Step>& steps);

// q = M·p step by step: element 0 is p, element k is the point after the k-th step to act,
// i.e. element k = stepMatrix(steps[n-k]) · element k-1 (each product through `apply`).
// The last element is q = compose(steps)·p.
std::vector<glm::vec4> applyStepByStep(const std::vector<Step>& steps, const glm::vec4& p);

// The same steps in the opposite written order: {S1..Sn} -> {Sn..S1} (T·R·S -> S·R·T).
std::vector<Step> reversed(const std::vector<Step>& steps);

// Largest |a_ij - b_ij|; a NaN entry counts as infinitely different.
float maxAbsDifference(const glm::mat4& a, const glm::mat4& b);
// a·b = b·a within `tol` (entry by entry).
bool commutes(const glm::mat4& a, const glm::mat4& b, float tol = 1e-5f);

// cells[row][col] is true where a and b differ by more than `tol` (slide reading order):
// used to highlight the entries a slider changes.
using CellMask = std::array<std::array<bool, 4>, 4>;
CellMask changedCells(const glm::mat4& a, const glm::mat4& b, float tol = 1e-6f);

// Every entry is finite.
bool isFinite(const glm::mat4& m);

// Normals under M. A normal n is not a point: it must stay perpendicular to the
// surface's tangents t, which map as M·t. With N the 3x3 block of M, (N^-T·n) • (N·t)
// = n^T·N^-1·N·t = n • t = 0, so normals map by the inverse transpose N^-T; N itself
// only works when N is a rotation (times a homothety). A dilation H = diag(2, 0.5, 1)
// tilts N·n away from the perpendicular, which the transforms demo's "normals" preset shows.
//
// The cofactor matrix of N, columns (b×c, c×a, a×b) for N's columns a, b, c:
// cof N = det(N)·N^-T. Same direction as the inverse transpose (reversed when
// det < 0), and still defined when det N = 0 (a flattening step).
glm::mat3 cofactor(const glm::mat3& n);
// The inverse transpose of M's 3x3 block, N^-T = cof N / det N: the normal matrix.
// Requires det N ≠ 0 (returns non-finite entries otherwise; use `cofactor` there).
glm::mat3 inverseTranspose(const glm::mat4& m);

}  // namespace ms::math
