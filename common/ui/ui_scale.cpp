#include "ui/ui_scale.hpp"

#include <algorithm>
#include <cmath>

namespace ms::ui {

float autoUiScale(int screenHeightPx, float capPerPx) {
    if (screenHeightPx <= 0 || !(capPerPx > 0.0f)) return 1.0f;
    const float wanted = kMinCapFraction * float(screenHeightPx) / (kPanelFontPx * capPerPx);
    // Up to the next quarter (a tiny tolerance so that an exact quarter stays itself).
    const float stepped = std::ceil(wanted / kUiScaleStep - 1e-4f) * kUiScaleStep;
    return std::clamp(stepped, 1.0f, kMaxUiScale);
}

float steppedUiScale(float current, int direction) {
    const float q = current / kUiScaleStep;
    // From a scale between quarters (the monitor's 1.1, say) the first step lands on a quarter.
    const float next = direction > 0 ? std::floor(q + 1e-4f) + 1.0f : std::ceil(q - 1e-4f) - 1.0f;
    return std::clamp(next * kUiScaleStep, kMinUiScale, kMaxUiScale);
}

}  // namespace ms::ui
