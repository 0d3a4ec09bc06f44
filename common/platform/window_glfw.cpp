// The `window` backend: GLFW, OpenGL 3.3 core, resizable, HiDPI-aware.
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/errors.hpp"
#include "platform/context.hpp"
#include "ui/language.hpp"

namespace ms {

const char* backendName(Backend b) {
    switch (b) {
        case Backend::Window: return "window";
        case Backend::Egl: return "egl";
        case Backend::OsMesa: return "osmesa";
    }
    return "?";
}

namespace {

std::string& lastGlfwError() {
    static std::string e;  // GLFW's error callback is a plain C function: no other place to put it
    return e;
}

void* glfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

class WindowContext final : public GlContext {
public:
    WindowContext(const std::string& title, glm::ivec2 size, bool visible, bool debug) {
        const char* x11 = std::getenv("DISPLAY");
        const char* wayland = std::getenv("WAYLAND_DISPLAY");
        if ((!x11 || !*x11) && (!wayland || !*wayland))
            throw RuntimeError(_("no display (DISPLAY and WAYLAND_DISPLAY are unset): use --offscreen to render a PNG instead"));
        glfwSetErrorCallback([](int, const char* msg) { lastGlfwError() = msg; });
#if GLFW_VERSION_MAJOR * 100 + GLFW_VERSION_MINOR >= 304
        // GLFW 3.4 picks X11 or Wayland itself (Wayland first). Without WAYLAND_DISPLAY its Wayland
        // probe can only fail, and libwayland prints "XDG_RUNTIME_DIR is invalid" on the way: go to X11.
        if ((!wayland || !*wayland) && glfwPlatformSupported(GLFW_PLATFORM_X11)) glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);
#endif
        if (!glfwInit()) throw RuntimeError(i18n::format(_("cannot open the display: {1} (use --offscreen)"), {lastGlfwError()}));
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
        glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug ? GLFW_TRUE : GLFW_FALSE);
        window_ = glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
        if (!window_) {
            const std::string why = lastGlfwError();
            glfwTerminate();
            throw RuntimeError(i18n::format(_("no OpenGL 3.3 core context for a window: {1}"), {why}));
        }
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(1);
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
        glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { ++fromGlfw(w)->events_; });
        glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { ++fromGlfw(w)->events_; });  // exposed
        glfwSetWindowIconifyCallback(window_, [](GLFWwindow* w, int) { ++fromGlfw(w)->events_; });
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
    void swapBuffers() override { glfwSwapBuffers(window_); }
    bool shouldClose() const override { return glfwWindowShouldClose(window_); }
    float contentScale() const override {
        float x = 1.0f, y = 1.0f;
        glfwGetWindowContentScale(window_, &x, &y);
        return x > 0.0f ? x : 1.0f;
    }
    void* nativeWindow() const override { return window_; }
    void setTitle(const std::string& t) override { glfwSetWindowTitle(window_, t.c_str()); }

private:
    static WindowContext* fromGlfw(GLFWwindow* w) { return static_cast<WindowContext*>(glfwGetWindowUserPointer(w)); }
    GLFWwindow* window_ = nullptr;
    int events_ = 0;
};

}  // namespace

std::unique_ptr<GlContext> createWindowContext(const std::string& title, glm::ivec2 size, bool visible, bool debug) {
    return std::make_unique<WindowContext>(title, size, visible, debug);
}

}  // namespace ms
