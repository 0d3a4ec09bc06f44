#include "app/preset_step.hpp"

namespace ms {

int presetIndexNamed(Params& params, const std::string& name) {
    const int i = params.presetIndex(name);
    if (i < 0) params.applyPreset(name);  // throws, naming the closest preset
    return i;
}

std::optional<PresetStep> stepToPreset(Params& params, int index) {
    const int n = int(params.presets().size());
    if (n == 0) return std::nullopt;
    PresetStep step;
    step.index = ((index % n) + n) % n;
    step.before = Transitions::snapshot(params);
    params.applyPreset(params.presets()[size_t(step.index)].name);
    return step;
}

}  // namespace ms
