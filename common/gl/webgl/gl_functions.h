// The browser's GL: emscripten's WebGL 2 functions (OpenGL ES 3.0), called directly, in place of
// the native loader generated from GL/glcorearb.h (cmake/GenerateGlLoader.cmake). The few
// desktop calls the framework makes that WebGL 2 lacks are mapped here, once, to what it has.
#pragma once

#include <GLES3/gl3.h>

// Desktop enums the shared code names; WebGL 2 has no such state.
#ifndef GL_FILL
#define GL_FILL 0x1B02
#endif
#ifndef GL_LINE
#define GL_LINE 0x1B01
#endif
#ifndef GL_PROGRAM_POINT_SIZE
#define GL_PROGRAM_POINT_SIZE 0x8642  // ES: gl_PointSize is always honoured
#endif
#ifndef GL_STACK_OVERFLOW
#define GL_STACK_OVERFLOW 0x0503
#define GL_STACK_UNDERFLOW 0x0504
#endif

namespace ms::gl::webgl {
// WebGL 2 fills every polygon: the only mode the framework asks for (gl::resetState) is GL_FILL.
inline void polygonMode(GLenum /*face*/, GLenum /*mode*/) {}
// GL_PROGRAM_POINT_SIZE is always on in ES; enabling it there would be GL_INVALID_ENUM.
inline void enable(GLenum cap) {
    if (cap != GL_PROGRAM_POINT_SIZE) ::glEnable(cap);
}
inline void disable(GLenum cap) {
    if (cap != GL_PROGRAM_POINT_SIZE) ::glDisable(cap);
}
}  // namespace ms::gl::webgl

#define glPolygonMode ::ms::gl::webgl::polygonMode
#define glEnable ::ms::gl::webgl::enable
#define glDisable ::ms::gl::webgl::disable
