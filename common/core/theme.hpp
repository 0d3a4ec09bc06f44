// The look of a run, in one record: the scene's background, grid and axis palette, the
// labels' box, and every colour the panel draws text on or with. `--theme dark|light|contrast`
// and F3 choose it; the UI (ui/theme_style), the gizmos, the frame's clear and the demos all
// read this record, so no colour is defined twice. Checked by tests/unit/test_theme.cpp:
// every panel text at least 7:1 on what it is drawn on (WCAG AAA), the axes apart under the
// three dichromacies and on a washed-out projector.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace ms::theme {

enum class Id { Dark, Light, Contrast };

struct Theme {
    Id id;
    const char* code;          // "dark", as --theme and the PNG metadata write it
    // The scene.
    glm::vec3 sceneBg;         // the frame's clear colour
    glm::vec3 insetBg;         // a second view inside the scene (projections' image)
    glm::vec3 grid, gridCentre;  // the floor grid's lines, and its two through the origin
    glm::vec3 axis[3];         // i, j, k: apart for protanopes, deuteranopes, tritanopes
    glm::vec4 labelBox;        // behind a scene label (blended over the scene)
    // Light and high-contrast themes keep demos' own colours (designed on dark) readable:
    // a gizmo's colour is moved to at least 3:1 against sceneBg (WCAG's non-text contrast).
    bool adaptInk;
    // The panel; all opaque. Text colours, then what text is drawn on.
    glm::vec3 text, textSecondary, textDisabled, heading, accent, warning;
    glm::vec3 panelBg, popupBg, border;
    glm::vec3 frameBg, frameBgHovered, frameBgActive;
    glm::vec3 button, buttonHovered, buttonActive;
    glm::vec3 header, headerHovered, headerActive;
    glm::vec3 sliderGrab, checkMark;
    glm::vec3 changedFrameBg;  // a slider's frame just changed by a preset step (fades back to frameBg)
    glm::vec4 captionBox;      // behind the lecture caption
    bool lightBase;            // ImGui's light style under these colours (else its dark one)
    bool frameBorders;         // outlined widgets (the high-contrast theme)
};

const Theme& get(Id id);
// "dark" | "light" | "contrast"; nullopt for anything else.
std::optional<Id> parse(const std::string& code);
// F3's order: dark, light, contrast, dark...
Id next(Id id);
inline const char* kAllowed = "dark|light|contrast";

}  // namespace ms::theme
