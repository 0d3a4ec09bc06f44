// The depth of one pixel, read back from the bound framebuffer (desktop GL reads depth directly;
// the browser's version is gl/webgl/readback_depth.cpp).
#include "gl/gl.hpp"
#include "gl/readback.hpp"

namespace ms::gl {

float readDepth(glm::ivec2 pixel, glm::ivec2 framebuffer) {
    float depth = 1.0f;
    glReadPixels(pixel.x, framebuffer.y - 1 - pixel.y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    return depth;
}

}  // namespace ms::gl
