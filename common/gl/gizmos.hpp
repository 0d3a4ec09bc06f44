// Immediate-mode helpers for the mathematics on screen: lines, arrows, points,
// spheres, quads, axes, grids and 3D text labels. Queue them while rendering,
// then flush() once per viewport; labels are drawn by the UI on top of the scene.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "geometry/mesh_data.hpp"
#include "gl/mesh.hpp"

namespace ms::gl {

class Program;
class ShaderLibrary;

struct ScreenLabel {
    glm::vec2 pos;  // framebuffer pixels, top-left origin
    glm::ivec4 clip;  // viewport it belongs to (x, y top-left, w, h)
    std::string text;
    glm::vec4 color;
    // Which label keeps its place when two would overlap: the higher (the axes' letters yield
    // to the points' labels); equal ones in the order queued.
    int priority = 0;
};

class Gizmos {
public:
    void init(gl::ShaderLibrary& shaders);

    void line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color);
    // Dashed line, for rays and construction lines.
    void dashedLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color, float dash = 0.15f);
    void arrow(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color, float radius = 0.025f);
    void point(const glm::vec3& p, const glm::vec3& color, float radius = 0.07f);
    void sphere(const glm::vec3& centre, float radius, const glm::vec4& color);
    // A square quad of side 2 in the xz plane under `model`; alpha < 1 is drawn
    // blended after opaque shapes.
    void quad(const glm::mat4& model, const glm::vec4& color);
    // World axes: i red, j green, k blue, labelled.
    void axes(const glm::vec3& origin, float length, const char* names[3] = nullptr);
    void grid(int half, float step, const glm::vec3& color = glm::vec3(0.32f));
    void label(const glm::vec3& pos, const std::string& text, const glm::vec3& color = glm::vec3(1.0f), int priority = 0);
    static constexpr int kAxisLabelPriority = -1;  // i, j, k make way for what the slide is about

    // Draws everything queued with these matrices into `viewport` (GL origin) and
    // projects the labels; clears the queue.
    void flush(const glm::mat4& view, const glm::mat4& proj, const glm::ivec4& viewport, glm::ivec2 framebuffer);
    std::vector<ScreenLabel>& screenLabels() { return labels_; }
    bool pending() const { return !solids_.empty() || !lines_.indices.empty() || !pendingLabels_.empty(); }

private:
    enum class Shape { Sphere, Cylinder, Cone, Quad };
    struct Solid {
        Shape shape;
        glm::mat4 model;
        glm::vec4 color;
    };
    struct PendingLabel {
        glm::vec3 pos;
        std::string text;
        glm::vec3 color;
        int priority;
    };
    const gl::Mesh& meshFor(Shape s) const;

    gl::Program* solidProgram_ = nullptr;
    gl::Program* lineProgram_ = nullptr;
    gl::Mesh sphere_, cylinder_, cone_, quad_, lineMesh_;
    std::vector<Solid> solids_;
    geometry::MeshData lines_{{}, {}, geometry::Primitive::Lines};
    std::vector<PendingLabel> pendingLabels_;
    std::vector<ScreenLabel> labels_;
};

}  // namespace ms::gl
