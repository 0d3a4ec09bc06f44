// The renamed ImGui OpenGL3 renderer entry points (see imgui_gl3.cpp).
#pragma once

struct ImDrawData;

bool MsImGui_ImplOpenGL3_Init(const char* glslVersion);
void MsImGui_ImplOpenGL3_Shutdown();
void MsImGui_ImplOpenGL3_NewFrame();
void MsImGui_ImplOpenGL3_RenderDrawData(ImDrawData* drawData);
