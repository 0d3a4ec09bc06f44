// The browser's loader: nothing to resolve (emscripten links WebGL's functions), only the
// context to check: WebGL 2, i.e. OpenGL ES 3.0, which the shaders are rewritten for (gl/program.cpp).
#include <cstring>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "gl/gl.hpp"

namespace ms::gl {

void loadFunctions(GetProcAddress /*getProc*/) {
    const GLubyte* version = glGetString(GL_VERSION);
    const char* text = version ? reinterpret_cast<const char*>(version) : "?";
    if (std::strncmp(text, "OpenGL ES 3", 11) != 0)
        throw RuntimeError(i18n::format(_("WebGL 2 (OpenGL ES 3.0) is required, the browser gives {1}"), {text}));
}

}  // namespace ms::gl
