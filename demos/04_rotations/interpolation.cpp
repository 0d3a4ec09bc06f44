// mathsynth 2 — Rotations, the interpolation view: between two keys (Euler triples), Euler lerp
// (1 − t)·key0 + t·key1, slerp [sin((1 − t)Ω)·Q0 + sin(tΩ)·Q1] / sin Ω, nlerp and the element-wise
// matrix lerp, side by side with the nose's trail, and their angular speeds over t.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/language.hpp"
#include "rotations.hpp"
#include "ui/widgets.hpp"

using ms::i18n::format;
using ms::ui::num;

namespace ms::rotations {

namespace {
const char* kMethodName[] = {N_("all"), N_("Euler lerp"), N_("slerp"), N_("nlerp"), N_("matrix lerp")};

// The shortest path is the course's slerp (the table's, which ./run exercise slerp replaces);
// the long path, a variant the exercise does not ask for, stays the library's.
glm::quat slerpOf(const glm::quat& q0, const glm::quat& q1, float t, bool shortest) {
    return shortest ? course().slerp(q0, q1, t) : slerp(q0, q1, t, false).q;
}
}  // namespace

// The quaternion slerp or nlerp gives at t (the course's table for the shortest path).
glm::quat Rotations::interpolatedQuat(int method, float t) const {
    const EulerConvention c = convention();
    const glm::quat q0 = eulerToQuat(key0Rad(), c), q1 = eulerToQuat(key1Rad(), c);
    if (method == kSlerp) return slerpOf(q0, q1, t, shortest_);
    return shortest_ ? course().nlerp(q0, q1, t) : nlerp(q0, q1, t, false).q;
}

// The rotation each method gives at t, as a matrix (matrix lerp: not a rotation).
glm::mat3 Rotations::interpolated(int method, float t) const {
    const EulerConvention c = convention();
    switch (method) {
        case kEulerLerp: return eulerToMatrixInCourse(eulerLerp(key0Rad(), key1Rad(), t), c);
        case kSlerp:
        case kNlerp: return course().quatToMatrix(interpolatedQuat(method, t));
        default: return matrixLerp(eulerToMatrixInCourse(key0Rad(), c), eulerToMatrixInCourse(key1Rad(), c), t);
    }
}

// Where the nose, i, points at t: a quaternion turns it by Q·i·Q* (the table's quatRotate).
glm::vec3 Rotations::nose(int method, float t) const {
    if (method == kSlerp || method == kNlerp)
        return course().quatRotate(interpolatedQuat(method, t), glm::vec3(1, 0, 0));
    return interpolated(method, t) * glm::vec3(1, 0, 0);
}

std::vector<int> Rotations::shownMethods() const {
    if (method_ != kAll) return {method_};
    return {kEulerLerp, kSlerp, kNlerp, kMatrixLerp};
}

// The keys' quaternions, each method's nose trail and the angular speeds: what does not depend on t.
void Rotations::deriveInterpolation() {
    Derived& d = d_;
    const EulerConvention c = convention();
    d.q0 = eulerToQuat(key0Rad(), c);
    d.q1 = eulerToQuat(key1Rad(), c);
    for (int m = kEulerLerp; m <= kMatrixLerp; ++m) {  // the nose on a sphere, for t in [0, 1]
        std::vector<glm::vec3>& trail = d.trail[size_t(m)];
        trail.clear();
        for (int i = 0; i <= 64; ++i) trail.push_back(nose(m, float(i) / 64.0f));
    }
    // Angular speed over t: the angle between successive orientations.
    const int n = 64;
    d.speed.assign(3, {});
    d.speedTop = 1.0f;
    for (int k = 0; k < n; ++k) {
        const float ta = float(k) / n, tb = float(k + 1) / n;
        const int methods[] = {kEulerLerp, kSlerp, kNlerp};
        for (int i = 0; i < 3; ++i) {
            const float w = glm::degrees(angleBetweenRad(course().matrixToQuat(interpolated(methods[i], ta)),
                                                         course().matrixToQuat(interpolated(methods[i], tb)))) *
                            n;
            d.speed[size_t(i)].push_back(w);
            d.speedTop = std::fmax(d.speedTop, w);
        }
    }
}

// Each method at t, and what the panel shows of slerp, nlerp and the matrix lerp there.
void Rotations::deriveInterpolationAtT() {
    Derived& d = d_;
    const EulerConvention c = convention();
    for (int m = kEulerLerp; m <= kMatrixLerp; ++m) {
        d.atT[size_t(m)] = interpolated(m, t_);
        d.noseAtT[size_t(m)] = nose(m, t_);
        if (m != kMatrixLerp) d.readingAtT[size_t(m)] = readBack(d.atT[size_t(m)], c);
    }
    d.slerp = slerp(d.q0, d.q1, t_, shortest_);  // flipped, ambiguous
    d.slerp.q = slerpOf(d.q0, d.q1, t_, shortest_);
    d.dot = quatDot(d.q0, d.q1);
    d.omegaRad = std::acos(std::clamp(d.slerp.flipped ? -d.dot : d.dot, -1.0f, 1.0f));
    const glm::quat q1s = d.slerp.flipped ? glm::quat(-d.q1.w, -d.q1.x, -d.q1.y, -d.q1.z) : d.q1;
    const glm::quat chord((1 - t_) * d.q0.w + t_ * q1s.w, (1 - t_) * d.q0.x + t_ * q1s.x,
                          (1 - t_) * d.q0.y + t_ * q1s.y, (1 - t_) * d.q0.z + t_ * q1s.z);
    d.chordNorm = quatNorm(chord);
    d.matrixLerpDet = determinant3(d.atT[kMatrixLerp]);
    d.matrixLerpError = orthonormalityError(d.atT[kMatrixLerp]);
}

// The trail of the nose (a point of the body) on a sphere of radius 1.3.
void Rotations::trail(ms::gl::Gizmos& g, int method, const glm::vec3& centre, const glm::vec3& color) {
    const std::vector<glm::vec3>& nose = d_.trail[size_t(method)];
    for (size_t i = 1; i < nose.size(); ++i)
        g.line(toGl(centre + 1.3f * nose[i - 1]), toGl(centre + 1.3f * nose[i]), color);
}

void Rotations::renderInterpolation(ms::gl::Gizmos& g) {
    const Derived& d = d_;
    const std::vector<int> methods = shownMethods();
    for (size_t k = 0; k < methods.size(); ++k) {
        const int m = methods[k];
        // Four stations on a 2x2 grid (in the i-k plane, facing the default camera), or one in the middle.
        const glm::vec3 centre =
            methods.size() == 1 ? glm::vec3(0.0f) : glm::vec3(k % 2 ? 1.6f : -1.6f, 0.0f, k < 2 ? 1.55f : -1.55f);
        const glm::vec3 color = kMethodColor[size_t(m)];
        if (methods.size() == 1 && m != kSlerp)
            trail(g, kSlerp, centre, glm::vec3(0.45f));  // slerp's arc, for reference
        trail(g, m, centre, color);
        g.point(toGl(centre + 1.3f * d.trail[size_t(m)].front()), glm::vec3(0.85f), 0.05f);
        g.point(toGl(centre + 1.3f * d.trail[size_t(m)].back()), glm::vec3(0.85f), 0.05f);
        g.point(toGl(centre + 1.3f * d.noseAtT[size_t(m)]), color, 0.07f);
        drawBody(d.atT[size_t(m)], centre, 0.85f, color, 0.3f, 1.0f);
        g.label(toGl(centre + glm::vec3(-1.0f, 0.0f, 1.15f)), _(kMethodName[m]), color);
        sphereCircles(g, centre, 1.3f, color * 0.4f);
    }
}

void Rotations::describeInterpolation(ms::panel::Record& r) const {
    const Derived& d = d_;
    describeConvention(r);
    place(r, w_.key0_deg);
    place(r, w_.key1_deg);
    place(r, w_.t);
    place(r, w_.play);
    place(r, w_.method);
    place(r, w_.shortest_path);
    r.heading("interpolation_heading", _("Quaternion interpolation"));
    r.note("interpolation_slide", _("Beyond the slide, which gives quaternions « pour animer de manière fluide »: the "
                                    "interpolations themselves."));
    r.formula("q0_dot_q1",
              "Q0·Q1 = " + num(d.dot, 3) + (d.slerp.flipped ? _("  < 0: Q1 replaced by −Q1 (shortest path)") : ""));
    if (d.slerp.ambiguous)
        r.warning("slerp_ambiguous", _("Q1 = −Q0 the long way: a full turn about no particular axis"));
    r.formula("slerp", format(_("slerp = [sin((1 − t)Ω)·Q0 + sin(tΩ)·Q1] / sin Ω,  Ω = {1}°: the body turns 2Ω = {2}°"),
                              {num(glm::degrees(d.omegaRad), 1), num(2.0f * glm::degrees(d.omegaRad), 1)}));
    r.formula("nlerp", format(_("nlerp: ‖(1 − t)·Q0 + t·Q1‖ = {1} before normalising"), {num(d.chordNorm, 4)}));
    r.heading("matrix_lerp", _("Element-wise matrix lerp"));
    r.matrix("matrix_lerp_at_t", "(1 − t)·A + t·B", d.atT[kMatrixLerp], 0, 3,
             false);  // values.interpolation.methods.matrix_lerp
    r.formula("matrix_lerp_checks",
              "det = " + num(d.matrixLerpDet, 4) + "    ‖MᵀM − I‖ = " + num(d.matrixLerpError, 4));
    if (d.matrixLerpError > 1e-3f)
        r.warning("matrix_lerp_shears", _("not a rotation: the body shrinks and shears in between"));
    r.plot("speed", format(_("angular speed (°/unit t), max {1}: Euler lerp, slerp, nlerp"), {num(d.speedTop, 0)}),
           d.speed, {kMethodColor[kEulerLerp], kMethodColor[kSlerp], kMethodColor[kNlerp]}, 0.0f, d.speedTop * 1.1f,
           t_);
}

}  // namespace ms::rotations
