// mathsynth 2 — Rotations, the orientation view: the aircraft R, the gimbal of the Euler
// convention (ring n turns about u_n), the axis u; and the panel with the four representations
// (Euler / Cardan, axis-angle, quaternion, matrix), each editable, and ω = J·θ' at the lock.
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "core/language.hpp"
#include "gl/state.hpp"
#include "rotations.hpp"
#include "ui/widgets.hpp"

using ms::i18n::format;
using ms::ui::num;

namespace ms::rotations {

// Symbols of the three angles, per sequence, in the order they are applied: the slide's letters
// of "Les rotations" (chapter 1.2), α about i, β about j, γ about k. Z-Y-X (yaw, pitch, roll):
// R_k(γ)·R_j(β)·R_i(α); X-Y-Z: R_i(α)·R_j(β)·R_k(γ); Z-X-Z turns about k twice: γ, then γ′.
const char* angleSymbol(EulerSequence s, int n) {
    static const char* zyx[] = {"γ", "β", "α"};
    static const char* xyz[] = {"α", "β", "γ"};
    static const char* zxz[] = {"γ", "α", "γ′"};
    return s == EulerSequence::ZYX ? zyx[n] : s == EulerSequence::XYZ ? xyz[n] : zxz[n];
}
std::string angleSymbols(EulerSequence s, const char* separator) {
    return std::string(angleSymbol(s, 0)) + separator + angleSymbol(s, 1) + separator + angleSymbol(s, 2);
}
namespace {
// "w + x·i − y·j + z·k", as the slide writes Q (its "x.i" with a product dot, since the French
// decimal comma would make "0,038.i" hard to read), signs as minus signs.
std::string quatText(const glm::quat& q) {
    auto term = [](float v, const char* unit) {
        return std::string(v < 0.0f ? " − " : " + ") + num(std::fabs(v), 3) + unit;
    };
    return (q.w < 0.0f ? "−" : "") + num(std::fabs(q.w), 3) + term(q.x, "·i") + term(q.y, "·j") + term(q.z, "·k");
}

}  // namespace

void Rotations::drawBody(const glm::mat3& r, const glm::vec3& centre, float scale, const glm::vec3& tint, float tintMix,
                         float opacity) {
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), toGl(centre)) * kCourseToGl * glm::mat4(r) *
                            glm::scale(glm::mat4(1.0f), glm::vec3(scale));
    body_->set("model", model);
    body_->set("cofactor", ms::math::cofactor(glm::mat3(model)));
    body_->set("tint", tint);
    body_->set("tintMix", tintMix);
    body_->set("opacity", opacity);
    const ms::gl::Blend blend(opacity < 1.0f, ms::gl::Blend::Mode::Alpha, false);
    aircraft_.draw();
}

// A triple's ring axes u1 u2 u3 (what each angle turns about now) and whether u1 ∥ u3.
Gimbal gimbalOf(const glm::vec3& anglesRad, EulerConvention c) {
    return {anglesRad, gimbalAxes(anglesRad, c), course().atGimbalLock(anglesRad, c)};
}

// The gimbal of the convention: ring n turns about u_n and carries ring n + 1's pivots.
// Extrinsic X-Y-Z is intrinsic Z-Y-X with the angles reversed: the outer ring is then the third angle's.
void Rotations::drawGimbal(const Gimbal& gimbal, float opacity, bool labels) {
    auto& g = gizmos();
    const EulerConvention c = convention();
    const bool ex = c.frame == EulerFrame::Extrinsic;
    const EulerSequence seq = ex ? reversedSequence(c.sequence) : c.sequence;
    const auto axes = eulerAxes(seq);
    const glm::vec3& anglesRad = gimbal.anglesRad;
    const glm::vec3 angles = ex ? glm::vec3(anglesRad.z, anglesRad.y, anglesRad.x) : anglesRad;
    const auto& u = gimbal.u;
    const bool lock = gimbal.lock;
    glm::mat3 frame(1.0f);
    for (int n = 0; n < 3; ++n) {
        frame = frame * elementaryRotation(axes[n], angles[n]);
        const int angleIndex = ex ? 2 - n : n;
        // The ring's plane holds its pivot axis and the next ring's pivots.
        const Axis next = n < 2 ? axes[n + 1] : Axis(3 - int(axes[1]) - int(axes[2]));
        const glm::vec3 p = axisVector(axes[n]), q = axisVector(next);
        const glm::mat3 basis(p, glm::cross(q, p), q);  // torus plane xz -> span(p, q), right-handed
        const float radius = 2.3f - 0.3f * float(n);
        const glm::mat4 model = kCourseToGl * glm::mat4(frame * basis) * glm::scale(glm::mat4(1.0f), glm::vec3(radius));
        body_->set("model", model);
        body_->set("cofactor", ms::math::cofactor(glm::mat3(model)));
        body_->set("tint", kAngleColor[size_t(angleIndex)]);
        body_->set("tintMix", 1.0f);
        body_->set("opacity", opacity);
        {
            const ms::gl::Blend blend(opacity < 1.0f, ms::gl::Blend::Mode::Alpha, false);
            ring_.draw();
        }
        if (!labels) continue;
        const glm::vec3 axis = u[size_t(angleIndex)];
        const bool aligned = lock && angleIndex != 1;
        const glm::vec3 color = aligned ? kLockColor : kAngleColor[size_t(angleIndex)];
        if (aligned)
            g.arrow(toGl(-axis * (radius + 0.5f)), toGl(axis * (radius + 0.5f)), color, 0.02f);
        else
            g.line(toGl(-axis * (radius + 0.3f)), toGl(axis * (radius + 0.3f)), color);
        g.label(toGl(axis * (radius + 0.45f + 0.25f * float(angleIndex == 2))),
                std::string("u") + char('1' + angleIndex) + " " + angleSymbol(c.sequence, angleIndex), color);
    }
    if (labels && lock)
        g.label(toGl(glm::vec3(0.0f, 0.0f, -2.9f)), _("u1 ∥ u3: one degree of freedom lost"), kLockColor);
}

// A sphere drawn as three great circles (lines are one draw call; a blended sphere costs
// llvmpipe several milliseconds of fill).
void Rotations::sphereCircles(ms::gl::Gizmos& g, const glm::vec3& centre, float radius, const glm::vec3& color) {
    for (int plane = 0; plane < 3; ++plane) {
        const glm::vec3 a = axisVector(Axis(plane)), b = axisVector(Axis((plane + 1) % 3));
        for (int i = 0; i < 64; ++i) {
            const float s0 = 6.2831853f * float(i) / 64.0f, s1 = 6.2831853f * float(i + 1) / 64.0f;
            g.line(toGl(centre + radius * (std::cos(s0) * a + std::sin(s0) * b)),
                   toGl(centre + radius * (std::cos(s1) * a + std::sin(s1) * b)), color);
        }
    }
}

void Rotations::drawCourseAxes(float length) {
    auto& g = gizmos();
    const char* names[] = {"i", "j", "k"};
    for (int a = 0; a < 3; ++a) {
        const glm::vec3 e = axisVector(Axis(a));
        g.axis(a, glm::vec3(0.0f), toGl(e * length), names[a], 0.015f, (length + 0.2f) / length);
    }
}

void Rotations::renderOrientation(ms::gl::Gizmos& g) {
    const Derived& d = d_;
    drawCourseAxes(3.0f);
    drawBody(d.r, glm::vec3(0.0f), kBodyScale, glm::vec3(1.0f), 0.0f, 1.0f);
    if (showGimbal_) drawGimbal(d.gimbal, 1.0f, true);
    if (showAxis_ && !d.axisAngle.axisUndefined) {
        const glm::vec3 u = d.axisAngle.axisAngle.axis;
        g.dashedLine(toGl(-u * 2.9f), glm::vec3(0.0f), kAxisColor);
        g.arrow(glm::vec3(0.0f), toGl(u * 2.9f), kAxisColor, 0.02f);
        g.point(toGl(u * 2.9f), kAxisColor, 0.07f);
        g.label(toGl(u * 3.15f), "u, θ = " + ms::ui::degrees(d.axisAngle.axisAngle.angleRad), kAxisColor);
        sphereCircles(g, glm::vec3(0.0f), 2.9f, kAxisColor * 0.45f);
    }
    if (showAlternative_ && !d.euler.gimbalLock) drawGimbal(d.alternative, 0.35f, false);
    if (manoeuvre_) {
        drawBody(d.ghostFirst, glm::vec3(0.0f), kBodyScale, kAngleColor[0], 0.8f, 0.45f);
        drawBody(d.ghostThird, glm::vec3(0.0f), kBodyScale, kAngleColor[2], 0.8f, 0.45f);
        if (d.euler.gimbalLock && quatGhost_) {
            drawBody(d.ghostQuat, glm::vec3(0.0f), kBodyScale, kAxisColor, 0.8f, 0.45f);
            g.arrow(glm::vec3(0.0f), toGl(d.lostAxis * 2.6f), kAxisColor, 0.02f);
            g.label(toGl(d.lostAxis * 2.85f), "n = u1 × u2", kAxisColor);
        }
    }
}

// The gimbal, the ghosts and the panel's checks of the orientation paramsChanged() just derived.
void Rotations::deriveOrientation() {
    Derived& d = d_;
    const EulerConvention c = convention();
    d.gimbal = gimbalOf(d.euler.anglesRad, c);
    d.alternative = gimbalOf(d.euler.alternativeRad, c);
    d.jacobian = eulerRateJacobian(d.euler.anglesRad, c);
    d.sv = singularValues(d.jacobian);
    d.jacobianDet = determinant3(d.jacobian);
    const auto& u = d.gimbal.u;
    d.lostAxis = glm::normalize(glm::cross(u[0], u[1]));
    d.thirdSign = glm::dot(u[0], u[2]) < 0.0f ? -1.0f : 1.0f;  // u1·u3 = ±1 at the lock
    const float delta = manoeuvreRad();
    d.ghostFirst = eulerToMatrixInCourse(d.euler.anglesRad + glm::vec3(delta, 0, 0), c);
    d.ghostThird = eulerToMatrixInCourse(d.euler.anglesRad + glm::vec3(0, 0, d.thirdSign * delta), c);
    const glm::quat turned = course().quatMultiply(course().axisAngleToQuat({d.lostAxis, delta}), d.q);
    d.ghostQuat = course().quatToMatrix(turned);
    const EulerResult e = quatToEuler(turned, c);
    d.ghostQuatEulerStepRad =
        glm::vec3(wrapAngleRad(e.anglesRad.x - d.euler.anglesRad.x), e.anglesRad.y - d.euler.anglesRad.y,
                  wrapAngleRad(e.anglesRad.z - d.euler.anglesRad.z));
    d.minusQ = glm::quat(-d.q.w, -d.q.x, -d.q.y, -d.q.z);
    d.minusQDiff = 0.0f;
    const glm::mat3 rq = course().quatToMatrix(d.q), rmq = course().quatToMatrix(d.minusQ);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) d.minusQDiff = std::fmax(d.minusQDiff, std::fabs(rq[i][j] - rmq[i][j]));
    d.orthonormalityError = orthonormalityError(d.r);
    d.det = determinant3(d.r);
    // Linearity (the synthesis table): a = (1, 0, 0), b = (0, 1, 1).
    const glm::vec3 va(1, 0, 0), vb(0, 1, 1);
    d.rotatedSum = d.r * (va + vb);
    d.sumOfRotated = d.r * va + d.r * vb;
    // Composing is not adding: R(i, 90°)·R(j, 90°) against θ1·u1 + θ2·u2.
    const AxisAngle turn1{{1, 0, 0}, glm::half_pi<float>()}, turn2{{0, 1, 0}, glm::half_pi<float>()};
    d.composed = matrixToAxisAngle(axisAngleToMatrix(turn1) * axisAngleToMatrix(turn2));
    const glm::vec3 sum = turn1.axis * turn1.angleRad + turn2.axis * turn2.angleRad;
    d.addedAxis = glm::normalize(sum);
    d.addedAngleRad = glm::length(sum);
    d.rotationVector = d.axisAngle.axisAngle.axis * d.axisAngle.axisAngle.angleRad;  // θ·u (compactness)
}

void Rotations::describeGimbal(ms::panel::Record& r) const {
    const Derived& d = d_;
    const auto abc = letters();
    r.heading("gimbal", format(_("Gimbal: ω = J·({1}', {2}', {3}'), J = [u1 u2 u3]"), {abc[0], abc[1], abc[2]}));
    r.note(
        "gimbal_slide",
        _("Beyond the slide, which names « ambigüité de certaines configurations » and « rupture de la continuité »: "
          "the lock measured by J."));
    place(r, w_.show_gimbal);
    place(r, w_.show_axis, true);
    place(r, w_.manoeuvre, true);
    if (manoeuvre_) place(r, w_.manoeuvre_deg);
    if (manoeuvre_) r.matrix("J", "J", d.jacobian, 0, 3, false);  // values.jacobian.J
    r.formula("sigma", format(_("σ(J) = {1}   rank {2}   det J = {3}"),
                              {ms::ui::list({num(d.sv.sigma.x, 3), num(d.sv.sigma.y, 3), num(d.sv.sigma.z, 4)}),
                               std::to_string(d.sv.rank), num(d.jacobianDet, 4)}));
    if (d.sv.rank < 3) {
        r.warning(
            "rank_2",
            format(_("Rank 2: moving {1} or {2} makes the same motion (red and blue ghosts coincide); no angle rate "
                     "turns about n = u1 × u2."),
                   {abc[0], abc[2]}));
        place(r, w_.quat_ghost);
        if (quatGhost_)
            r.formula("quat_ghost_jump",
                      format(_("Q' = (cos δ/2 + sin δ/2·n)·Q turns by δ about n: no lock for the quaternion. Its Euler "
                               "angles change by {1}: a jump, not a small step."),
                             {ms::ui::degrees(d.ghostQuatEulerStepRad)}));
    } else if (manoeuvre_) {
        r.note("ghosts",
               format(_("Ghosts: {1} + δ (red) and {2} ± δ (blue): two different motions away from the lock."),
                      {abc[0], abc[2]}));
    }
}

void Rotations::describeOrientation(ms::panel::Record& r) const {
    const EulerConvention c = convention();
    const Derived& d = d_;
    place(r, w_.edit);
    if (manoeuvre_) describeGimbal(r);
    // Euler / Cardan
    r.heading("euler", edit_ == kEuler ? _("Euler / Cardan angles  ← edited") : _("Euler / Cardan angles"));
    describeConvention(r);
    place(r, w_.euler_deg);
    const auto abc = letters();
    if (d.euler.gimbalLock)
        r.warning(
            "gimbal_lock",
            format(
                _("Gimbal lock: {1}, u1 ∥ u3. Only {2} + {3} or {2} − {3} is fixed: infinitely many triplets."),
                {format(isProperEuler(c.sequence) ? _("{1} = 0° or 180°") : "{1} = ±90°", {abc[1]}), abc[0], abc[2]}));
    else {
        r.formula("euler_alternative",
                  format(_("second triplet, same matrix: {1}"), {ms::ui::degrees(d.euler.alternativeRad)}));
        place(r, w_.show_alternative);
    }
    // Axis-angle
    r.heading("axis_angle", edit_ == kAxisAngle ? _("Axis-angle  ← edited") : _("Axis-angle"));
    r.formula("rodrigues", _("R = I + sin θ·[u]× + (1 − cos θ)·[u]×²"));
    r.note("axis_angle_slide",
           _("The slide: « un axe de rotation instantané et un angle »; it names no letter, θ is the suite's."));
    place(r, w_.axis);
    place(r, w_.angle_deg);
    const glm::vec3 u = d.axisAngle.axisAngle.axis;
    if (d.axisAngle.axisUndefined)
        r.warning("axis_undefined", _("θ = 0 (mod 360°): the identity, every axis fits"));
    else if (d.axisAngle.halfTurn)
        r.warning("half_turn", _("θ = 180°: (u, 180°) and (−u, 180°) are the same rotation"));
    else
        r.note("minus_axis", format(_("the same rotation: (−u, −θ) = {1}"),
                                    {ms::ui::list({ms::ui::list({num(-u.x), num(-u.y), num(-u.z)}),
                                                   ms::ui::degrees(-d.axisAngle.axisAngle.angleRad)})}));
    // Quaternion
    r.heading("quaternion", edit_ == kQuaternion ? _("Quaternion  ← edited") : _("Quaternion"));
    place(r, w_.quat);
    r.formula("Q", "Q = w + x·i + y·j + z·k = " + quatText(d.q));
    r.formula("minus_Q", "−Q = " + quatText(d.minusQ) + ",  max |R(Q) − R(−Q)| = " + num(d.minusQDiff, 6));
    if (edit_ == kQuaternion && std::fabs(d.quatParamNorm - 1.0f) > 1e-3f)
        r.warning("quat_norm", format(_("‖Q‖ = {1}: divided by its norm before use"), {num(d.quatParamNorm, 3)}));
    // Matrix
    r.heading("matrix", edit_ == kMatrix ? _("Rotation matrix  ← edited") : _("Rotation matrix"));
    place(r, w_.matrix_row1);
    place(r, w_.matrix_row2);
    place(r, w_.matrix_row3);
    r.formula("orthonormality", "‖RᵀR − I‖ = " + num(d.orthonormalityError, 4) + "    det R = " + num(d.det, 4));
    if (d.orthonormalityError > 1e-3f || std::fabs(d.det - 1.0f) > 1e-3f)
        r.warning(
            "not_a_rotation",
            _("Not a rotation: 9 numbers but only 3 degrees of freedom. The other three read its entries as if it "
              "were one."));
    if (focus_ == 8) {
        r.vector("linearity.rotated_sum", "a = (1, 0, 0), b = (0, 1, 1):  R·(a + b)", d.rotatedSum);
        r.vector("linearity.sum_of_rotated", "R·a + R·b", d.sumOfRotated);
    }
    if (focus_ == 6) {
        r.heading("composing", _("Composing is not adding"));
        r.formula("composed", "R(i, 90°)·R(j, 90°) = R(u, θ), u = " + ms::ui::tuple(d.composed.axisAngle.axis) +
                                  ", θ = " + ms::ui::degrees(d.composed.axisAngle.angleRad));
        r.formula("added",
                  "θ1·u1 + θ2·u2: u = " + ms::ui::tuple(d.addedAxis) + ", θ = " + ms::ui::degrees(d.addedAngleRad));
    }
    if (focus_ == 13) {
        r.heading("compactness", _("Compactness"));
        r.formula("compact_euler", std::string(_("Euler: 3")) + "   " + ms::ui::degrees(d.euler.anglesRad));
        r.formula("compact_axis_angle",
                  std::string(_("axis-angle: 3 (4)")) + "   θ·u = " + ms::ui::tuple(d.rotationVector, 3));
        r.formula("compact_quaternion", std::string(_("quaternion: 4")) + "   " +
                                            ms::ui::list({num(d.q.w, 3), num(d.q.x, 3), num(d.q.y, 3), num(d.q.z, 3)}));
        r.symbolicMatrix("compact_matrix", _("matrix: 9"),
                         {"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"}, 3, 3);
        r.note("compact_ties", _("tied by RᵀR = I (6 equations) and det R = 1: 3 degrees of freedom"));
    }
    if (!manoeuvre_) describeGimbal(r);
}

}  // namespace ms::rotations
