// An offscreen render target (RGBA8 colour + 24-bit depth / 8-bit stencil) and
// the read-back every screenshot uses.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.hpp"

namespace ms::gl {

class Framebuffer {
public:
    explicit Framebuffer(glm::ivec2 size);
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;
    ~Framebuffer();
    void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }
    glm::ivec2 size() const { return size_; }  // the exercise's Difference view re-creates its targets on a resize

private:
    GLuint fbo_ = 0, color_ = 0, depth_ = 0;
    glm::ivec2 size_;
};

// Reads the bound framebuffer as RGBA8, rows flipped to top-left origin.
std::vector<std::uint8_t> readPixelsTopDown(glm::ivec2 size);

}  // namespace ms::gl
