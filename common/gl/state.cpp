#include "gl/state.hpp"

namespace ms::gl {

void resetState() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glUseProgram(0);
    glBindVertexArray(0);
}

void clearViewport(const glm::ivec4& viewport, GLbitfield mask) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport.x, viewport.y, viewport.z, viewport.w);
    glClear(mask);
    glDisable(GL_SCISSOR_TEST);
}

Blend::Blend(bool on, Mode mode, bool depthWrite) : on_(on) {
    if (!on_) return;
    glEnable(GL_BLEND);
    if (mode == Mode::Alpha) glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    else glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    if (!depthWrite) glDepthMask(GL_FALSE);
}

Blend::~Blend() {
    if (!on_) return;
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

}  // namespace ms::gl
