// The browser's stand-in for the canvas's own framebuffer: WebGL 2 cannot read a depth buffer
// back (readPixels takes colour formats only), so the scene is drawn into an RGBA8 colour buffer
// and a DEPTH24_STENCIL8 *texture* (the native offscreen target's formats, gl/framebuffer.cpp),
// which the pixel probe's readDepth (gl/webgl/readback_depth.cpp) samples; present() then copies
// the colour to the canvas unchanged (a same-size nearest blit).
#pragma once

#include <glm/glm.hpp>

#include "gl/gl.hpp"

namespace ms::gl::webgl {

class CanvasTarget {
public:
    CanvasTarget() = default;
    CanvasTarget(const CanvasTarget&) = delete;
    CanvasTarget& operator=(const CanvasTarget&) = delete;
    ~CanvasTarget();
    // Binds the target (as GL_FRAMEBUFFER), made anew when the canvas's size changed.
    void bind(glm::ivec2 size);
    // The colour drawn, copied to the canvas (framebuffer 0); the canvas is left bound.
    void present();
    GLuint framebuffer() const { return fbo_; }
    // The depth at a pixel (GL's, bottom-left origin), k / (2^24 − 1) as desktop GL reads it.
    // The GL state it changes is put back; the target stays bound.
    float depthAt(glm::ivec2 glPixel);

private:
    // The depth's pass: its depth texture sampled into a 1x1 RGBA8 target, the 24 bits in R, G, B.
    struct DepthPass {
        GLuint program = 0, fbo = 0, color = 0, vao = 0;
        GLint texture = -1, pixel = -1;
    };
    void release();
    void makePass();
    GLuint fbo_ = 0, color_ = 0, depth_ = 0;  // depth_: a texture, so that it can be sampled
    DepthPass pass_;
    glm::ivec2 size_{0, 0};
};

}  // namespace ms::gl::webgl
