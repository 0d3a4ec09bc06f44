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
