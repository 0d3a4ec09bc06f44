// The `egl` backend: headless EGL. Prefers a hardware device from
// EGL_EXT_platform_device (a real GPU), then Mesa's surfaceless platform, then
// any device. No surface: the application renders into a framebuffer object.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "platform/context.hpp"

namespace ms {
namespace {

void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

bool hasExtension(const char* list, const char* ext) {
    if (!list) return false;
    const size_t n = std::strlen(ext);
    for (const char* p = list; (p = std::strstr(p, ext)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

class EglContext final : public GlContext {
public:
    EglContext(glm::ivec2 size, bool debug) : size_(size) {
        const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        auto getPlatformDisplay =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (getPlatformDisplay) display_ = pickDisplay(clientExts, getPlatformDisplay);
        if (display_ == EGL_NO_DISPLAY) {
            display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
            where_ = "default display";
        }
        EGLint major = 0, minor = 0;
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
            throw RuntimeError(_("EGL: no display could be initialised (is Mesa's libegl-mesa0 installed?)"));
        if (!eglBindAPI(EGL_OPENGL_API)) throw RuntimeError(_("EGL: desktop OpenGL is not supported by this EGL"));
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                        EGL_BLUE_SIZE, 8, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint numConfigs = 0;
        if (!eglChooseConfig(display_, configAttribs, &config, 1, &numConfigs) || numConfigs == 0)
            config = nullptr;  // EGL_KHR_no_config_context below
        std::vector<EGLint> ctxAttribs = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
        if (debug) ctxAttribs.insert(ctxAttribs.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});  // EGL 1.5
        ctxAttribs.push_back(EGL_NONE);
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctxAttribs.data());
        if (context_ == EGL_NO_CONTEXT) {
            eglTerminate(display_);
            throw RuntimeError(i18n::format(_("EGL: no OpenGL 3.3 core context on {1}"), {where_}));
        }
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            eglDestroyContext(display_, context_);
            eglTerminate(display_);
            throw RuntimeError(i18n::format(_("EGL: cannot make a surfaceless context current on {1}"), {where_}));
        }
    }
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    Backend backend() const override { return Backend::Egl; }
    gl::GetProcAddress procAddress() const override { return &eglProc; }
    glm::ivec2 framebufferSize() const override { return size_; }
    std::string description() const override { return "egl (" + where_ + ")"; }

private:
    EGLDisplay pickDisplay(const char* clientExts, PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay) {
        std::vector<EGLDeviceEXT> devices;
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        auto deviceString =
            reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
        if (hasExtension(clientExts, "EGL_EXT_platform_device") && queryDevices && deviceString) {
            EGLint n = 0;
            if (queryDevices(0, nullptr, &n) && n > 0) {
                devices.resize(n);
                queryDevices(n, devices.data(), &n);
                devices.resize(n);
            }
        }
        // 1. a hardware device (a real GPU)
        for (size_t i = 0; i < devices.size(); ++i) {
            if (hasExtension(deviceString(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
            EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            if (d != EGL_NO_DISPLAY && tryInit(d)) {
                where_ = "device " + std::to_string(i);
                return d;
            }
        }
        // 2. Mesa's surfaceless platform
        if (hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
            EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            if (d != EGL_NO_DISPLAY && tryInit(d)) {
                where_ = "surfaceless";
                return d;
            }
        }
        // 3. any device, software included
        for (size_t i = 0; i < devices.size(); ++i) {
            EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            if (d != EGL_NO_DISPLAY && tryInit(d)) {
                where_ = "software device " + std::to_string(i);
                return d;
            }
        }
        return EGL_NO_DISPLAY;
    }
    static bool tryInit(EGLDisplay d) {
        EGLint major = 0, minor = 0;
        return eglInitialize(d, &major, &minor) == EGL_TRUE;
    }

    glm::ivec2 size_;
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string where_ = "?";
};

}  // namespace

std::unique_ptr<GlContext> createEglContext(glm::ivec2 size, bool debug) {
    return std::make_unique<EglContext>(size, debug);
}

}  // namespace ms
