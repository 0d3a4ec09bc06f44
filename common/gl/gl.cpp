#include "gl/gl.hpp"

#include <cstdio>
#include <cstring>

#include "core/errors.hpp"
#include "core/language.hpp"

namespace ms::gl {

namespace {
const char* str(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "?";
}
}  // namespace

std::string rendererString() { return str(GL_RENDERER); }
std::string versionString() { return str(GL_VERSION); }

bool hasVersionOrExtension(int major, int minor, const char* extension) {
    GLint haveMajor = 0, haveMinor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &haveMajor);
    glGetIntegerv(GL_MINOR_VERSION, &haveMinor);
    if (haveMajor > major || (haveMajor == major && haveMinor >= minor)) return true;
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i) {
        const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (e && std::strcmp(e, extension) == 0) return true;
    }
    return false;
}

std::string hexCode(unsigned code) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", code);
    return buf;
}

std::string errorText(GLenum err) {
    const char* name = "unknown error";
    switch (err) {
        case GL_NO_ERROR: name = "GL_NO_ERROR"; break;
        case GL_INVALID_ENUM: name = "GL_INVALID_ENUM"; break;
        case GL_INVALID_VALUE: name = "GL_INVALID_VALUE"; break;
        case GL_INVALID_OPERATION: name = "GL_INVALID_OPERATION"; break;
        case GL_STACK_OVERFLOW: name = "GL_STACK_OVERFLOW"; break;
        case GL_STACK_UNDERFLOW: name = "GL_STACK_UNDERFLOW"; break;
        case GL_OUT_OF_MEMORY: name = "GL_OUT_OF_MEMORY"; break;
        case GL_INVALID_FRAMEBUFFER_OPERATION: name = "GL_INVALID_FRAMEBUFFER_OPERATION"; break;
        default: break;
    }
    return hexCode(err) + " " + name;
}

void checkError(const char* what) {
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw RuntimeError(i18n::format(_("OpenGL error {1} in {2}"), {errorText(err), what}));
}

}  // namespace ms::gl
