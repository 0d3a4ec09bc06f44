// A buffer texture: an array of RGBA float texels that a shader reads with texelFetch from a
// samplerBuffer, by index, without filtering (e.g. every corner of a triangle soup). WebGL 2 has
// no buffer textures: in the browser the same texels are the rows of a 2D texture (the .cpp).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "gl/gl.hpp"

namespace ms::gl {

class BufferTexture {
public:
    BufferTexture() = default;
    BufferTexture(const BufferTexture&) = delete;
    BufferTexture& operator=(const BufferTexture&) = delete;
    ~BufferTexture();

    // Replaces the texels (GL_RGBA32F); makes the GL objects on first use.
    void upload(const std::vector<glm::vec4>& texels);
    // Binds it to texture unit `unit`, the value of the samplerBuffer uniform; unbind leaves
    // that unit without a buffer texture.
    void bind(int unit) const;
    static void unbind(int unit);

private:
    GLuint buffer_ = 0, texture_ = 0;
};

}  // namespace ms::gl
