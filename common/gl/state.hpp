// The GL state a demo may count on when its render() begins, and the one blend switch.
// The framework calls resetState() before every render, so no demo has to undo what the UI
// (or another view of the same demo) left on: blending, scissor, culling, masks.
#pragma once

#include <glm/glm.hpp>

#include "gl/gl.hpp"

namespace ms::gl {

// Depth test on (LESS) and writing, colour writing, no blending, no scissor, no culling,
// filled polygons, counter-clockwise front faces, no program or vertex array bound.
void resetState();

// Clears `mask` (GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT) inside one viewport (a pane) only,
// where glClear alone clears the whole framebuffer; the scissor is off again afterwards.
void clearViewport(const glm::ivec4& viewport, GLbitfield mask);

// Alpha blending (src·α + dst·(1 − α), or premultiplied) while in scope; with `depthWrite`
// false the blended surface also leaves the depth buffer alone. Off again at the scope's end.
class Blend {
public:
    enum class Mode { Alpha, Premultiplied };
    explicit Blend(bool on = true, Mode mode = Mode::Alpha, bool depthWrite = true);
    Blend(const Blend&) = delete;
    Blend& operator=(const Blend&) = delete;
    ~Blend();

private:
    bool on_;
};

}  // namespace ms::gl
