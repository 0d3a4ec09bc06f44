// mathsynth 3.2 — The illumination model: what the demo's files share, one job each:
//   lighting.cpp  the parameters (presets.ini: the presets), the object in one view or four panels, the probe's
//                 measurement (the surface at a pixel, the model evaluated there), the panel, --report
//   probe.cpp     the probe's readouts: n, d, v, r, h, the spot's cone, C_af drawn at the point, every
//                 term as text and as JSON
//   notation.cpp  the panel's model section in the slides' words (notations, conventions, the
//                 slide's groupings, what goes beyond the slide) and the lights' parameter labels
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "app/record.hpp"
#include "core/json.hpp"
#include "gl/gizmos.hpp"
#include "math/lighting.hpp"

namespace ms::lighting {

extern const char* const kPanelNames[4];  // msgids: ambient | diffuse | specular | final
extern const char* const kTypeNames[3];   // msgids: point, directional, spot

// The fields of one light's parameters, in the order of kLightLabels' columns.
enum LightField {
    kLightType,
    kLightPosition,
    kLightDirection,
    kLightIa,
    kLightId,
    kLightIs,
    kLightCutoff,
    kLightExponent,
    kLightFieldCount
};
extern const char* const kLightLabels[ms::math::kMaxLights][kLightFieldCount];  // msgids: "light 1: type", ...
extern const char* const kLightGroups[ms::math::kMaxLights];  // msgids: "Light 1", ... (the parameters' groups)

// One line of the panel's model section.
struct PanelLine {
    enum class Kind { Heading, Formula, Note } kind;
    std::string key;   // the panel record's (--report "panel")
    std::string text;  // translated
};
// The model section: the slide's notations and conventions, the formula, the slide's groupings
// ("propriétés communes", "intrinsèques aux objets", "propres à la lumière environnante") with
// today's values and d, and one line for each place the suite goes beyond the slide.
std::vector<PanelLine> modelLines(const ms::math::Material& material, std::span<const ms::math::Light> lights,
                                  const ms::math::LightingOptions& options);
void describeLines(const std::vector<PanelLine>& lines, ms::panel::Record& record);
ms::json::Value linesJson(const std::vector<PanelLine>& lines);  // the texts, in order: --report's "panel_lines"

// What the probe found at one pixel: the surface point, the C++ terms, the pixel's colour.
struct Probe {
    bool hit = false;
    int panel = 3;
    glm::ivec2 pixel{0};
    ms::math::SurfacePoint point;
    ms::math::LightingOptions options;
    ms::math::LightingResult result;
    glm::vec3 rendered{0.0f};
};

// n, v, and the first light's d and r, as arrows from the probed point.
void drawProbeArrows(ms::gl::Gizmos& g, const Probe& pr);
// What the course's table computes at the probed point, drawn there so that a wrong exercise
// changes the scene: h (Blinn-Phong), the first spot's cone where its factor falls to
// 0 and its ray to the point, Σ C_af as a swatch.
void drawProbeCourseTerms(ms::gl::Gizmos& g, const Probe& pr, std::span<const ms::math::Light> lights);
// Every term with today's numbers; lines starting "! " are warnings.
std::string readout(const Probe& pr, const ms::math::Material& material, std::span<const ms::math::Light> lights,
                    bool fourPanels);
// The same record for --report and --probe (keys in docs/05_lighting.md), with `readoutText`,
// the readout() above, as its "readout".
ms::json::Value probeJson(const Probe& pr, bool fourPanels, const std::string& readoutText);

}  // namespace ms::lighting
