#include "gl/readback.hpp"

#include "gl/gl.hpp"

namespace ms::gl {

glm::vec3 readColor(glm::ivec2 pixel, glm::ivec2 framebuffer) {
    unsigned char rgba[4] = {0, 0, 0, 0};
    glReadPixels(pixel.x, framebuffer.y - 1 - pixel.y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    return glm::vec3(rgba[0], rgba[1], rgba[2]) / 255.0f;
}

}  // namespace ms::gl
