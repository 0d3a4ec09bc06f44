// The `osmesa` backend: Mesa's off-screen software renderer, core profile.
// Mesa removed OSMesa in 25.1, so this file is compiled only when it is found.
#include "platform/context.hpp"

#include <GL/osmesa.h>

#include <vector>

#include "core/errors.hpp"
#include "core/language.hpp"

namespace ms {
namespace {

void* osmesaProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsMesaContext final : public GlContext {
public:
    explicit OsMesaContext(glm::ivec2 size) : size_(size), buffer_(size_t(size.x) * size.y * 4) {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                               OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
        context_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!context_) throw RuntimeError(_("OSMesa: no OpenGL 3.3 core context could be created"));
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, size.x, size.y)) {
            OSMesaDestroyContext(context_);
            throw RuntimeError(_("OSMesa: cannot make the context current"));
        }
    }
    ~OsMesaContext() override { OSMesaDestroyContext(context_); }
    Backend backend() const override { return Backend::OsMesa; }
    gl::GetProcAddress procAddress() const override { return &osmesaProc; }
    glm::ivec2 framebufferSize() const override { return size_; }

private:
    glm::ivec2 size_;
    std::vector<unsigned char> buffer_;
    OSMesaContext context_ = nullptr;
};

}  // namespace

bool osmesaBuilt() { return true; }
std::unique_ptr<GlContext> createOsMesaContext(glm::ivec2 size) { return std::make_unique<OsMesaContext>(size); }

}  // namespace ms
