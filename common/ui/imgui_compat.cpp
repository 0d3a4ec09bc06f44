// The ImGui version differences (see imgui_compat.hpp). Each #if names the
// release that changed the API; nothing of ImGui itself is copied here.
#include "ui/imgui_compat.hpp"

#include <algorithm>
#include <cstring>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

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
// The one window's queue and the key callback installed before it (the window context's,
// which counts events for the idle loop). The window's user pointer belongs to the context.
ShortcutKeys* gQueue = nullptr;
GLFWkeyfun gPrevious = nullptr;
}  // namespace

ShortcutKeys::ShortcutKeys(GLFWwindow* window) : window_(window) {
    if (window_) {
        gQueue = this;
        gPrevious = glfwSetKeyCallback(window_, &ShortcutKeys::onKey);
    }
}

ShortcutKeys::~ShortcutKeys() {
    if (window_) {
        glfwSetKeyCallback(window_, gPrevious);
        gQueue = nullptr;
        gPrevious = nullptr;
    }
}

void ShortcutKeys::onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
    if (gPrevious) gPrevious(w, key, scancode, action, mods);
    if ((action == GLFW_PRESS || action == GLFW_REPEAT) && gQueue)
        gQueue->queued_.push_back({key, (mods & GLFW_MOD_CONTROL) != 0});
}

// GLFW's own events, on every ImGui. ImGui's queue (1.87 on) keeps a press, but its Ctrl is the
// frame's: a press and Ctrl's release read in one frame (Ctrl let go before the key, on a slow
// frame) made Ctrl+PageDown a PageDown. GLFW's modifiers are those of the press itself.
std::vector<Shortcut> ShortcutKeys::take(std::initializer_list<int> keys) {
    std::vector<Shortcut> pressed;
    for (const Shortcut& s : queued_)
        if (std::find(keys.begin(), keys.end(), s.key) != keys.end()) pressed.push_back(s);
    queued_.clear();
    return pressed;
}

}  // namespace ms::ui::compat
