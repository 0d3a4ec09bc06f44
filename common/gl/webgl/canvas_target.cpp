#include "gl/webgl/canvas_target.hpp"

#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "gl/readback.hpp"

namespace ms::gl::webgl {

namespace {

CanvasTarget* current = nullptr;  // the target bound last (its session's context is current)

constexpr const char* kVertex = R"(#version 300 es
void main() {  // one triangle over the 1x1 target
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
)";
constexpr const char* kFragment = R"(#version 300 es
precision highp float;
precision highp int;
uniform highp sampler2D depthTexture;
uniform ivec2 pixel;  // GL's pixel (bottom-left origin)
out vec4 packed;
void main() {
    uint k = uint(round(texelFetch(depthTexture, pixel, 0).r * 16777215.0));  // the 24-bit depth
    packed = vec4(float(k >> 16u), float((k >> 8u) & 255u), float(k & 255u), 255.0) / 255.0;
}
)";

// The pass's shaders are the program's own text: a failure is a programming error, not a user's.
GLuint compile(GLenum kind, const char* source) {
    const GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw std::logic_error(std::string("the depth read-back's shader does not compile: ") + log);
    }
    return shader;
}

}  // namespace

// The pass's GL objects, made on the first probe, in the target's own context.
void CanvasTarget::makePass() {
    DepthPass& p = pass_;
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
    p.program = glCreateProgram();
    glAttachShader(p.program, vs);
    glAttachShader(p.program, fs);
    glLinkProgram(p.program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p.program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::logic_error("the depth read-back's program does not link");
    p.texture = glGetUniformLocation(p.program, "depthTexture");
    p.pixel = glGetUniformLocation(p.program, "pixel");
    glGenRenderbuffers(1, &p.color);
    glBindRenderbuffer(GL_RENDERBUFFER, p.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
    glGenFramebuffers(1, &p.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, p.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, p.color);
    glGenVertexArrays(1, &p.vao);  // no attributes: the triangle comes from gl_VertexID
}

CanvasTarget::~CanvasTarget() {
    release();
    if (pass_.program) glDeleteProgram(pass_.program);
    if (pass_.fbo) glDeleteFramebuffers(1, &pass_.fbo);
    if (pass_.color) glDeleteRenderbuffers(1, &pass_.color);
    if (pass_.vao) glDeleteVertexArrays(1, &pass_.vao);
    if (current == this) current = nullptr;
}

void CanvasTarget::release() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depth_) glDeleteTextures(1, &depth_);
    fbo_ = color_ = depth_ = 0;
    size_ = {0, 0};
}

void CanvasTarget::bind(glm::ivec2 size) {
    current = this;
    if (fbo_ && size == size_) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        return;
    }
    release();
    size_ = size;
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    GLint texture = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glGenTextures(1, &depth_);
    glBindTexture(GL_TEXTURE_2D, depth_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, size.x, size.y, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
                 nullptr);
    // A depth texture is not filterable: NEAREST, or it is incomplete and texelFetch reads 0.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, GLuint(texture));
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw RuntimeError(i18n::format(_("offscreen framebuffer {1} is incomplete (size too large for this GL?)"),
                                        {std::to_string(size.x) + "x" + std::to_string(size.y)}));
}

void CanvasTarget::present() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(0, 0, size_.x, size_.y, 0, 0, size_.x, size_.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

float CanvasTarget::depthAt(glm::ivec2 glPixel) {
    if (!pass_.program) makePass();
    const DepthPass& pass = pass_;
    GLint bound = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
    // What the pass changes, put back after it (the frame goes on: the probe's marker is drawn next).
    GLint program = 0, vao = 0, unit = 0, unitTexture = 0, viewport[4] = {};
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &unitTexture);
    glGetIntegerv(GL_VIEWPORT, viewport);
    const GLenum caps[] = {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST};
    GLboolean on[5] = {};
    for (int i = 0; i < 5; ++i) {
        on[i] = glIsEnabled(caps[i]);
        glDisable(caps[i]);
    }
    GLboolean mask[4] = {};
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glBindFramebuffer(GL_FRAMEBUFFER, pass.fbo);
    glViewport(0, 0, 1, 1);
    glUseProgram(pass.program);
    glBindVertexArray(pass.vao);
    glBindTexture(GL_TEXTURE_2D, depth_);
    glUniform1i(pass.texture, 0);
    glUniform2i(pass.pixel, glPixel.x, glPixel.y);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    GLubyte rgba[4] = {};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    const unsigned k = (unsigned(rgba[0]) << 16) | (unsigned(rgba[1]) << 8) | unsigned(rgba[2]);

    glBindTexture(GL_TEXTURE_2D, GLuint(unitTexture));
    glActiveTexture(GLenum(unit));
    glBindVertexArray(GLuint(vao));
    glUseProgram(GLuint(program));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glColorMask(mask[0], mask[1], mask[2], mask[3]);
    for (int i = 0; i < 5; ++i)
        if (on[i]) glEnable(caps[i]);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(bound));
    return float(double(k) / 16777215.0);
}

}  // namespace ms::gl::webgl

namespace ms::gl {

// The probe's depth (gl/readback.hpp): the canvas's stand-in target's, while it is bound.
float readDepth(glm::ivec2 pixel, glm::ivec2 framebuffer) {
    GLint bound = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
    if (!webgl::current || GLuint(bound) != webgl::current->framebuffer())
        throw std::logic_error("the pixel probe's depth: the canvas's stand-in target is not bound (WebGL reads no "
                               "depth buffer of its own)");
    return webgl::current->depthAt({pixel.x, framebuffer.y - 1 - pixel.y});
}

}  // namespace ms::gl
