// The three ways a demo runs, behind one interface: a GLFW window, headless
// EGL, headless OSMesa. Offscreen contexts render into a framebuffer object
// that the application owns; the window renders into its default framebuffer.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "gl/proc.hpp"

namespace ms {

enum class Backend { Window, Egl, OsMesa };

const char* backendName(Backend b);

struct InputState;  // app/input.hpp

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual Backend backend() const = 0;
    virtual gl::GetProcAddress procAddress() const = 0;
    virtual bool isWindow() const { return false; }
    // Size of what we render into, in pixels.
    virtual glm::ivec2 framebufferSize() const = 0;
    // Window only: events, buffer swap, close request, HiDPI content scale.
    virtual void pollEvents() {}
    virtual void swapBuffers() {}
    virtual bool shouldClose() const { return false; }
    virtual float contentScale() const { return 1.0f; }
    virtual void* nativeWindow() const { return nullptr; }
    virtual void setTitle(const std::string&) {}
    // Extra identification for --verbose (EGL device, etc.).
    virtual std::string description() const { return backendName(backend()); }
};

bool osmesaBuilt();

// Each throws RuntimeError (or UsageError for a backend not built) with one line.
std::unique_ptr<GlContext> createWindowContext(const std::string& title, glm::ivec2 size, bool visible);
std::unique_ptr<GlContext> createEglContext(glm::ivec2 size);
std::unique_ptr<GlContext> createOsMesaContext(glm::ivec2 size);

}  // namespace ms
