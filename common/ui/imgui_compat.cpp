// The ImGui version differences (see imgui_compat.hpp). Each #if names the
// release that changed the API; nothing of ImGui itself is copied here.
#include "ui/imgui_compat.hpp"

#include <algorithm>
#include <cstring>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/errors.hpp"

// 1.87: the input event queue (io.AddKeyEvent...) and named keys (ImGuiKey_PageDown).
#define MS_IMGUI_HAS_INPUT_QUEUE (IMGUI_VERSION_NUM >= 18700)
// 1.89.8: ImDrawData::CmdLists becomes an owned ImVector; ImFontConfig::RasterizerDensity.
#define MS_IMGUI_OWNS_CMD_LISTS (IMGUI_VERSION_NUM >= 18980)
#define MS_IMGUI_HAS_RASTERIZER_DENSITY (IMGUI_VERSION_NUM >= 18980)

namespace ms::ui::compat {

const char* imguiVersion() { return IMGUI_VERSION; }

void setDrawLists(ImDrawData& d, const std::vector<ImDrawList*>& lists) {
#if MS_IMGUI_OWNS_CMD_LISTS
    d.CmdLists.resize(int(lists.size()));
    std::copy(lists.begin(), lists.end(), d.CmdLists.Data);
#else
    d.CmdLists = const_cast<ImDrawList**>(lists.data());
#endif
    d.CmdListsCount = int(lists.size());
    d.TotalVtxCount = d.TotalIdxCount = 0;
    for (const ImDrawList* l : lists) {
        d.TotalVtxCount += l->VtxBuffer.Size;
        d.TotalIdxCount += l->IdxBuffer.Size;
    }
}

ImFont* addFont(const std::vector<unsigned char>& ttf, float sizePx, float density, const ImWchar* ranges) {
    ImGuiIO& io = ImGui::GetIO();
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    void* data = IM_ALLOC(ttf.size());  // the atlas owns and frees it
    std::memcpy(data, ttf.data(), ttf.size());
#if MS_IMGUI_HAS_RASTERIZER_DENSITY
    cfg.RasterizerDensity = density;
    return io.Fonts->AddFontFromMemoryTTF(data, int(ttf.size()), sizePx, &cfg, ranges);
#else
    io.FontGlobalScale = 1.0f / density;  // rasterised at framebuffer pixels, laid out in ImGui's units
    return io.Fonts->AddFontFromMemoryTTF(data, int(ttf.size()), sizePx * density, &cfg, ranges);
#endif
}

namespace {
#if MS_IMGUI_HAS_INPUT_QUEUE
// The named ImGui key for a GLFW key code the app uses as a shortcut.
ImGuiKey namedKey(int glfwKey) {
    if (glfwKey >= GLFW_KEY_F1 && glfwKey <= GLFW_KEY_F12) return ImGuiKey(ImGuiKey_F1 + (glfwKey - GLFW_KEY_F1));
    if (glfwKey >= GLFW_KEY_0 && glfwKey <= GLFW_KEY_9) return ImGuiKey(ImGuiKey_0 + (glfwKey - GLFW_KEY_0));
    if (glfwKey >= GLFW_KEY_A && glfwKey <= GLFW_KEY_Z) return ImGuiKey(ImGuiKey_A + (glfwKey - GLFW_KEY_A));
    switch (glfwKey) {
        case GLFW_KEY_PAGE_UP: return ImGuiKey_PageUp;
        case GLFW_KEY_PAGE_DOWN: return ImGuiKey_PageDown;
        case GLFW_KEY_HOME: return ImGuiKey_Home;
        case GLFW_KEY_END: return ImGuiKey_End;
        case GLFW_KEY_ESCAPE: return ImGuiKey_Escape;
        case GLFW_KEY_SPACE: return ImGuiKey_Space;
        case GLFW_KEY_ENTER: return ImGuiKey_Enter;
        case GLFW_KEY_KP_ENTER: return ImGuiKey_KeypadEnter;
        case GLFW_KEY_TAB: return ImGuiKey_Tab;
        case GLFW_KEY_PERIOD: return ImGuiKey_Period;
        case GLFW_KEY_EQUAL: return ImGuiKey_Equal;
        case GLFW_KEY_MINUS: return ImGuiKey_Minus;
        case GLFW_KEY_KP_ADD: return ImGuiKey_KeypadAdd;
        case GLFW_KEY_KP_SUBTRACT: return ImGuiKey_KeypadSubtract;
        case GLFW_KEY_KP_0: return ImGuiKey_Keypad0;
        case GLFW_KEY_LEFT: return ImGuiKey_LeftArrow;
        case GLFW_KEY_RIGHT: return ImGuiKey_RightArrow;
        case GLFW_KEY_UP: return ImGuiKey_UpArrow;
        case GLFW_KEY_DOWN: return ImGuiKey_DownArrow;
        default:
            throw RuntimeError("no ImGui key for GLFW key " + std::to_string(glfwKey) +
                               " (add it to imgui_compat.cpp)");
    }
}
#endif
}  // namespace

#if !MS_IMGUI_HAS_INPUT_QUEUE
namespace {
// The one window's queue and the key callback installed before it (the window context's,
// which counts events for the idle loop). The window's user pointer belongs to the context.
ShortcutKeys* gQueue = nullptr;
GLFWkeyfun gPrevious = nullptr;
}  // namespace
#endif

ShortcutKeys::ShortcutKeys(GLFWwindow* window) : window_(window) {
#if !MS_IMGUI_HAS_INPUT_QUEUE
    if (window_) {
        gQueue = this;
        gPrevious = glfwSetKeyCallback(window_, &ShortcutKeys::onKey);
    }
#endif
}

ShortcutKeys::~ShortcutKeys() {
#if !MS_IMGUI_HAS_INPUT_QUEUE
    if (window_) {
        glfwSetKeyCallback(window_, gPrevious);
        gQueue = nullptr;
        gPrevious = nullptr;
    }
#endif
}

void ShortcutKeys::onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
#if !MS_IMGUI_HAS_INPUT_QUEUE
    if (gPrevious) gPrevious(w, key, scancode, action, mods);
    if ((action == GLFW_PRESS || action == GLFW_REPEAT) && gQueue)
        gQueue->queued_.push_back({key, (mods & GLFW_MOD_CONTROL) != 0});
#else
    (void)w, (void)key, (void)scancode, (void)action, (void)mods;
#endif
}

std::vector<Shortcut> ShortcutKeys::take(std::initializer_list<int> keys) {
    std::vector<Shortcut> pressed;
#if MS_IMGUI_HAS_INPUT_QUEUE
    // ImGui's queue trickles a press and release inside one frame over two frames: none is lost,
    // and the modifiers it reports are those of the frame the press is seen in.
    for (const int k : keys)
        if (ImGui::IsKeyPressed(namedKey(k), true)) pressed.push_back({k, ImGui::GetIO().KeyCtrl});
#else
    for (const Shortcut& s : queued_)
        if (std::find(keys.begin(), keys.end(), s.key) != keys.end()) pressed.push_back(s);
    queued_.clear();
#endif
    return pressed;
}

}  // namespace ms::ui::compat
