// The `browser` backend (the web build): a WebGL 2 context on the page's canvas, through
// emscripten's HTML5 API. The page owns the canvas and its size (web/site/mathsynth-api.js sets
// the drawing buffer from its CSS size and devicePixelRatio); the frames are driven by the page's
// requestAnimationFrame, so nothing here blocks or polls.
#include <emscripten/html5.h>

#include <algorithm>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "platform/context.hpp"

namespace ms {

namespace {

class BrowserContext : public GlContext {
public:
    explicit BrowserContext(const std::string& selector) : selector_(selector) {
        EmscriptenWebGLContextAttributes attrs;
        emscripten_webgl_init_context_attributes(&attrs);
        attrs.majorVersion = 2;
        attrs.minorVersion = 0;
        attrs.alpha = false;              // an opaque scene, as the native framebuffer
        attrs.depth = true;
        attrs.stencil = false;
        attrs.antialias = false;          // the goldens are drawn without multisampling
        attrs.premultipliedAlpha = false;
        attrs.preserveDrawingBuffer = true;  // the picture stays between frames drawn only on change
        context_ = emscripten_webgl_create_context(selector_.c_str(), &attrs);
        if (context_ <= 0)
            throw RuntimeError(i18n::format(
                _("cannot create a WebGL 2 context on the canvas {1} (error {2}): this browser has no WebGL 2"),
                {selector_, std::to_string(int(context_))}));
        if (emscripten_webgl_make_context_current(context_) != EMSCRIPTEN_RESULT_SUCCESS)
            throw RuntimeError(i18n::format(_("cannot make the WebGL 2 context of {1} current"), {selector_}));
    }
    ~BrowserContext() override { emscripten_webgl_destroy_context(context_); }

    Backend backend() const override { return Backend::Browser; }
    gl::GetProcAddress procAddress() const override { return nullptr; }  // WebGL's functions are linked
    glm::ivec2 framebufferSize() const override {
        int w = 0, h = 0;
        emscripten_webgl_get_drawing_buffer_size(context_, &w, &h);
        return {std::max(1, w), std::max(1, h)};
    }
    void makeCurrent() override { emscripten_webgl_make_context_current(context_); }
    std::string description() const override { return "browser (WebGL 2, " + selector_ + ")"; }

private:
    std::string selector_;
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context_ = 0;
};

}  // namespace

std::unique_ptr<GlContext> createBrowserContext(const std::string& selector) {
    return std::make_unique<BrowserContext>(selector);
}

}  // namespace ms
