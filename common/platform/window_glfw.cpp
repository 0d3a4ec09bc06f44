// The `window` backend: GLFW, OpenGL 3.3 core, resizable, HiDPI-aware.
#include <algorithm>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "platform/context.hpp"

namespace ms {

namespace {

std::string& lastGlfwError() {
    static std::string e;  // GLFW's error callback is a plain C function: no other place to put it
    return e;
}

void* glfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

class WindowContext final : public GlContext {
public:
    WindowContext(const std::string& title, glm::ivec2 size, bool visible, bool debug,
                  const WindowPlacement& placement) {
        const char* x11 = std::getenv("DISPLAY");
        const char* wayland = std::getenv("WAYLAND_DISPLAY");
        if ((!x11 || !*x11) && (!wayland || !*wayland))
            throw RuntimeError(
                _("no display (DISPLAY and WAYLAND_DISPLAY are unset): use --offscreen to render a PNG instead"));
        glfwSetErrorCallback([](int, const char* msg) { lastGlfwError() = msg; });
#if GLFW_VERSION_MAJOR * 100 + GLFW_VERSION_MINOR >= 304
        // GLFW 3.4 picks X11 or Wayland itself (Wayland first). Without WAYLAND_DISPLAY its Wayland
        // probe can only fail, and libwayland prints "XDG_RUNTIME_DIR is invalid" on the way: go to X11.
        if ((!wayland || !*wayland) && glfwPlatformSupported(GLFW_PLATFORM_X11))
            glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);
#endif
        if (!glfwInit())
            throw RuntimeError(i18n::format(_("cannot open the display: {1} (use --offscreen)"), {lastGlfwError()}));
        int count = 0;
        GLFWmonitor** monitors = glfwGetMonitors(&count);
        if (placement.monitor > count) {
            glfwTerminate();
            throw UsageError(i18n::format(
                count == 1 ? _("no monitor {1}: this display has {2} monitor; allowed --monitor 1")
                           : _("no monitor {1}: this display has {2} monitors; allowed --monitor 1 to {2}"),
                {std::to_string(placement.monitor), std::to_string(count)}));
        }
        GLFWmonitor* monitor = count > 0 ? monitors[std::max(0, placement.monitor - 1)] : nullptr;
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);  // shown once placed
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug ? GLFW_TRUE : GLFW_FALSE);
        window_ = glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
        if (!window_) {
            const std::string why = lastGlfwError();
            glfwTerminate();
            throw RuntimeError(i18n::format(_("no OpenGL 3.3 core context for a window: {1}"), {why}));
        }
        // Placed before it is shown: at --window-pos, else centred on the chosen monitor.
        int winW = 0, winH = 0;
        glfwGetWindowSize(window_, &winW, &winH);
        if (placement.pos) {
            glfwSetWindowPos(window_, placement.pos->x, placement.pos->y);
        } else if (monitor && placement.monitor > 0) {
            int mx = 0, my = 0, mw = 0, mh = 0;
            glfwGetMonitorWorkarea(monitor, &mx, &my, &mw, &mh);
            glfwSetWindowPos(window_, mx + std::max(0, (mw - winW) / 2), my + std::max(0, (mh - winH) / 2));
        }
        windowed_ = {placement.pos.value_or(glm::ivec2(0)), glm::ivec2(winW, winH)};
        glfwGetWindowPos(window_, &windowed_.first.x, &windowed_.first.y);
        if (visible) glfwShowWindow(window_);
        if (placement.fullscreen && monitor) enterFullscreen(monitor);
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(1);
        findCopySubBuffer();
        // Installed before ImGui's, which chains to them.
        glfwSetWindowUserPointer(window_, this);
        // Keys only count here: the shortcuts are read through ui/imgui_compat (ImGui's queue, or
        // on ImGui 1.86 a key callback of its own that chains to this one).
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int, int, int, int) { ++fromGlfw(w)->events_; });
        // Every other event that can change the picture only counts: the idle loop redraws after one.
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double, double) { ++fromGlfw(w)->events_; });
        glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int, int, int) { ++fromGlfw(w)->events_; });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double) { ++fromGlfw(w)->events_; });
        glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned) { ++fromGlfw(w)->events_; });
        glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int) { ++fromGlfw(w)->events_; });
        glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int) { ++fromGlfw(w)->events_; });
        // Each of these three may also have lost what the screen showed (presentRegions).
        glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { fromGlfw(w)->lost(); });
        glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { fromGlfw(w)->lost(); });  // exposed
        glfwSetWindowIconifyCallback(window_, [](GLFWwindow* w, int) { fromGlfw(w)->lost(); });
        glfwSetWindowContentScaleCallback(window_, [](GLFWwindow* w, float, float) { ++fromGlfw(w)->events_; });
    }
    ~WindowContext() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    Backend backend() const override { return Backend::Window; }
    gl::GetProcAddress procAddress() const override { return &glfwProc; }
    bool isWindow() const override { return true; }
    glm::ivec2 framebufferSize() const override {
        glm::ivec2 s;
        glfwGetFramebufferSize(window_, &s.x, &s.y);
        return s;
    }
    void pollEvents() override { glfwPollEvents(); }
    void waitEvents(double timeoutSec) override { glfwWaitEventsTimeout(timeoutSec); }
    int takeEventCount() override { return std::exchange(events_, 0); }
    void swapBuffers() override {
        glfwSwapBuffers(window_);
        screenLost_ = false;
        shownSize_ = framebufferSize();
    }
    bool presentRegions(const std::vector<glm::ivec4>& rects) override {
        if (!copySubBuffer_ || screenLost_ || framebufferSize() != shownSize_) return false;
        void* display = currentDisplay_();
        const unsigned long drawable = currentDrawable_();
        if (!display || !drawable) return false;
        for (const glm::ivec4& r : rects)
            if (r.z > 0 && r.w > 0) copySubBuffer_(display, drawable, r.x, r.y, r.z, r.w);
        return true;
    }
    bool presentsRegions() const override { return copySubBuffer_ != nullptr; }
    std::string description() const override {
        return copySubBuffer_ ? "window (frames shown in parts: GLX_MESA_copy_sub_buffer)" : "window";
    }
    bool shouldClose() const override { return glfwWindowShouldClose(window_); }
    float contentScale() const override {
        float x = 1.0f, y = 1.0f;
        glfwGetWindowContentScale(window_, &x, &y);
        return x > 0.0f ? x : 1.0f;
    }
    void* nativeWindow() const override { return window_; }
    void setTitle(const std::string& t) override { glfwSetWindowTitle(window_, t.c_str()); }
    void setFullscreen(bool on) override {
        if (on == fullscreen()) return;
        screenLost_ = true;
        if (on) {
            glfwGetWindowPos(window_, &windowed_.first.x, &windowed_.first.y);
            glfwGetWindowSize(window_, &windowed_.second.x, &windowed_.second.y);
            if (GLFWmonitor* m = currentMonitor()) enterFullscreen(m);
        } else {
            glfwSetWindowMonitor(window_, nullptr, windowed_.first.x, windowed_.first.y, windowed_.second.x,
                                 windowed_.second.y, GLFW_DONT_CARE);
        }
        ++events_;
    }
    bool fullscreen() const override { return glfwGetWindowMonitor(window_) != nullptr; }
    int monitorNumber() const override {
        int count = 0;
        GLFWmonitor** monitors = glfwGetMonitors(&count);
        GLFWmonitor* m = currentMonitor();
        for (int i = 0; i < count; ++i)
            if (monitors[i] == m) return i + 1;
        return 0;
    }
    int screenHeight() const override {
        GLFWmonitor* m = currentMonitor();
        const GLFWvidmode* mode = m ? glfwGetVideoMode(m) : nullptr;
        return mode ? mode->height : framebufferSize().y;
    }
    std::optional<glm::ivec2> windowedPos() const override {
        if (isWayland()) return std::nullopt;
        glm::ivec2 p = windowed_.first;
        if (!fullscreen()) glfwGetWindowPos(window_, &p.x, &p.y);
        return p;
    }
    // --size is given in the units glfwCreateWindow takes before GLFW_SCALE_TO_MONITOR scales it
    // (on X11 screen coordinates are pixels and GLFW multiplies by the content scale; on Wayland
    // the compositor scales and the size stays as given).
    glm::ivec2 windowedSize() const override {
        glm::ivec2 s = windowed_.second;
        if (!fullscreen()) glfwGetWindowSize(window_, &s.x, &s.y);
        if (isWayland()) return s;
        const float scale = contentScale();
        return glm::max(glm::ivec2(16), glm::ivec2(glm::round(glm::vec2(s) / scale)));
    }

private:
    // Mesa's software renderers (llvmpipe, softpipe) show a frame by copying the whole back buffer
    // into the window, on the program's thread; through GLX they also copy parts of it
    // (GLX_MESA_copy_sub_buffer), which presentRegions uses. Not on a GPU, whose swap is no copy,
    // nor where MATHSYNTH_FULL_SWAP=1 asks for whole frames. Only on Mesa 22 and before: Mesa
    // 22.3 (Debian 12) copies the rectangle asked for, Mesa 25.0 (Debian 13) the whole back buffer
    // whatever the rectangle (a 10x10 copy under Xvfb showed all of it), which would show the
    // column's cleared background; the releases between were not checked.
    void findCopySubBuffer() {
        const char* full = std::getenv("MATHSYNTH_FULL_SWAP");
        if (full && *full && std::string(full) != "0") return;
        using GetString = const unsigned char* (*)(unsigned);
        const auto getString = reinterpret_cast<GetString>(glfwGetProcAddress("glGetString"));
        auto string = [&](unsigned what) {
            const unsigned char* s = getString ? getString(what) : nullptr;
            return std::string(s ? reinterpret_cast<const char*>(s) : "");
        };
        const std::string renderer = string(0x1F01), version = string(0x1F02);  // GL_RENDERER, GL_VERSION
        if (renderer.find("llvmpipe") == std::string::npos && renderer.find("softpipe") == std::string::npos) return;
        const size_t mesa = version.find("Mesa ");
        if (mesa == std::string::npos || std::atoi(version.c_str() + mesa + 5) > 22) return;
        if (!glfwExtensionSupported("GLX_MESA_copy_sub_buffer")) return;  // not GLX (Wayland's EGL), or not there
        currentDisplay_ = reinterpret_cast<void* (*)()>(glfwGetProcAddress("glXGetCurrentDisplay"));
        currentDrawable_ = reinterpret_cast<unsigned long (*)()>(glfwGetProcAddress("glXGetCurrentDrawable"));
        if (currentDisplay_ && currentDrawable_)
            copySubBuffer_ = reinterpret_cast<CopySubBuffer>(glfwGetProcAddress("glXCopySubBufferMESA"));
    }
    void lost() {
        ++events_;
        screenLost_ = true;
    }
    static bool isWayland() {
#if GLFW_VERSION_MAJOR * 100 + GLFW_VERSION_MINOR >= 304
        return glfwGetPlatform() == GLFW_PLATFORM_WAYLAND;
#else
        return false;
#endif
    }
    void enterFullscreen(GLFWmonitor* m) {
        const GLFWvidmode* mode = glfwGetVideoMode(m);
        if (mode) glfwSetWindowMonitor(window_, m, 0, 0, mode->width, mode->height, mode->refreshRate);
    }
    // The monitor that holds the window's centre (GLFW has no call for it), else the primary.
    GLFWmonitor* currentMonitor() const {
        if (GLFWmonitor* m = glfwGetWindowMonitor(window_)) return m;
        int count = 0;
        GLFWmonitor** monitors = glfwGetMonitors(&count);
        int x = 0, y = 0, w = 0, h = 0;
        glfwGetWindowPos(window_, &x, &y);
        glfwGetWindowSize(window_, &w, &h);
        const glm::ivec2 c(x + w / 2, y + h / 2);
        for (int i = 0; i < count; ++i) {
            int mx = 0, my = 0;
            glfwGetMonitorPos(monitors[i], &mx, &my);
            const GLFWvidmode* mode = glfwGetVideoMode(monitors[i]);
            if (mode && c.x >= mx && c.x < mx + mode->width && c.y >= my && c.y < my + mode->height) return monitors[i];
        }
        return glfwGetPrimaryMonitor();
    }
    std::pair<glm::ivec2, glm::ivec2> windowed_{};  // position and size to return to from full screen
    static WindowContext* fromGlfw(GLFWwindow* w) { return static_cast<WindowContext*>(glfwGetWindowUserPointer(w)); }
    GLFWwindow* window_ = nullptr;
    int events_ = 0;
    // glXCopySubBufferMESA(display, drawable, x, y, width, height), and GLX's current display and
    // drawable; null unless findCopySubBuffer found all three.
    using CopySubBuffer = void (*)(void*, unsigned long, int, int, int, int);
    CopySubBuffer copySubBuffer_ = nullptr;
    void* (*currentDisplay_)() = nullptr;
    unsigned long (*currentDrawable_)() = nullptr;
    // Whether the screen may no longer show the last frame shown whole, and that frame's size.
    bool screenLost_ = true;
    glm::ivec2 shownSize_{0};
};

}  // namespace

std::unique_ptr<GlContext> createWindowContext(const std::string& title, glm::ivec2 size, bool visible, bool debug,
                                               const WindowPlacement& placement) {
    return std::make_unique<WindowContext>(title, size, visible, debug, placement);
}

}  // namespace ms
