#include "buffer_texture.hpp"

#include <algorithm>

namespace ms::gl {

#ifdef __EMSCRIPTEN__
// WebGL 2 has no buffer textures: there the texels fill the rows of a 2D texture, kRowTexels
// wide (within WebGL 2's smallest MAX_TEXTURE_SIZE, 2048), and the shader reads texel i at
// (i % width, i / width) (shaders/06_shading/screen_linear.glsl, texelAt).
namespace {
constexpr GLenum kTarget = GL_TEXTURE_2D;
constexpr size_t kRowTexels = 2048;
}  // namespace
#else
namespace {
constexpr GLenum kTarget = GL_TEXTURE_BUFFER;
}  // namespace
#endif

BufferTexture::~BufferTexture() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (buffer_) glDeleteBuffers(1, &buffer_);
}

void BufferTexture::upload(const std::vector<glm::vec4>& texels) {
#ifdef __EMSCRIPTEN__
    if (!texture_) glGenTextures(1, &texture_);
    const size_t width = std::clamp<size_t>(texels.size(), 1, kRowTexels);
    const size_t height = std::max<size_t>(1, (texels.size() + width - 1) / width);
    std::vector<glm::vec4> rows(texels);
    rows.resize(width * height, glm::vec4(0.0f));  // the last row's tail: never read
    glBindTexture(kTarget, texture_);
    glTexImage2D(kTarget, 0, GL_RGBA32F, GLsizei(width), GLsizei(height), 0, GL_RGBA, GL_FLOAT, rows.data());
    // RGBA32F cannot be filtered: with the default mipmap filter the texture would be incomplete
    glTexParameteri(kTarget, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(kTarget, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(kTarget, 0);
#else
    if (!buffer_) {
        glGenBuffers(1, &buffer_);
        glGenTextures(1, &texture_);
    }
    glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(texels.size() * sizeof(glm::vec4)), texels.data(), GL_STATIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, texture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer_);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
#endif
}

void BufferTexture::bind(int unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(kTarget, texture_);
}

void BufferTexture::unbind(int unit) {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(kTarget, 0);
}

}  // namespace ms::gl
