// Every difference between the Dear ImGui versions mathsynth builds with, decided
// here and only here, by IMGUI_VERSION_NUM: Debian 12 ships 1.86, Debian 13 and
// Ubuntu 24.04 ship 1.90.1. The rest of the code calls these functions and never
// tests the version itself.
//   - draw lists: ImDrawData::CmdLists is a borrowed ImDrawList** before 1.89.8,
//     an owned ImVector<ImDrawList*> from 1.89.8 on;
//   - keyboard: 1.87 added an input event queue (io.AddKeyEvent, AddMousePosEvent...,
//     fed by ImGui's GLFW backend); before it, a key pressed and released inside one
//     frame is lost. On both, a GLFW key callback of ours queues the shortcuts' presses
//     with Ctrl as it was at the press (ImGui's queue gives the frame's Ctrl);
//   - fonts: 1.89.8 added ImFontConfig::RasterizerDensity, which rasterises a font
//     for a HiDPI framebuffer at its logical size; before it, the font is loaded
//     at the framebuffer's size and drawn scaled by io.FontGlobalScale.
#pragma once

#include <imgui.h>

#include <initializer_list>
#include <string>
#include <vector>

struct GLFWwindow;

namespace ms::ui::compat {

// The ImGui headers this build was compiled against, e.g. "1.86" (written into screenshots).
const char* imguiVersion();

// Points `d` at `lists` (some of a frame's draw lists), with matching totals.
void setDrawLists(ImDrawData& d, const std::vector<ImDrawList*>& lists);

// Loads the UI font (a TrueType file's bytes, already checked by ui/font_file) `sizePx` logical pixels high for a
// framebuffer `density` times denser
// than ImGui's coordinates (1 except on HiDPI Wayland/macOS-style scaling). Null on failure.
ImFont* addFont(const std::vector<unsigned char>& ttf, float sizePx, float density, const ImWchar* ranges);

// A shortcut pressed: its GLFW key code, and whether Ctrl was held when it went down (read at
// the press: a quick Ctrl+PageDown is often released before the next frame looks).
struct Shortcut {
    int key;
    bool ctrl;
};

// The application's keyboard shortcuts (GLFW key codes), pressed or auto-repeated since the
// previous frame, in order, each with Ctrl as it was at its press. Construct it before ImGui's
// GLFW backend is initialised: it installs the GLFW key callback that ImGui's backend chains to.
class ShortcutKeys {
public:
    explicit ShortcutKeys(GLFWwindow* window);  // null offscreen: no keys
    ~ShortcutKeys();
    ShortcutKeys(const ShortcutKeys&) = delete;
    ShortcutKeys& operator=(const ShortcutKeys&) = delete;

    // Call between ImGui::NewFrame and ImGui::Render. `keys` are the GLFW key codes the app uses.
    std::vector<Shortcut> take(std::initializer_list<int> keys);

private:
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    GLFWwindow* window_;
    std::vector<Shortcut> queued_;  // the presses since the last take(), from GLFW's key callback
};

}  // namespace ms::ui::compat
