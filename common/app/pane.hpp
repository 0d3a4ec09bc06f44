// Split views: a frame's scene area cut into a grid of panes, each with its viewport, its
// aspect-correct projection and its rectangle in the one pixel convention demos use for
// clicks, probes and overlays: framebuffer pixels, origin top-left (as --probe X,Y and
// onClick give them). Only glViewport sees GL's bottom-left origin, through Pane::viewport.
#pragma once

#include <glm/glm.hpp>

#include "app/camera.hpp"

namespace ms {

// How a pane's projection uses the camera's fovy: Height keeps it vertical (the camera's own
// projection at the pane's aspect); Narrow also keeps it across the width of a pane narrower
// than it is tall, so an object keeps its size when three panes share the view.
enum class Fit { Height, Narrow };

struct Pane {
    int index = 0;           // row by row from the top-left pane
    glm::ivec4 viewport{0};  // for glViewport: x, y from the bottom-left, width, height
    glm::ivec4 rect{0};      // the same pixels: x, y from the top-left, width, height
    float aspect = 1.0f;     // width / height
    glm::mat4 proj{1.0f};    // the camera's projection for this pane

    // `pixel` in framebuffer pixels, top-left origin.
    bool contains(glm::ivec2 pixel) const {
        return pixel.x >= rect.x && pixel.x < rect.x + rect.z && pixel.y >= rect.y && pixel.y < rect.y + rect.w;
    }
    // Normalised device coordinates (x right, y up, [-1, 1]) to a pixel position, top-left origin.
    glm::vec2 ndcToPixel(glm::vec2 ndc) const {
        return {float(rect.x) + (ndc.x * 0.5f + 0.5f) * float(rect.z),
                float(rect.y) + (0.5f - ndc.y * 0.5f) * float(rect.w)};
    }
    // A pixel's centre as a fraction of the pane (0..1 from its top-left corner), and back.
    glm::vec2 fractionOf(glm::ivec2 pixel) const {
        return glm::clamp((glm::vec2(pixel - glm::ivec2(rect.x, rect.y)) + 0.5f) / glm::vec2(rect.z, rect.w), 0.0f,
                          1.0f);
    }
    glm::ivec2 pixelAt(glm::vec2 fraction) const {
        return {rect.x + glm::min(int(fraction.x * float(rect.z)), rect.z - 1),
                rect.y + glm::min(int(fraction.y * float(rect.w)), rect.w - 1)};
    }
    // GL's row for a top-left pixel row, for glReadPixels.
    static glm::ivec2 toGl(glm::ivec2 pixel, glm::ivec2 framebuffer) { return {pixel.x, framebuffer.y - 1 - pixel.y}; }
};

// Pane `index` of a cols × rows grid over `area` (GL viewport of the scene), all panes of
// equal size (area.z / cols by area.w / rows pixels).
Pane makePane(const glm::ivec4& area, glm::ivec2 framebuffer, const OrbitCamera& camera, int cols, int rows, int index,
              Fit fit = Fit::Height);

}  // namespace ms
