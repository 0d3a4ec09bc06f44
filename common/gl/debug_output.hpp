// GL debug output (KHR_debug, core since 4.3): the driver's own report of every
// error, as it happens, instead of one glGetError after the last frame. On with
// --gl-debug (or MATHSYNTH_GL_DEBUG=1), which every test that runs a demo uses.
#pragma once

#include <string>

#include "gl/gl.hpp"

namespace ms::gl {

class DebugOutput {
public:
    // Installs the callback on the current context (synchronous, every message).
    // `echo`: also print every driver message (performance, portability...) to stderr.
    // Throws RuntimeError when the context has no KHR_debug.
    explicit DebugOutput(bool echo);
    ~DebugOutput();
    DebugOutput(const DebugOutput&) = delete;
    DebugOutput& operator=(const DebugOutput&) = delete;

    // Throws RuntimeError naming `where` and the driver's first error message when
    // one was reported since the last call, or when glGetError reports one.
    void check(const std::string& where);
    int errorCount() const { return errors_; }

private:
    static void APIENTRY onMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                   const GLchar* message, const void* self);
    bool echo_;
    int errors_ = 0, reported_ = 0;
    std::string first_;
};

}  // namespace ms::gl
