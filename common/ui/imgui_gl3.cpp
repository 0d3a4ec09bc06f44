// Dear ImGui's OpenGL3 renderer, compiled from the source Debian ships
// (libimgui-dev), on mathsynth's own GL loader. The copy inside Debian's
// libimgui.a resolves GL through libGL/GLX, which never reaches an EGL-only
// or OSMesa context; this one goes through the active backend's get-proc-address.
// Its entry points are renamed so they cannot clash with the archive's.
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
#include MATHSYNTH_IMGUI_GL3_SOURCE
