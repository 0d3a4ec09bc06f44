// The ways a demo runs, behind one interface: a GLFW window, headless EGL, headless OSMesa,
// and the browser's WebGL 2 canvas (platform/browser.cpp, the web build only). Offscreen contexts render into a
// framebuffer object
// that the application owns; the window renders into its default framebuffer.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/proc.hpp"

namespace ms {

enum class Backend { Window, Egl, OsMesa, Browser };

const char* backendName(Backend b);

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual Backend backend() const = 0;
    virtual gl::GetProcAddress procAddress() const = 0;
    virtual bool isWindow() const { return false; }
    // The browser: a page may hold several canvases, one context each; the one a call draws with
    // is made current first. The native backends have one context, current from its creation.
    virtual void makeCurrent() {}
    // Size of what we render into, in pixels.
    virtual glm::ivec2 framebufferSize() const = 0;
    // Window only: events, buffer swap, close request, HiDPI content scale.
    virtual void pollEvents() {}
    // Window only: sleeps until an event arrives or `timeoutSec` passes (an idle window
    // costs no CPU), then handles the events as pollEvents does.
    virtual void waitEvents(double /*timeoutSec*/) {}
    // Window only: how many events (input, resize, expose, focus) arrived since the last
    // call; a window redraws only after one, or while something animates.
    virtual int takeEventCount() { return 0; }
    virtual void swapBuffers() {}
    // Window only: shows the back buffer's `rects` alone (x, y, width, height, rows bottom up),
    // the screen keeping the last frame everywhere else; false, with nothing shown, where it
    // cannot (not a software renderer, or the screen lost the last frame: exposed, resized),
    // and then swapBuffers shows it all.
    virtual bool presentRegions(const std::vector<glm::ivec4>& /*rects*/) { return false; }
    // Window only: whether presentRegions may show parts at all on this context.
    virtual bool presentsRegions() const { return false; }
    virtual bool shouldClose() const { return false; }
    virtual float contentScale() const { return 1.0f; }
    virtual void* nativeWindow() const { return nullptr; }
    virtual void setTitle(const std::string&) {}
    // Window only: full screen on the window's monitor (its current video mode), and back to
    // the window it was. The app then gives the panel the automatic scale of the screen (app/panel.cpp).
    virtual void setFullscreen(bool /*on*/) {}
    virtual bool fullscreen() const { return false; }
    // Window only: the monitor the window is on (1-based, as --monitor counts), and where it
    // stands when not full screen, in the units --window-pos and --size take (none on Wayland,
    // where a client cannot know or choose its position).
    virtual int monitorNumber() const { return 0; }
    // The height in pixels of the screen the picture is shown on: the window's monitor (its video
    // mode), the framebuffer offscreen. The automatic UI scale is chosen from it.
    virtual int screenHeight() const { return framebufferSize().y; }
    virtual std::optional<glm::ivec2> windowedPos() const { return std::nullopt; }
    virtual glm::ivec2 windowedSize() const { return framebufferSize(); }
    // Extra identification for --verbose (EGL device, etc.).
    virtual std::string description() const { return backendName(backend()); }
};

bool osmesaBuilt();

// Each throws RuntimeError (or UsageError for a backend not built) with one line.
// `debug` asks for a debug context (--gl-debug) where the backend has one
// (EGL_CONTEXT_OPENGL_DEBUG, GLFW_OPENGL_DEBUG_CONTEXT; OSMesa has no such
// attribute, and Mesa gives KHR_debug output on any context).
// Where a window opens: `monitor` 1-based (0: the primary), `pos` in screen coordinates.
// A monitor that does not exist is a UsageError naming how many there are.
struct WindowPlacement {
    bool fullscreen = false;
    int monitor = 0;
    std::optional<glm::ivec2> pos;
};
std::unique_ptr<GlContext> createWindowContext(const std::string& title, glm::ivec2 size, bool visible,
                                               bool debug = false, const WindowPlacement& placement = {});
std::unique_ptr<GlContext> createEglContext(glm::ivec2 size, bool debug = false);
std::unique_ptr<GlContext> createOsMesaContext(glm::ivec2 size);
// The web build: a WebGL 2 context on the page's canvas `selector` ("#id"), made current; its
// size is the canvas's drawing buffer, which the page sets (web/session.hpp: resize).
std::unique_ptr<GlContext> createBrowserContext(const std::string& selector);

}  // namespace ms
