// The scene overlay: what a demo draws over its scene in text and lines, beside the gizmos' 3D
// labels — a view's caption on a box, a mark's name kept inside its view, a wrapped warning, the
// horizon's line, a ring round a vanishing point or a probed pixel. Plain data (no UI type), so
// that every renderer draws the same list: the ImGui layer (ui::UiLayer::drawOverlay, in the
// order queued, under the screen labels) and the browser edition (overlayJson, a 2D canvas).
//
//   Overlay& o = gizmos().overlay();                         // in render(), once per frame
//   o.text({.at = corner, .offset = {6, 4}, .text = _("image"), .color = ink, .box = theme.labelBox});
//   o.line(from, to, colour, 1.5f);
//   o.circle(centre, 7.0f, colour, 2.0f, 20);
//
// Positions (at, from, to, within) are framebuffer pixels, top-left origin, as panes give them
// (Pane::rect, Pane::ndcToPixel). Lengths (offsets, margins, radii, widths) are UI pixels: the
// panel's units, framebuffer pixels over the window's pixel density (CSS pixels in a browser).
// Text sizes are the panel font's (times `size`).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "core/json.hpp"

namespace ms::gl {

struct OverlayText {
    enum class Align { Left, Centre, Right };  // which side of the text `at` is on, across
    enum class VAlign { Top, Bottom };         // ...and along: the text below or above `at`
    glm::vec2 at{0.0f};                        // the anchor (framebuffer pixels)
    glm::vec2 offset{0.0f};                    // from the anchor (UI pixels), after the alignment
    int row = 0;                               // rows of text further down (a second caption under a first)
    Align align = Align::Left;
    VAlign valign = VAlign::Top;
    std::string text;
    glm::vec4 color{1.0f};
    glm::vec4 box{0.0f};  // a rounded box behind the text (the theme's labelBox); alpha 0: none
    float size = 1.0f;    // times the panel font's size
    // A rectangle (framebuffer pixels: x, y top-left, w, h; w = 0: none) that the text is kept
    // in across, `margin` UI pixels from its sides; with `wrap`, wrapped at its width less the
    // two margins instead (then not moved).
    glm::ivec4 within{0};
    float margin = 0.0f;
    bool wrap = false;
};

struct OverlayLine {
    glm::vec2 from{0.0f}, to{0.0f};  // framebuffer pixels
    glm::vec4 color{1.0f};
    float width = 1.0f;  // UI pixels
};

struct OverlayCircle {
    glm::vec2 at{0.0f};   // the centre (framebuffer pixels)
    float radius = 1.0f;  // UI pixels
    glm::vec4 color{1.0f};
    float width = 1.0f;  // the stroke (UI pixels)
    int segments = 0;    // the polygon's sides (0: the renderer chooses)
};

using OverlayShape = std::variant<OverlayText, OverlayLine, OverlayCircle>;

// The frame's overlay, in the order it is drawn. The framework empties it after each frame.
class Overlay {
public:
    void text(OverlayText t) { shapes_.emplace_back(std::move(t)); }
    void line(glm::vec2 from, glm::vec2 to, const glm::vec4& color, float width = 1.0f) {
        shapes_.emplace_back(OverlayLine{from, to, color, width});
    }
    void circle(glm::vec2 at, float radius, const glm::vec4& color, float width = 1.0f, int segments = 0) {
        shapes_.emplace_back(OverlayCircle{at, radius, color, width, segments});
    }
    const std::vector<OverlayShape>& shapes() const { return shapes_; }
    bool empty() const { return shapes_.empty(); }
    void clear() { shapes_.clear(); }

private:
    std::vector<OverlayShape> shapes_;
};

// Where a text's top-left corner goes, in UI pixels, given its measured size (UI pixels), the
// font's size (UI pixels, `size` applied) and the framebuffer pixels per UI pixel. Every
// renderer places text with it; the sums are in this order so that a demo's pictures stay
// the pixels they were before the overlay existed.
glm::vec2 placeText(const OverlayText& t, glm::vec2 textSize, float fontSize, glm::vec2 density);
// The width `t` wraps at (UI pixels), 0 when it does not wrap.
float wrapWidth(const OverlayText& t, glm::vec2 density);

// The list as JSON for the browser edition (docs/web-api.md, "overlay"), in order:
//   {shape: "text", at, offset, row, align: "left"|"centre"|"right", valign: "top"|"bottom",
//    text, color, box, size[, within, margin, wrap]}
//   {shape: "line", from, to, color, width}   {shape: "circle", at, radius, color, width, segments}
json::Value overlayJson(const Overlay& overlay);

}  // namespace ms::gl
