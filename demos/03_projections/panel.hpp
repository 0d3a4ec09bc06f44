// mathsynth 1.3 — Projections, the panel (panel.cpp): the seed's M and M·p / w, what OpenGL uses,
// the vanishing point, as a record; --report's values; and the pixel probe's record and readout.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "app/probe.hpp"
#include "app/record.hpp"
#include "core/json.hpp"
#include "rig.hpp"

namespace ms::projections {

// --report's values (keys in docs/03_projections.md), from the derived maths.
void describeValues(ms::panel::Record& r, const Rig& rig, const Maths& m);
// The panel's mathematics; the pixel probe's readout in it when there is one to show.
void describePanel(ms::panel::Record& r, const Rig& rig, const Maths& m, const ms::ProbeReadout* pixelProbe);

// A pixel of the image view: its posNdc (x, y from the pixel, z from the depth buffer) and
// the point of the eye's frame that the image view's matrix sends there.
struct PixelProbe {
    bool inImage = false, hit = false;
    glm::ivec2 pixel{0};
    glm::vec3 posNdc{0.0f}, pEye{0.0f}, pWorld{0.0f}, color{0.0f};
    float depth = 1.0f;
};
PixelProbe measurePixel(const ms::ProbeSample& s, const Rig& rig, const Maths& m);
std::string pixelReadout(const PixelProbe& pr);
ms::json::Value pixelProbeJson(const PixelProbe& pr);

}  // namespace ms::projections
