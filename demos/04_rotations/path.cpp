// mathsynth 2 — Rotations, the path view: a smooth turn R(t) = R(u, t·turn)·R0, and each
// representation read back from R(t) along it: Euler angles jump at the lock, the axis flips at
// θ = π, the quaternion is smooth once Q or −Q is chosen continuously, the matrix is smooth.
#include <string>
#include <vector>

#include "core/language.hpp"
#include "rotations.hpp"
#include "ui/widgets.hpp"

using ms::i18n::format;
using ms::ui::num;

namespace ms::rotations {

glm::mat3 Rotations::pathRotation(float t) const {
    return axisAngleToMatrix({pathAxis_, t * pathTurnRad()}) * eulerToMatrixInCourse(key0Rad(), convention());
}

// The turn's axis, the nose's trail, and each representation read back along R(t): what does not depend on t.
void Rotations::derivePath() {
    Derived& d = d_;
    const EulerConvention c = convention();
    d.pathAxis = glm::length(pathAxis_) > 0.0f ? glm::normalize(pathAxis_) : glm::vec3(0, 0, 1);
    d.pathTrail.clear();
    for (int i = 0; i <= 96; ++i) d.pathTrail.push_back(1.8f * (pathRotation(float(i) / 96.0f) * glm::vec3(1, 0, 0)));
    const int n = 64;
    d.pathEuler.assign(3, {});
    d.pathAxisAngle.assign(4, {});
    d.pathQuat.assign(4, {});
    d.pathQuatSmooth.assign(4, {});
    d.pathMatrix.assign(9, {});
    glm::quat prev(1.0f, 0.0f, 0.0f, 0.0f);
    for (int k = 0; k <= n; ++k) {
        const glm::mat3 r = pathRotation(float(k) / n);
        const EulerResult e = matrixToEuler(r, c);
        for (int i = 0; i < 3; ++i) d.pathEuler[size_t(i)].push_back(glm::degrees(e.anglesRad[i]));
        const AxisAngleResult aa = matrixToAxisAngle(r);
        d.pathAxisAngle[0].push_back(glm::degrees(aa.axisAngle.angleRad) / 180.0f);
        for (int i = 0; i < 3; ++i) d.pathAxisAngle[size_t(i + 1)].push_back(aa.axisAngle.axis[i]);
        glm::quat q = course().matrixToQuat(r);
        const glm::vec4 qv(q.w, q.x, q.y, q.z);
        for (int i = 0; i < 4; ++i) d.pathQuat[size_t(i)].push_back(qv[i]);
        if (k > 0 && quatDot(q, prev) < 0.0f)
            q = glm::quat(-q.w, -q.x, -q.y, -q.z);  // keep Q or −Q, whichever is closer
        prev = q;
        const glm::vec4 qs(q.w, q.x, q.y, q.z);
        for (int i = 0; i < 4; ++i) d.pathQuatSmooth[size_t(i)].push_back(qs[i]);
        for (int i = 0; i < 9; ++i) d.pathMatrix[size_t(i)].push_back(at(r, i / 3, i % 3));
    }
}

// R(t), read back, and its gimbal.
void Rotations::derivePathAtT() {
    d_.pathAtT = readBack(pathRotation(t_), convention());
    d_.pathGimbal = gimbalOf(d_.pathAtT.euler.anglesRad, convention());
}

void Rotations::renderPath(ms::gl::Gizmos& g) {
    const Derived& d = d_;
    drawCourseAxes(2.6f);
    const glm::vec3 u = d.pathAxis;
    g.arrow(toGl(-u * 2.4f), toGl(u * 2.4f), kLockColor, 0.02f);
    g.label(toGl(u * 2.6f), _("path axis"), kLockColor);
    for (size_t i = 1; i < d.pathTrail.size(); ++i) {
        const glm::vec3 color = float(i) / 96.0f <= t_ ? kMethodColor[kSlerp] : glm::vec3(0.55f);
        g.line(toGl(d.pathTrail[i - 1]), toGl(d.pathTrail[i]), color);
    }
    drawBody(d.pathAtT.matrix, glm::vec3(0.0f), kBodyScale, glm::vec3(1.0f), 0.0f, 1.0f);
    if (showGimbal_) drawGimbal(d.pathGimbal, 1.0f, true);
    const AxisAngleResult& aa = d.pathAtT.axisAngle;
    if (showAxis_ && !aa.axisUndefined) {  // the axis read back from R(t): it flips when θ crosses π
        g.arrow(glm::vec3(0.0f), toGl(aa.axisAngle.axis * 2.9f), kAxisColor, 0.02f);
        g.label(toGl(aa.axisAngle.axis * 3.15f), "u(t), θ = " + ms::ui::degrees(aa.axisAngle.angleRad), kAxisColor);
    }
}

void Rotations::describePath(ms::panel::Record& r) const {
    const Derived& d = d_;
    const auto abc = letters();
    place(r, w_.t);
    place(r, w_.play);
    r.formula("path_turn", format(_("R(t) = R(u, t·{1}°)·R0: a smooth turn. Each representation read back from R(t):"),
                                  {num(pathTurnDeg_, 0)}));
    const std::vector<glm::vec3> wxyz = {glm::vec3(0.9f), glm::vec3(0.9f, 0.3f, 0.3f), glm::vec3(0.3f, 0.8f, 0.35f),
                                         glm::vec3(0.35f, 0.5f, 1.0f)};
    r.plot("path_euler",
           format(_("Euler angles ({1}), −180°..180°: jumps"), {angleSymbols(convention().sequence, ", ")}),
           d.pathEuler, {kAngleColor[0], kAngleColor[1], kAngleColor[2]}, -180.0f, 180.0f, t_);
    r.plot("path_axis_angle", _("axis-angle: θ/180° (white), u_x, u_y, u_z: flips at θ = π"), d.pathAxisAngle,
           {glm::vec3(0.9f), wxyz[1], wxyz[2], wxyz[3]}, -1.05f, 1.05f, t_);
    r.plot("path_quaternion", _("quaternion read with w ≥ 0 (w, x, y, z): jumps"), d.pathQuat, wxyz, -1.05f, 1.05f, t_);
    r.plot("path_quaternion_smooth", _("quaternion, Q or −Q chosen continuously: smooth"), d.pathQuatSmooth, wxyz,
           -1.05f, 1.05f, t_);
    r.plot("path_matrix", _("matrix entries r11 ... r33: smooth along a path"), d.pathMatrix,
           {glm::vec3(0.8f, 0.8f, 0.5f)}, -1.05f, 1.05f, t_);
    if (d.pathAtT.euler.gimbalLock)
        r.warning("path_lock", format(_("at the lock now: {1} and {2} are not separable"), {abc[0], abc[2]}));
    r.heading("path_heading", _("The path"));
    describeConvention(r);
    place(r, w_.key0_deg);
    place(r, w_.path_axis);
    place(r, w_.path_turn_deg);
    place(r, w_.show_gimbal);
    place(r, w_.show_axis, true);
}

}  // namespace ms::rotations
