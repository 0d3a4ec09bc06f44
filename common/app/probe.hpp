// The pixel probe, owned by the framework: one probed pixel per demo, held in parameters like
// the camera's,
//   probe_x, probe_y   the pixel as fractions of the probed pane (Demo::probePane), 0..1 from
//                      its top-left corner: (0.5, 0.5) is the pane's centre
//   probe              on/off, only where the demo asks for a switch (ProbeSpec::withSwitch)
// so that presets, --set, --list-params and the screenshot metadata carry it. A click on the
// pane and `--probe X,Y` (a framebuffer pixel, top-left origin) set them. After render() the
// framework reads the pixel back (gl/readback: colour and depth) and hands it to
// Demo::measureProbe, which turns it into the demo's readout: one text for the panel and
// --probe, one JSON for --report.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "app/pane.hpp"
#include "core/json.hpp"

namespace ms {

class Params;

// What a demo asks for, in declareParams: Demo::useProbe({.at = {0.45f, 0.38f}, .withSwitch = true}).
struct ProbeSpec {
    glm::vec2 at{0.5f};       // probe_x, probe_y's defaults
    bool withSwitch = false;  // also `probe` (off by default): measured only while it is on
    bool sliders = true;      // probe_x, probe_y drawn as sliders (false: moved by a click only)
    bool followCursor = false;  // in a window the probe follows the cursor over its pane, no click needed
    // The panel shows the readout in a window only: offscreen the pixel is read back only when
    // --probe or --report asks for it (a read-back every frame is a wait for the whole frame).
    bool windowOnly = false;
};

// The probed pixel as the framework read it back, after render() and before the UI.
struct ProbeSample {
    glm::ivec2 pixel{0};       // framebuffer pixel, top-left origin (as --probe X,Y gives it)
    glm::vec2 fraction{0.5f};  // (probe_x, probe_y): the pixel in its pane
    Pane pane;                 // the probed pane
    glm::vec3 color{0.0f};     // what render() drew there, RGB in [0, 1]
    float depth = 1.0f;        // the depth buffer there: (z_ndc + 1) / 2, 1 where nothing was drawn
    bool shown = true;         // the probe is on: draw its marks (false: only --probe asked for it)
};

// What the demo made of a sample, from one function: the panel, --probe and --report show it.
struct ProbeReadout {
    std::string text;                            // lines; a line starting "! " is a warning
    json::Value values = json::Value::object();  // the same values, for --report
};

// The framework's record of a demo's probe (Demo holds it, App drives it).
struct ProbeState {
    ProbeSpec spec;
    bool wanted = false;  // the demo called useProbe
    bool on = false;      // `probe`; always true for a demo without the switch
    glm::vec2 at{0.5f};   // probe_x, probe_y
    bool forced = false;  // --probe X,Y: measured even while the switch is off
    bool available = true;  // Demo::probeUnavailable() is empty (the app asks once per change)
    std::optional<ProbeReadout> readout;  // the last frame's, while measured

    bool measured() const { return wanted && available && (on || forced); }
};

// Declares probe (with the switch), probe_x and probe_y, bound to `state`.
void declareProbeParams(Params& params, ProbeState& state);
// The one read-back: the colour and depth of the probed pixel of `pane`, from the bound framebuffer.
ProbeSample readProbe(const ProbeState& state, const Pane& pane, glm::ivec2 framebuffer);
// A readout's text in the panel: formulas, and "! " lines as warnings.
void drawReadout(const std::string& text);

}  // namespace ms
