// The depth of one pixel in the browser: WebGL 2 cannot read a depth buffer back (readPixels
// takes colour formats only), so the probe's depth is the far plane there (1, "nothing hit").
// The one demo whose panel shows it (projections' depth = (z_ndc + 1)/2) needs a depth pass of
// its own before it comes to the web; lighting's probe reads its surface from float colour targets.
#include "gl/gl.hpp"
#include "gl/readback.hpp"

namespace ms::gl {

float readDepth(glm::ivec2 /*pixel*/, glm::ivec2 /*framebuffer*/) { return 1.0f; }

}  // namespace ms::gl
