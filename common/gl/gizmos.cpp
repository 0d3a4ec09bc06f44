#include "gl/gizmos.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/colour.hpp"
#include "gl/program.hpp"

namespace ms::gl {

void Gizmos::init(gl::ShaderLibrary& shaders) {
    solidProgram_ = &shaders.load("common/gizmo.vert", "common/gizmo.frag");
    lineProgram_ = &shaders.load("common/line.vert", "common/line.frag");
    sphere_.upload(geometry::makeSphere(24, 12));
    cylinder_.upload(geometry::makeCylinder(16));
    cone_.upload(geometry::makeCone(16));
    quad_.upload(geometry::makePlane(glm::vec3(1.0f)));
}

glm::vec3 Gizmos::ink(const glm::vec3& c) const {
    return theme_->adaptInk ? colour::withContrast(c, theme_->sceneBg, 3.0) : c;
}

void Gizmos::line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color) { themedLine(a, b, ink(color)); }

void Gizmos::themedLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color) {
    const auto base = std::uint32_t(lines_.vertices.size());
    lines_.vertices.push_back({a, {}, color, {}});
    lines_.vertices.push_back({b, {}, color, {}});
    lines_.indices.insert(lines_.indices.end(), {base, base + 1});
}

void Gizmos::dashedLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color, float dash) {
    const float len = glm::length(b - a);
    if (!(len > 0.0f) || !std::isfinite(len)) return;
    const int n = std::min(400, int(len / dash));
    if (n < 2) return line(a, b, color);
    for (int i = 0; i < n; i += 2)
        line(a + (b - a) * (float(i) / n), a + (b - a) * (float(std::min(i + 1, n)) / n), color);
}

namespace {
// A matrix taking the unit +y segment [0, 1] onto [from, to] with radius r.
glm::mat4 alongY(const glm::vec3& from, const glm::vec3& to, float r) {
    const glm::vec3 d = to - from;
    const float len = glm::length(d);
    const glm::vec3 y = d / len;
    const glm::vec3 helper = std::fabs(y.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 x = glm::normalize(glm::cross(helper, y));
    const glm::vec3 z = glm::cross(x, y);
    return glm::mat4(glm::vec4(x * r, 0), glm::vec4(d, 0), glm::vec4(z * r, 0), glm::vec4(from, 1));
}
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

void Gizmos::arrow(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color, float radius) {
    const float len = glm::length(to - from);
    if (!finite(from) || !finite(to) || !(len > 1e-5f)) return;  // nothing sensible to draw
    const float head = std::min(len * 0.35f, radius * 6.0f);
    const glm::vec3 dir = (to - from) / len;
    const glm::vec3 neck = to - dir * head;
    solids_.push_back({Shape::Cylinder, alongY(from, neck, radius), glm::vec4(ink(color), 1)});
    solids_.push_back({Shape::Cone, alongY(neck, to, radius * 2.6f), glm::vec4(ink(color), 1)});
}

void Gizmos::point(const glm::vec3& p, const glm::vec3& color, float radius) { sphere(p, radius, glm::vec4(color, 1)); }

void Gizmos::sphere(const glm::vec3& c, float radius, const glm::vec4& color) {
    if (!finite(c) || !(radius > 0.0f)) return;
    solids_.push_back({Shape::Sphere, glm::scale(glm::translate(glm::mat4(1), c), glm::vec3(radius)), ink(color)});
}

void Gizmos::quad(const glm::mat4& model, const glm::vec4& color) {
    solids_.push_back({Shape::Quad, model, ink(color)});
}

void Gizmos::axes(const glm::vec3& o, float length, const char* names[3]) {
    static const char* kDefault[3] = {"i", "j", "k"};
    if (!names) names = kDefault;
    for (int a = 0; a < 3; ++a) {
        glm::vec3 d(0);
        d[a] = length;
        axis(a, o, o + d, names[a], 0.02f * length);
    }
}

void Gizmos::axis(int a, const glm::vec3& from, const glm::vec3& to, const char* name, float radius, float labelAt) {
    arrow(from, to, axisColour(a), radius);
    label(from + (to - from) * labelAt, name, axisColour(a), kAxisLetterSize, kAxisLabelPriority);
}

void Gizmos::grid(int half, float step, float shade) {
    // The theme's grey, as it is: a grid stays in the background.
    const float e = float(half) * step;
    for (int i = -half; i <= half; ++i) {
        const float t = float(i) * step;
        const glm::vec3 c = (i == 0 ? theme_->gridCentre : theme_->grid) * shade;
        themedLine({t, 0, -e}, {t, 0, e}, c);
        themedLine({-e, 0, t}, {e, 0, t}, c);
    }
}

void Gizmos::label(const glm::vec3& pos, const std::string& text, const glm::vec3& color, float size, int priority) {
    if (finite(pos)) pendingLabels_.push_back({pos, text, color, size, priority});
}

const gl::Mesh& Gizmos::meshFor(Shape s) const {
    switch (s) {
        case Shape::Sphere: return sphere_;
        case Shape::Cylinder: return cylinder_;
        case Shape::Cone: return cone_;
        case Shape::Quad: return quad_;
    }
    return quad_;
}

void Gizmos::flush(const glm::mat4& view, const glm::mat4& proj, const glm::ivec4& vp, glm::ivec2 fb) {
    glViewport(vp.x, vp.y, vp.z, vp.w);
    glEnable(GL_DEPTH_TEST);
    const glm::mat4 viewProj = proj * view;
    if (!lines_.indices.empty()) {
        lineMesh_.upload(lines_, true);
        lineProgram_->use();
        lineProgram_->set("viewProj", viewProj);
        lineMesh_.draw();
    }
    // Opaque first, then blended shapes without depth writes.
    std::stable_partition(solids_.begin(), solids_.end(), [](const Solid& s) { return s.color.a >= 1.0f; });
    solidProgram_->use();
    solidProgram_->set("view", view);
    solidProgram_->set("proj", proj);
    bool blending = false;
    for (const auto& s : solids_) {
        if (s.color.a < 1.0f && !blending) {
            blending = true;
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            glDisable(GL_CULL_FACE);
        }
        solidProgram_->set("model", s.model);
        solidProgram_->set("color", s.color);
        meshFor(s.shape).draw();
    }
    if (blending) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    for (const auto& l : pendingLabels_) {
        const glm::vec4 clip = viewProj * glm::vec4(l.pos, 1.0f);
        if (clip.w <= 1e-4f) continue;  // behind the eye: not drawn
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        if (std::fabs(ndc.x) > 1.2f || std::fabs(ndc.y) > 1.2f || ndc.z > 1.0f) continue;
        const glm::vec2 px(vp.x + (ndc.x * 0.5f + 0.5f) * vp.z, fb.y - (vp.y + (ndc.y * 0.5f + 0.5f) * vp.w));
        labels_.push_back(
            {px, {vp.x, fb.y - vp.y - vp.w, vp.z, vp.w}, l.text, glm::vec4(l.color, 1), l.size, l.priority});
    }
    solids_.clear();
    lines_.vertices.clear();
    lines_.indices.clear();
    pendingLabels_.clear();
}

}  // namespace ms::gl
