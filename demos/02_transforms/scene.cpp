// mathsynth 1.2 — Transformations, the scene's pieces: the letter F, and the gizmos drawn
// around it (the object's axes, the arcs of the rotations, the probe's path, the normals).
#include <algorithm>
#include <cmath>

#include "geometry/mesh_data.hpp"
#include "math/course.hpp"
#include "math/homogeneous.hpp"
#include "transforms.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using math::Step;
using math::StepKind;

namespace ms::transforms {

namespace {
constexpr float kAxisLength = 2.4f;                  // i', j', k' drawn past the F's size
constexpr float kArcRadius = 1.3f;                   // the arcs that show α, β, γ
constexpr glm::vec3 kColorWrong{1.0f, 0.3f, 0.25f};  // M·n, the normal mapped the wrong way
}  // namespace

geometry::MeshData makeLetterF() {
    const glm::vec3 boxes[3][2] = {{{0.0f, 0.0f, 0.0f}, {0.4f, 2.0f, 0.4f}},   // stem
                                   {{0.4f, 1.6f, 0.0f}, {1.4f, 2.0f, 0.4f}},   // top bar
                                   {{0.4f, 0.8f, 0.0f}, {1.0f, 1.2f, 0.4f}}};  // middle bar
    geometry::MeshData letter;
    for (const auto& box : boxes) {
        geometry::MeshData cube = geometry::makeCube();  // side 1, centred, one colour per face
        // Placed with the chapter's own matrices: T(centre)·H(size).
        const glm::mat4 place = math::product(math::course().translation(0.5f * (box[0] + box[1])),
                                              math::course().homothety(box[1] - box[0]));
        for (auto& v : cube.vertices) v.position = glm::vec3(math::apply(place, glm::vec4(v.position, 1.0f)));
        letter.append(cube);
    }
    return letter;
}

void drawObjectAxes(gl::Gizmos& g, const glm::mat4& m) {
    const glm::vec3 origin(math::apply(m, {0, 0, 0, 1}));
    const char* names[3] = {"i'", "j'", "k'"};
    for (int a = 0; a < 3; ++a) {
        glm::vec4 e(0.0f);
        e[a] = 1.0f;
        const glm::vec3 dir(math::apply(m, e));  // a direction (w = 0): no translation
        if (glm::length(dir) < 1e-3f) continue;  // flattened axis
        g.axis(a, origin, origin + kAxisLength * glm::normalize(dir), names[a], 0.015f,
               (kAxisLength + 0.15f) / kAxisLength);
    }
}

// R_i turns j towards k, R_j turns k towards i, R_k turns i towards j (positive angles).
void drawRotationArcs(gl::Gizmos& g, const std::vector<Step>& steps) {
    const char* angleNames[3] = {"α", "β", "γ"};
    for (const Step& s : steps) {
        if (s.kind == StepKind::Translation || s.kind == StepKind::Scale) continue;
        const int axis = int(s.kind) - int(StepKind::RotationI);  // 0 i, 1 j, 2 k
        glm::vec4 from(0.0f);
        from[(axis + 1) % 3] = 1.0f;
        glm::vec3 prev = kArcRadius * glm::vec3(from), middle = prev;
        g.line({0, 0, 0}, prev, kColorArc * 0.7f);
        constexpr int kSegments = 32;
        for (int k = 1; k <= kSegments; ++k) {
            Step part = s;
            part.angleDeg = s.angleDeg * float(k) / float(kSegments);
            const glm::vec3 next = kArcRadius * glm::vec3(math::apply(math::stepMatrixInCourse(part), from));
            g.line(prev, next, kColorArc);
            prev = next;
            if (k == kSegments / 2) middle = next;
        }
        g.line({0, 0, 0}, prev, kColorArc * 0.7f);
        g.label(1.25f * middle, std::string(angleNames[axis]) + " = " + ui::num(s.angleDeg, 0) + "°", kColorArc);
    }
}

void drawProbePath(gl::Gizmos& g, const std::vector<glm::vec4>& trace) {
    for (size_t k = 0; k < trace.size(); ++k) {
        const glm::vec3 at(trace[k]);
        const bool last = k + 1 == trace.size();
        g.point(at, last ? kColorQ : kColorP, last ? 0.09f : 0.06f);
        if (k > 0) g.dashedLine(glm::vec3(trace[k - 1]), at, kColorP * 0.8f, 0.1f);
        if (k == 0) g.label(at + glm::vec3(0, 0.25f, 0), "p", kColorP);
    }
    g.label(glm::vec3(trace.back()) + glm::vec3(0, 0.3f, 0), "q = M·p", kColorQ);
}

NormalsReadout normalsReadout(const glm::mat4& m) {
    const glm::vec3 n{0.0f, 1.0f, 0.0f}, t{1.0f, 0.0f, 0.0f};
    const glm::vec3 tangent = glm::mat3(m) * t;
    auto angleDeg = [&](const glm::vec3& v) {
        const float l = glm::length(v) * glm::length(tangent);
        return l > 1e-6f ? glm::degrees(std::acos(std::clamp(glm::dot(v, tangent) / l, -1.0f, 1.0f))) : 0.0f;
    };
    NormalsReadout r;
    r.right = math::course().inverseTranspose(m) * n;  // the course's table: ./run exercise normal_matrix
    r.wrong = glm::mat3(m) * n;
    r.rightAngleDeg = angleDeg(r.right);
    r.wrongAngleDeg = angleDeg(r.wrong);
    return r;
}

void drawNormals(gl::Gizmos& g, const glm::mat4& m, const NormalsReadout& r) {
    // on the face's front edge (z = 0.4), so that a camera facing k sees the angles true
    const glm::vec3 centre(math::apply(m, {0.9f, 2.0f, 0.4f, 1.0f}));
    const glm::vec3 from(math::apply(m, {0.4f, 2.0f, 0.4f, 1.0f})), to(math::apply(m, {1.4f, 2.0f, 0.4f, 1.0f}));
    g.line(from, to, kColorP);  // the face's edge: a tangent, M·t
    if (glm::length(r.right) > 1e-6f) {
        g.arrow(centre, centre + glm::normalize(r.right), kColorQ);
        g.label(centre + 1.15f * glm::normalize(r.right), "M^-T·n", kColorQ);
    }
    if (glm::length(r.wrong) > 1e-6f) {
        g.arrow(centre, centre + glm::normalize(r.wrong), kColorWrong);
        g.label(centre + 1.15f * glm::normalize(r.wrong), "M·n", kColorWrong);
    }
}

}  // namespace ms::transforms
