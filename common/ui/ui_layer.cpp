#include "ui/ui_layer.hpp"

#include <filesystem>
#include <imgui.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include "app/errors.hpp"
#include "ui/imgui_gl3.hpp"

namespace ms::ui {

namespace {
// Latin-1 for French, Greek for the course's α β γ, and the symbols its
// formulas use: ‖ • ′ (general punctuation), ₀-₉ ᵢ subscripts, ℝ, arrows,
// ∃ ∈ ≡ ≤ ≥ ≈ ∞ √ · (mathematical operators), ᵀ.
const ImWchar kGlyphRanges[] = {
    0x0020, 0x00FF,  // Basic Latin + Latin-1
    0x0370, 0x03FF,  // Greek
    0x1D00, 0x1D7F,  // phonetic extensions (ᵀ, ᵢ)
    0x2000, 0x206F,  // general punctuation
    0x2070, 0x209F,  // superscripts and subscripts
    0x2100, 0x214F,  // letterlike symbols (ℝ)
    0x2190, 0x21FF,  // arrows
    0x2200, 0x22FF,  // mathematical operators
    0x2300, 0x23FF,  // technical (⌈ ⌉ ⎡ ⎤)
    0x25A0, 0x25FF,  // geometric shapes (▶ ◀)
    0x2700, 0x27BF,  // dingbats (✓ ✗)
    0,
};
}  // namespace

UiLayer::UiLayer(void* window, float scale, const std::string& fontFile) : windowed_(window != nullptr), scale_(scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the current folder: layout is ours, and reproducible
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.ScaleAllSizes(scale);
    std::error_code ec;
    if (!std::filesystem::exists(fontFile, ec))
        throw RuntimeError("UI font not found: " + fontFile + " (install fonts-dejavu-core)");
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    if (!io.Fonts->AddFontFromFileTTF(fontFile.c_str(), 16.0f * scale, &cfg, kGlyphRanges))
        throw RuntimeError("cannot load UI font " + fontFile);
    if (window) {
        if (!ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(window), true))
            throw RuntimeError("ImGui: cannot initialise the GLFW backend");
    }
    if (!MsImGui_ImplOpenGL3_Init("#version 330 core")) throw RuntimeError("ImGui: cannot initialise the OpenGL 3 renderer");
}

UiLayer::~UiLayer() {
    MsImGui_ImplOpenGL3_Shutdown();
    if (windowed_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void UiLayer::newFrame(float dt, glm::ivec2 fb) {
    MsImGui_ImplOpenGL3_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (windowed_) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        io.DisplaySize = ImVec2(float(fb.x), float(fb.y));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    }
    io.DeltaTime = dt > 0.0f ? dt : 1.0f / 60.0f;
    framebufferScale_ = {io.DisplayFramebufferScale.x, io.DisplayFramebufferScale.y};
    ImGui::NewFrame();
}

void UiLayer::drawLabels(const std::vector<geometry::ScreenLabel>& labels) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const glm::vec2 s = 1.0f / framebufferScale_;
    for (const auto& l : labels) {
        const ImVec2 a(l.clip.x * s.x, l.clip.y * s.y), b((l.clip.x + l.clip.z) * s.x, (l.clip.y + l.clip.w) * s.y);
        draw->PushClipRect(a, b, true);
        const ImVec2 size = ImGui::CalcTextSize(l.text.c_str());
        const ImVec2 p(l.pos.x * s.x - size.x * 0.5f, l.pos.y * s.y - size.y * 0.5f);
        draw->AddRectFilled(ImVec2(p.x - 3, p.y - 1), ImVec2(p.x + size.x + 3, p.y + size.y + 1), IM_COL32(0, 0, 0, 150), 3.0f);
        draw->AddText(p, ImGui::ColorConvertFloat4ToU32(ImVec4(l.color.r, l.color.g, l.color.b, l.color.a)), l.text.c_str());
        draw->PopClipRect();
    }
}

void UiLayer::render(bool draw) {
    ImGui::Render();
    if (draw) MsImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace ms::ui
