// Every GL call in mathsynth goes through this header: the function pointers are
// generated at build time from the system's GL/glcorearb.h and resolved through
// the active backend's get-proc-address (GLFW, EGL or OSMesa).
#pragma once

#include <string>

#include "gl/proc.hpp"
#include "gl_functions.h"

namespace ms::gl {

// Resolves every entry point with `getProc`. Throws RuntimeError when the
// context is older than OpenGL 3.3 core or lacks a 3.3 entry point.
void loadFunctions(GetProcAddress getProc);

// GL_RENDERER / GL_VERSION of the current context.
std::string rendererString();
std::string versionString();

// Whether the current context is at least OpenGL major.minor or names `extension` among its
// extensions (the way a feature of a later core version reaches an older context).
bool hasVersionOrExtension(int major, int minor, const char* extension);

// "0x0500": a GL enum or message id in hex, four digits at least.
std::string hexCode(unsigned code);
// "0x0502 GL_INVALID_OPERATION": a glGetError code, in hex, with its name.
std::string errorText(GLenum err);

// Throws RuntimeError naming `what` if glGetError reports an error.
void checkError(const char* what);

}  // namespace ms::gl
