// A mesh on the GPU: one VAO, one VBO of geometry::Vertex, one index buffer.
// Attribute slots are fixed for every program: 0 position, 1 normal, 2 colour, 3 uv.
#pragma once

#include "geometry/mesh_data.hpp"
#include "gl/gl.hpp"

namespace ms::gl {

class Mesh {
public:
    Mesh() = default;
    explicit Mesh(const geometry::MeshData& data, bool dynamic = false) { upload(data, dynamic); }
    Mesh(const Mesh&) = delete;
    Mesh& operator=(const Mesh&) = delete;
    Mesh(Mesh&& o) noexcept;
    Mesh& operator=(Mesh&& o) noexcept;
    ~Mesh();

    // Replaces the contents (re-uses the buffers when the mesh was made dynamic).
    void upload(const geometry::MeshData& data, bool dynamic = false);
    void draw() const;

private:
    void release();
    GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
    GLsizei count_ = 0;
    GLenum mode_ = GL_TRIANGLES;
};

}  // namespace ms::gl
