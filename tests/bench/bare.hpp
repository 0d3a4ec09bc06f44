// The floor a demo is measured against (./run bench): a bare program that draws the
// same picture as a demo's preset — same meshes (common/geometry), same camera (the
// same OrbitCamera numbers), same resolution, a minimal shader for the same lighting —
// with nothing else: plain EGL, one framebuffer object, the generated GL loader, no
// framework, no UI. It prints the table a demo's --bench prints, so one parser reads both.
//
//   bare_NAME [--bench N] [--size WxH] [--preset NAME] [--screenshot PATH.png]
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "geometry/mesh_data.hpp"
#include "gl/gl.hpp"

namespace bare {

struct Args {
    int frames = 200;             // timed frames, after 10 untimed ones
    glm::ivec2 size{1280, 720};
    std::string preset;           // one of the program's presets (first by default)
    std::string screenshot;       // PNG of the last frame, to compare with the demo's
};

// Parses the command line; a bad argument prints one line and exits 2.
Args parseArgs(int argc, char** argv, const std::vector<std::string>& presets);

// A surfaceless EGL context (OpenGL 3.3 core), the GL loader, and a bound framebuffer
// object of `size` with colour (RGBA8) and depth-stencil (24 + 8 bits), as the demos' egl backend has.
void openContext(glm::ivec2 size);

// Compiles and links; exits 1 with the log on failure.
GLuint program(const char* vert, const char* frag);
GLint uniform(GLuint program, const char* name);

// A static mesh: one vertex array, one draw call (positions at 0, normals at 1, colours at 2).
struct Mesh {
    GLuint vao = 0;
    GLsizei count = 0;
    GLenum mode = GL_TRIANGLES;
    void draw() const;
};
Mesh upload(const ms::geometry::MeshData& data);

// The demos' gizmos (lines, arrows, points) and head-lit solids, with everything uploaded
// once: lines in one static buffer and one draw call, each solid one draw call of the
// gizmo meshes (sphere 24 x 12, cylinder and cone of 16 segments), as the demos draw them.
class Sketch {
public:
    Sketch();
    void line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color);
    void dashedLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color, float dash = 0.15f);
    void arrow(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color, float radius = 0.025f);
    void point(const glm::vec3& p, const glm::vec3& color, float radius = 0.07f);
    // A mesh of one's own under `model`, its vertex colours mixed with `tint` by `tintMix`
    // (alpha < 1: drawn blended after the opaque ones, without depth writes, as the gizmos do).
    void solid(const Mesh& mesh, const glm::mat4& model, const glm::vec3& tint, float tintMix = 1.0f,
               float alpha = 1.0f);
    void grid(int half, float step, const glm::vec3& color = glm::vec3(0.32f));
    void axes(const glm::vec3& origin, float length);
    // Draws it all with these matrices into the current viewport.
    void draw(const glm::mat4& view, const glm::mat4& proj);

private:
    struct Item {
        const Mesh* mesh;
        glm::mat4 model;
        glm::vec3 tint;
        float tintMix, alpha;
    };
    GLuint solidProgram_, lineProgram_;
    Mesh sphere_, cylinder_, cone_, lines_;
    ms::geometry::MeshData lineData_{{}, {}, ms::geometry::Primitive::Lines};
    bool uploaded_ = false;
    std::vector<Item> items_;
};

// Clears the framebuffer as a demo's frame does (colour and depth).
void clear();

// Draws 10 untimed frames then args.frames timed ones, each ended by glFinish, and prints
// "startup to first frame", "frame time median", "p95", "mean", "peak memory (RSS)".
int run(const char* name, const Args& args, const std::function<void()>& drawFrame);

}  // namespace bare
