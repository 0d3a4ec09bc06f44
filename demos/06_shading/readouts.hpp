// Chapter 3.3 — what the shading demo's panel shows, computed once: the probed pixel of the
// single triangle (its λ, λ' and colour) and the largest triangle of a mesh shaded every way.
// Each readout comes from one function, and one describe* function writes it into the panel
// record (app/record.hpp) that the panel and --report draw; --probe prints the same readout.
// And the cost of each mode, from its GPU timer: the panel's medians and the --bench rows.
#pragma once

#include <array>
#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "app/probe.hpp"
#include "core/json.hpp"
#include "geometry/mesh_data.hpp"
#include "gl/gizmos.hpp"
#include "gpu_timer.hpp"
#include "math/interpolation.hpp"
#include "math/lighting.hpp"

namespace ms::shading {

// Each mode's name in files and keys: its program (shaders/06_shading/NAME.vert|frag), --report's
// panels and cost.modes, the panel record's keys.
inline constexpr const char* kModeKeys[math::kShadingModeCount] = {"flat", "gouraud", "phong", "provoking",
                                                                   "face_normal"};

// The single-triangle view: a large counter-clockwise triangle in the plane z = 0, with one
// colour per vertex (the demo tilts it so that its vertices have different w).
geometry::MeshData singleTriangle();

// The C++ lighting model in the form math::shadePoint takes (surface.glsl's shadeAt): the
// vertex's intrinsic colour as C_a and C_d, or that colour itself when not `lit`.
math::VertexShade courseModel(const math::Material& material, const math::Light& light, const glm::vec3& eye, bool lit);

// Each triangle's flat colour computed in C++ (math::shadePoint, hence the course table's
// flatMean): what the flat program reads when ./run exercise flat_mean plugs a function in.
std::vector<glm::vec4> flatTexels(const std::vector<math::Triangle>& triangles, const math::VertexShade& shade);

// The probed pixel (the framework's sample) over the triangle: its screen λ, λ' and expected colour.
struct PixelReadout {
    glm::ivec2 pixel{0};  // framebuffer pixel, top-left origin
    math::Barycentric screen, corrected;
    glm::vec3 w{1.0f};  // the vertices' clip w, which λ' divides by
    bool inside = false;
    math::ShadingMode mode = math::ShadingMode::Gouraud;
    bool perspectiveCorrect = true;  // the colour is interpolated with λ' (else with screen λ)
    glm::vec3 expected{0.0f}, rendered{0.0f};
    // What the scene draws of λ and λ' (drawConstruction), in pixels, top-left origin:
    std::array<glm::vec2, 3> corner{};  // P1, P2, P3: the vertices on screen
    glm::vec2 rebuilt{0.0f};           // λ1·P1 + λ2·P2 + λ3·P3: the pixel's centre when λ is right
    std::optional<glm::vec2> surface;  // λ'1·A + λ'2·B + λ'3·C projected: the same pixel when λ' is right
    bool overTriangle = false;         // the pixel is over the triangle (geometry's answer, not the exercise's)
};
// `world`: the triangle as lit (world space); `mvp` takes its model-space corners to clip space.
PixelReadout readPixel(const ProbeSample& sample, const glm::mat4& mvp, const math::Triangle& world,
                       math::ShadingMode mode, bool perspectiveCorrect, const math::VertexShade& shade);
void describePixel(const PixelReadout& r, bool windowed, panel::Record& record);
// In the scene, over the probed pixel: the lines Pi → λ·P (the three sub-triangles, whose areas
// are the λ) ending at a small ring at λ·P, and a diamond at the projected 3D point λ'·(A, B, C).
// Right λ and λ' put both on the probe; a wrong one moves them. Drawn only over the triangle.
void drawConstruction(const PixelReadout& r, const Pane& pane, glm::ivec2 framebuffer, gl::Gizmos& gizmos);
std::string probeText(const PixelReadout& r);
json::Value toJson(const PixelReadout& r);

// The largest triangle on screen, shaded every way at its centroid.
struct MeshReadout {
    int index = 0;
    size_t triangles = 0;                     // in the whole mesh
    std::array<glm::vec3, 3> vertexColor{};  // Ci: the lighting at vertex i
    glm::vec3 flat{0.0f}, gouraud{0.0f}, phong{0.0f}, faceNormal{0.0f}, provoking{0.0f};
};
MeshReadout readMesh(const math::Triangle& largest, int index, size_t triangles, const math::VertexShade& shade);
// Its lines, and their numbers as values.largest_triangle (index, vertex_colors, flat, ...); a note
// when the light is `aimed` at its centroid, a warning when there are `tooManyArrows` to draw.
void describeMesh(const MeshReadout& r, bool aimed, bool tooManyArrows, panel::Record& record);

// The slide's interpolation section: the three renderings in its words (what each interpolates,
// since when graphics cards do it), the light's d, and one line for each place the suite goes
// beyond the slide. Each line is translated, under its record key; `d` is the slide's d.
struct PanelLine {
    const char* key;
    std::string text;
};
std::vector<PanelLine> interpolationLines(const glm::vec3& d, const math::Material& material);
void describeInterpolation(const std::vector<PanelLine>& lines, panel::Record& record);  // the section, lines last
json::Value linesJson(const std::vector<PanelLine>& lines);  // the texts, in order: --report's "panel_lines"

// The work of each mode's draw, counted (the `cost` preset, count_work): how many times it
// computes the lighting model. Flat and Gouraud compute it once per vertex drawn, Phong and the
// face normal once per fragment; the fragments of each mode's last draw come from
// GL_SAMPLES_PASSED (gl::SampleCounter), -1 where the mode was not drawn.
struct WorkCount {
    size_t vertices = 0;  // vertices drawn per mesh draw: 3 per triangle of the soup
    size_t triangles = 0;
    std::array<long, math::kShadingModeCount> fragments{-1, -1, -1, -1, -1};
};
bool lightsPerFragment(math::ShadingMode mode);
long evaluations(const WorkCount& w, math::ShadingMode mode);  // -1 when not counted
json::Value toJson(const WorkCount& w);

// The cost of each mode's draw, one timer per mode (gpu_timer.hpp): the panel's medians
// (in a window) and the --bench rows, the median over every timed frame; and, when counted,
// the work above (a window and offscreen alike: counts, unlike times, are the same everywhere).
using ModeTimers = gl::GpuTimer[math::kShadingModeCount];
void describeCost(const ModeTimers& timers, const WorkCount* work, bool windowed, panel::Record& record);
std::vector<BenchRow> benchRows(const ModeTimers& timers);

}  // namespace ms::shading
