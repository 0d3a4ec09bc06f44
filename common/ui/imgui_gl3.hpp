// The renamed ImGui OpenGL3 renderer entry points (see imgui_gl3.cpp).
#pragma once

struct ImDrawData;

bool MsImGui_ImplOpenGL3_Init(const char* glslVersion);
void MsImGui_ImplOpenGL3_Shutdown();
void MsImGui_ImplOpenGL3_NewFrame();
void MsImGui_ImplOpenGL3_RenderDrawData(ImDrawData* drawData);
// The font atlas's texture, uploaded again after the fonts are rebuilt (a new UI scale).
bool MsImGui_ImplOpenGL3_CreateFontsTexture();
void MsImGui_ImplOpenGL3_DestroyFontsTexture();
// While set, every scissor rectangle the renderer sets is cut to `rect` (x, y, width, height in
// framebuffer pixels, bottom up, as glScissor takes them): a redraw of part of a cached panel
// (ui_layer.cpp) touches exactly the pixels of the original draw inside that part, computed in
// whole pixels as the renderer computes them. Null: no limit. Set it around one render call.
void MsImGui_ImplOpenGL3_SetScissorLimit(const int* rect);
