#include "buffer_texture.hpp"

namespace ms::gl {

BufferTexture::~BufferTexture() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (buffer_) glDeleteBuffers(1, &buffer_);
}

void BufferTexture::upload(const std::vector<glm::vec4>& texels) {
    if (!buffer_) {
        glGenBuffers(1, &buffer_);
        glGenTextures(1, &texture_);
    }
    glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(texels.size() * sizeof(glm::vec4)), texels.data(), GL_STATIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, texture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer_);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void BufferTexture::bind(int unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_BUFFER, texture_);
}

void BufferTexture::unbind(int unit) {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

}  // namespace ms::gl
