// The lecture's steps, once for every host: which preset a step (PageDown, PageUp, a preset's
// name) goes to, and its values applied after a snapshot of the values on screen, from which the
// host's Transitions (app/transitions.hpp) animate it. The native App (app/preset_steps.cpp) and
// the browser's session (web/session.cpp) both call these.
#pragma once

#include <optional>
#include <string>

#include "app/params.hpp"
#include "app/transitions.hpp"

namespace ms {

struct PresetStep {
    int index = -1;                // the preset gone to, in [0, number of presets)
    Transitions::Snapshot before;  // the values before it (mid-way through a running step, if one runs)
};

// The index of preset `name`; throws UsageError naming the closest preset when there is none.
int presetIndexNamed(Params& params, const std::string& name);

// Preset `index`, wrapped into [0, n) (-1: the last), applied. Nothing happens (nullopt) when
// the demo has no presets.
std::optional<PresetStep> stepToPreset(Params& params, int index);

}  // namespace ms
