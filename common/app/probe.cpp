#include "app/probe.hpp"

#include "app/params.hpp"
#include "core/language.hpp"
#include "gl/readback.hpp"

namespace ms {

void declareProbeParams(Params& params, ProbeState& state) {
    state.on = !state.spec.withSwitch;
    if (state.spec.withSwitch)
        params.addBool("probe", &state.on, false).group(N_("Probe")).help("probe a pixel (a click sets it)");
    Param& x = params.addFloat("probe_x", &state.at.x, state.spec.at.x, 0.0f, 1.0f).group(N_("Probe"))
        .help("the probed pixel: fraction of its view's width, from the left");
    Param& y = params.addFloat("probe_y", &state.at.y, state.spec.at.y, 0.0f, 1.0f).group(N_("Probe"))
        .help("the probed pixel: fraction of its view's height, from the top");
    if (!state.spec.sliders) {
        x.hidden();
        y.hidden();
    }
}

ProbeSample readProbe(const ProbeState& state, const Pane& pane, glm::ivec2 framebuffer) {
    ProbeSample s;
    s.pane = pane;
    s.fraction = state.at;
    s.pixel = pane.pixelAt(state.at);
    s.color = gl::readColor(s.pixel, framebuffer);
    s.depth = gl::readDepth(s.pixel, framebuffer);
    s.shown = state.on;
    return s;
}

}  // namespace ms
