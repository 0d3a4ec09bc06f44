// Dear ImGui's OpenGL3 renderer, compiled from the source Debian ships
// (libimgui-dev), on mathsynth's own GL loader. The copy inside Debian's
// libimgui.a resolves GL through libGL/GLX, which never reaches an EGL-only
// or OSMesa context; this one goes through the active backend's get-proc-address.
// Its entry points are renamed so they cannot clash with the archive's.
#include <algorithm>

#include "gl/gl.hpp"
#include "ui/imgui_gl3.hpp"

#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#define ImGui_ImplOpenGL3_Init MsImGui_ImplOpenGL3_Init
#define ImGui_ImplOpenGL3_Shutdown MsImGui_ImplOpenGL3_Shutdown
#define ImGui_ImplOpenGL3_NewFrame MsImGui_ImplOpenGL3_NewFrame
#define ImGui_ImplOpenGL3_RenderDrawData MsImGui_ImplOpenGL3_RenderDrawData
#define ImGui_ImplOpenGL3_CreateFontsTexture MsImGui_ImplOpenGL3_CreateFontsTexture
#define ImGui_ImplOpenGL3_DestroyFontsTexture MsImGui_ImplOpenGL3_DestroyFontsTexture
#define ImGui_ImplOpenGL3_CreateDeviceObjects MsImGui_ImplOpenGL3_CreateDeviceObjects
#define ImGui_ImplOpenGL3_DestroyDeviceObjects MsImGui_ImplOpenGL3_DestroyDeviceObjects

// The renderer computes each command's scissor from its clip rectangle; this cuts it to the
// limit (MsImGui_ImplOpenGL3_SetScissorLimit) in whole pixels. The limit lives here, beside the
// renderer's own state, because the renderer's source is Debian's and takes no such argument.
namespace {
bool gLimited = false;
int gLimit[4] = {0, 0, 0, 0};
void limitedScissor(GLint x, GLint y, GLsizei w, GLsizei h) {
    if (gLimited) {
        const GLint x1 = std::min(x + w, gLimit[0] + gLimit[2]), y1 = std::min(y + h, gLimit[1] + gLimit[3]);
        x = std::max(x, gLimit[0]);
        y = std::max(y, gLimit[1]);
        w = std::max(0, x1 - x);
        h = std::max(0, y1 - y);
    }
    msgl_glScissor(x, y, w, h);
}
}  // namespace

void MsImGui_ImplOpenGL3_SetScissorLimit(const int* rect) {
    gLimited = rect != nullptr;
    if (rect) std::copy(rect, rect + 4, gLimit);
}

#undef glScissor
#define glScissor limitedScissor
#include MATHSYNTH_IMGUI_GL3_SOURCE
