#include "gl/framebuffer.hpp"

#include <cstring>

#include "core/errors.hpp"
#include "core/language.hpp"

namespace ms::gl {

Framebuffer::Framebuffer(glm::ivec2 size) : size_(size) {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size.x, size.y);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw RuntimeError(i18n::format(_("offscreen framebuffer {1} is incomplete (size too large for this GL?)"),
                                        {std::to_string(size.x) + "x" + std::to_string(size.y)}));
}

Framebuffer::~Framebuffer() {
    glDeleteRenderbuffers(1, &depth_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteFramebuffers(1, &fbo_);
}

std::vector<std::uint8_t> readPixelsTopDown(glm::ivec2 size) {
    const size_t row = size_t(size.x) * 4;
    std::vector<std::uint8_t> bottomUp(row * size.y), topDown(row * size.y);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    for (int y = 0; y < size.y; ++y) std::memcpy(&topDown[row * y], &bottomUp[row * (size.y - 1 - y)], row);
    return topDown;
}

}  // namespace ms::gl
