// The pixel probes' one read-back: a pixel of the bound framebuffer, addressed as every demo
// addresses pixels (framebuffer pixels, top-left origin, as --probe X,Y and clicks give them).
#pragma once

#include <glm/glm.hpp>

namespace ms::gl {

// The colour drawn at `pixel`, RGB in [0, 1] (8-bit framebuffer values / 255).
glm::vec3 readColor(glm::ivec2 pixel, glm::ivec2 framebuffer);
// The depth buffer's value at `pixel`, in [0, 1] (window depth: (z_ndc + 1) / 2).
float readDepth(glm::ivec2 pixel, glm::ivec2 framebuffer);

}  // namespace ms::gl
