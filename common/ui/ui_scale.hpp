// The UI's scale: the automatic one that makes the panel readable from the back of a lecture
// hall, and the steps Ctrl+= / Ctrl+- take. Pure functions of their arguments (unit-tested).
#pragma once

namespace ms::ui {

// The panel's font size at scale 1, in pixels as ImGui counts them (ascender to descender).
constexpr float kPanelFontPx = 16.0f;
// Panel capitals at least 2 % of the screen's height: 22 px at 1080p, legible from the back row
// of a 200-seat hall (a capital of 1/50 of the screen is the usual floor for projected text).
constexpr float kMinCapFraction = 0.02f;
// The range --ui-scale allows, and where Ctrl+= / Ctrl+- stop.
constexpr float kMinUiScale = 0.5f, kMaxUiScale = 4.0f;
// The scale's steps: quarters, so that a scale chosen reads as a plain number (2.25, not 2.156).
constexpr float kUiScaleStep = 0.25f;

// The smallest quarter step, at least 1 and at most kMaxUiScale, at which a capital of the panel
// font is kMinCapFraction of `screenHeightPx`; `capPerPx` is the capital's height for the font
// loaded 1 px high (capHeightPerPx of ui/font_file: 0.626 for DejaVu Sans).
float autoUiScale(int screenHeightPx, float capPerPx);
// One Ctrl+= (`direction` +1) or Ctrl+- (-1) step from `current`: to the next quarter up or down,
// kept within [kMinUiScale, kMaxUiScale].
float steppedUiScale(float current, int direction);

}  // namespace ms::ui
