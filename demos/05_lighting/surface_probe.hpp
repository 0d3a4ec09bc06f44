// Reads back what surface lies under one pixel: a float render target with three colour
// attachments that a scene shader fills as
//   layout(location = 0) colour, layout(location = 1) world position (w = 1 where drawn),
//   layout(location = 2) world normal.
// Only the probed pixel is cleared and drawn (scissor), so a probe costs one pixel of shading.
// Use: begin(pixel) → draw the scene with the same program → end() gives position and normal.
#pragma once

#include <glm/glm.hpp>

#include "core/errors.hpp"
#include "gl/gl.hpp"

namespace ms::gl {

struct SurfaceSample {
    bool hit = false;  // something was drawn at the pixel
    glm::vec3 position{0.0f}, normal{0.0f};
};

class SurfaceProbe {
public:
    SurfaceProbe() = default;
    SurfaceProbe(const SurfaceProbe&) = delete;
    SurfaceProbe& operator=(const SurfaceProbe&) = delete;
    ~SurfaceProbe() { release(); }

    // `pixelGl`: GL origin (bottom-left). Binds the target; the caller then draws.
    void begin(glm::ivec2 framebufferSize, glm::ivec2 pixelGl) {
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous_);
        ensure(framebufferSize);
        pixel_ = pixelGl;
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glEnable(GL_SCISSOR_TEST);
        glScissor(pixel_.x, pixel_.y, 1, 1);
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        for (int a = 0; a < 3; ++a) glClearBufferfv(GL_COLOR, a, zero);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }

    // Reads the pixel back and rebinds the framebuffer that was bound before begin().
    SurfaceSample end() {
        float pos[4], nrm[4];
        glReadBuffer(GL_COLOR_ATTACHMENT1);
        glReadPixels(pixel_.x, pixel_.y, 1, 1, GL_RGBA, GL_FLOAT, pos);
        glReadBuffer(GL_COLOR_ATTACHMENT2);
        glReadPixels(pixel_.x, pixel_.y, 1, 1, GL_RGBA, GL_FLOAT, nrm);
        glDisable(GL_SCISSOR_TEST);
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_));
        return {pos[3] > 0.5f, glm::vec3(pos[0], pos[1], pos[2]), glm::vec3(nrm[0], nrm[1], nrm[2])};
    }

private:
    void ensure(glm::ivec2 size) {
        if (fbo_ && size_ == size) return;
        release();
        size_ = size;
        glGenFramebuffers(1, &fbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glGenTextures(3, tex_);
        const GLenum formats[3] = {GL_RGBA8, GL_RGBA32F, GL_RGBA32F};
        for (int a = 0; a < 3; ++a) {
            glBindTexture(GL_TEXTURE_2D, tex_[a]);
            glTexImage2D(GL_TEXTURE_2D, 0, GLint(formats[a]), size.x, size.y, 0, GL_RGBA,
                         a == 0 ? GL_UNSIGNED_BYTE : GL_FLOAT, nullptr);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + GLenum(a), GL_TEXTURE_2D, tex_[a], 0);
        }
        glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.x, size.y);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
        glDrawBuffers(3, buffers);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw RuntimeError("surface probe: the float framebuffer (RGBA32F attachments) is incomplete on this GL");
    }

    void release() {
        if (!fbo_) return;
        glDeleteFramebuffers(1, &fbo_);
        glDeleteTextures(3, tex_);
        glDeleteRenderbuffers(1, &depth_);
        fbo_ = 0;
    }

    GLuint fbo_ = 0, tex_[3] = {0, 0, 0}, depth_ = 0;
    GLint previous_ = 0;
    glm::ivec2 size_{0}, pixel_{0};
};

}  // namespace ms::gl
