// The native loader: every entry point of the generated table (gl_functions.cpp) resolved
// through the backend's get-proc-address, then the context checked for OpenGL 3.3 core.
#include "core/errors.hpp"
#include "core/language.hpp"
#include "gl/gl.hpp"

namespace ms::gl {

namespace {
const char* str(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "?";
}
}  // namespace

void loadFunctions(GetProcAddress getProc) {
    for (int i = 0; i < generated::kEntryCount; ++i) {
        const auto& e = generated::kEntries[i];
        *e.slot = getProc(e.name);
    }
    if (!glGetString || !glGetIntegerv)
        throw RuntimeError(_("no usable OpenGL context: glGetString could not be resolved"));
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33)
        throw RuntimeError(i18n::format(_("OpenGL 3.3 core is required, the context gives {1}"), {str(GL_VERSION)}));
    // A 3.3 entry point we use everywhere: if it is missing the loader is broken.
    if (!glGenVertexArrays || !glBindVertexArray || !glDrawElements || !glUniformMatrix4fv)
        throw RuntimeError(_("OpenGL 3.3 entry points missing from the context"));
}

}  // namespace ms::gl
