#include "gl/debug_output.hpp"

#include <cstdio>

#include "core/errors.hpp"
#include "core/language.hpp"

namespace ms::gl {

namespace {

bool hasKhrDebug() {
    return glDebugMessageCallback && glDebugMessageControl && hasVersionOrExtension(4, 3, "GL_KHR_debug");
}

const char* typeName(GLenum type) {
    switch (type) {
        case GL_DEBUG_TYPE_ERROR: return "error";
        case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
        case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
        case GL_DEBUG_TYPE_PORTABILITY: return "portability";
        case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
        default: return "note";
    }
}

}  // namespace

DebugOutput::DebugOutput(bool echo) : echo_(echo) {
    glGetError();  // start clean: an earlier error belongs to context creation, reported by its own check
    if (!hasKhrDebug())
        throw RuntimeError(i18n::format(
            _("--gl-debug: this OpenGL context has no KHR_debug ({1}); run without --gl-debug"), {versionString()}));
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the message arrives inside the faulty call
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    glDebugMessageCallback(&DebugOutput::onMessage, this);
    checkError("installing the GL debug callback");
}

DebugOutput::~DebugOutput() {
    glDebugMessageCallback(nullptr, nullptr);
    glDisable(GL_DEBUG_OUTPUT);
}

void APIENTRY DebugOutput::onMessage(GLenum /*source*/, GLenum type, GLuint id, GLenum /*severity*/, GLsizei length,
                                     const GLchar* message, const void* self) {
    auto* d = static_cast<DebugOutput*>(const_cast<void*>(self));
    std::string text = length >= 0 ? std::string(message, size_t(length)) : std::string(message);
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';  // the report is one line
    const bool error = type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
    if (error && d->errors_++ == 0) d->first_ = std::string(typeName(type)) + " " + hexCode(id) + ": " + text;
    if (d->echo_) std::fprintf(stderr, "GL debug (%s, id %s): %s\n", typeName(type), hexCode(id).c_str(), text.c_str());
}

void DebugOutput::check(const std::string& where) {
    if (errors_ > reported_) {
        reported_ = errors_;
        for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {}  // the same error, already reported
        throw RuntimeError(i18n::format(_("OpenGL debug output reported an {1} (during {2})"), {first_, where}));
    }
    checkError(where.c_str());
}

}  // namespace ms::gl
