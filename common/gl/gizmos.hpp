// Immediate-mode helpers for the mathematics on screen: lines, arrows, points,
// spheres, quads, axes, grids and 3D text labels. Queue them while rendering,
// then flush() once per viewport; labels are drawn by the UI on top of the scene.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/theme.hpp"
#include "geometry/mesh_data.hpp"
#include "gl/mesh.hpp"
#include "gl/overlay.hpp"

namespace ms::gl {

class Program;
class ShaderLibrary;

struct ScreenLabel {
    glm::vec2 pos;  // framebuffer pixels, top-left origin
    glm::ivec4 clip;  // viewport it belongs to (x, y top-left, w, h)
    std::string text;
    glm::vec4 color;
    float size = 1.0f;  // times the panel font's size (the axes' i, j, k: kAxisLetterSize)
    // Which label keeps its place when two would overlap: the higher (the axes' letters yield
    // to the points' labels); equal ones in the order queued.
    int priority = 0;
};

class Gizmos {
public:
    void init(gl::ShaderLibrary& shaders);
    // The theme's scene colours: the axes' palette, the grid, and (light and high-contrast
    // themes) every colour queued moved to 3:1 against the background (Theme::adaptInk).
    void setTheme(const theme::Theme& t) { theme_ = &t; }
    const theme::Theme& theme() const { return *theme_; }
    // The i, j, k palette (0, 1, 2) of the theme: every drawing of an axis uses it.
    const glm::vec3& axisColour(int axis) const { return theme_->axis[axis]; }
    static constexpr float kAxisLetterSize = 1.75f;
    // A demo's colour, chosen on the dark background, kept visible on the theme's (adaptInk).
    glm::vec3 ink(const glm::vec3& c) const;

    void line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color);
    // Dashed line, for rays and construction lines.
    void dashedLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color, float dash = 0.15f);
    void arrow(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color, float radius = 0.025f);
    void point(const glm::vec3& p, const glm::vec3& color, float radius = 0.07f);
    void sphere(const glm::vec3& centre, float radius, const glm::vec4& color);
    // A square quad of side 2 in the xz plane under `model`; alpha < 1 is drawn
    // blended after opaque shapes.
    void quad(const glm::mat4& model, const glm::vec4& color);
    // World axes in the theme's palette, each with its letter drawn large beside it.
    void axes(const glm::vec3& origin, float length, const char* names[3] = nullptr);
    // One axis (0 i, 1 j, 2 k) from `from` to `to`, its name large past the tip.
    void axis(int a, const glm::vec3& from, const glm::vec3& to, const char* name, float radius, float labelAt = 1.12f);
    // The theme's grid colour, times `shade` (homogeneous's fainter projective grid: 0.6875).
    void grid(int half, float step, float shade = 1.0f);
    void label(const glm::vec3& pos, const std::string& text, const glm::vec3& color = glm::vec3(1.0f),
               float size = 1.0f, int priority = 0);
    static constexpr int kAxisLabelPriority = -1;  // i, j, k make way for what the slide is about

    // Draws everything queued with these matrices into `viewport` (GL origin) and
    // projects the labels; clears the queue.
    void flush(const glm::mat4& view, const glm::mat4& proj, const glm::ivec4& viewport, glm::ivec2 framebuffer);
    std::vector<ScreenLabel>& screenLabels() { return labels_; }
    // The frame's text and lines over the scene in framebuffer pixels (gl/overlay.hpp): a demo
    // fills it in render(); the UI draws it under the screen labels and empties it.
    Overlay& overlay() { return overlay_; }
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
        float size;
        int priority;
    };
    const gl::Mesh& meshFor(Shape s) const;
    void themedLine(const glm::vec3& a, const glm::vec3& b,
                    const glm::vec3& color);  // a colour of the theme's: as it is
    glm::vec4 ink(const glm::vec4& c) const { return glm::vec4(ink(glm::vec3(c)), c.a); }

    const theme::Theme* theme_ = &theme::get(theme::Id::Dark);

    gl::Program* solidProgram_ = nullptr;
    gl::Program* lineProgram_ = nullptr;
    gl::Mesh sphere_, cylinder_, cone_, quad_, lineMesh_;
    std::vector<Solid> solids_;
    geometry::MeshData lines_{{}, {}, geometry::Primitive::Lines};
    std::vector<PendingLabel> pendingLabels_;
    std::vector<ScreenLabel> labels_;
    Overlay overlay_;
};

}  // namespace ms::gl
