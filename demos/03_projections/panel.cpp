// mathsynth 1.3 — Projections, the panel: the seed's M and M·p / w, what OpenGL uses (P, posClip,
// posNdc, the depth), the vanishing point; and the pixel probe, a pixel of the image view taken
// back through the projection (its readout and its --report record).
#include <imgui.h>

#include <cmath>
#include <string>

#include "core/language.hpp"
#include "panel.hpp"
#include "ui/math_names.hpp"
#include "ui/widgets.hpp"

using ms::ui::num;
using ms::i18n::format;
using ms::i18n::tr;

namespace projections {

namespace {
// The slides' matrices, cell by cell.
constexpr const char* kPerspCells[16] = {"1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "1/f", "0"};
constexpr const char* kOrthoCells[16] = {"1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "0", "f", "0", "0", "0", "1"};
}  // namespace

void drawPanel(const Rig& rig, const Maths& m, const ms::ProbeReadout* pixelProbe) {
    const float t = rig.blendT();
    ms::ui::heading(t == 0.0f ? _("Seed: perspective, plane (i, j) at distance f along k")
                              : (t == 1.0f ? _("Seed: orthographic, « it corresponds to the perspective cavalière » (cavalier perspective)")
                                           : _("Seed: (1 − t)·perspective + t·orthographic")));
    if (t > 0.0f && t < 1.0f) ms::ui::note(_("Beyond the slide: a blend of its two matrices, « perspective » and « orthographique »."));
    if (t == 0.0f || t == 1.0f) {
        ms::ui::matrixSymbolic("M", t == 0.0f ? kPerspCells : kOrthoCells, 4, 4);
        // The numbers beside the slide's symbols when the panel is wide enough, else below.
        if (ImGui::GetContentRegionAvail().x > 22.0f * ImGui::GetFontSize()) ImGui::SameLine();
    }
    ms::ui::matrix(t == 0.0f || t == 1.0f ? "" : "M", m.seedM, 0, 2);
    if (m.seedFocal.status != mm::ProjectionCase::Ok && t < 1.0f) ms::ui::warning(tr(ms::ui::explain(m.seedFocal.status)));
    float eyeBack = 0.0f;
    if (t > 0.0f && mm::seedBlendEyeBack(rig.f, t, &eyeBack))
        ms::ui::note(format(_("Same as a perspective from an eye moved back by t·f/(1 − t) = {1}, plane still at f."), {num(eyeBack)}));

    ms::ui::heading(_("Probe p: M·p, then divide by w"));
    ms::ui::vector("p", glm::vec4(rig.probe, 1.0f));
    ms::ui::vector("M·p", m.probeSeed.posHomogeneous);
    if (m.probeSeed.divided) ms::ui::vector("M·p / w", glm::vec4(m.probeSeed.posProjected, 1.0f));
    if (t == 0.0f && m.seedFocal.ok() && m.probeSeed.divided)
        ms::ui::note(format(_("closed form (f·x/z, f·y/z, f) = {1}"),
                            {ms::ui::list({num(rig.f * rig.probe.x / rig.probe.z), num(rig.f * rig.probe.y / rig.probe.z), num(rig.f)})}));
    if (m.probeSeed.status != mm::ProjectionCase::Ok) ms::ui::warning(tr(ms::ui::explain(m.probeSeed.status)));

    ms::ui::heading(_("What OpenGL uses: posClip = P·V·p, posNdc = posClip / w"));
    const float h = rig.f * std::tan(0.5f * rig.fovyRad());
    ms::ui::formula(format(_("cot(fovy/2) = {1} = f / h, film half-height h = f·tan(fovy/2) = {2}"), {num(mm::focalFromFovy(rig.fovyRad())), num(h)}));
    const mm::FlaggedMatrix& gl = m.gl(t);
    if (!gl.ok()) {
        ms::ui::warning(tr(ms::ui::explain(gl.status)));
    } else {
        ms::ui::matrix(t == 1.0f ? "glOrtho" : "gluPerspective", gl.matrix, 0, 2);
        const FrustumWindow w = frustumWindow(rig, m);
        if (t < 1.0f)
            ms::ui::note(format(_("= glFrustum(−right, right, −top, top, near, far) with top = near·tan(fovy/2) = {1}, right = top·aspect = {2}"),
                                {num(w.top, 3), num(w.right, 3)}));
        // Beyond the slide, in its words: OpenGL's own matrices, near and far its planes (f is the slide's).
        ms::ui::note(_("Beyond the slide: OpenGL's planes near and far; f stays the slide's « distance f de l'origine suivant k »."));
        ms::ui::note(_("V = half-turn about j: (x, y, z) → (−x, y, −z), GL looks along −z"));
        ms::ui::vector("posClip = P·V·p", m.probeGl.posHomogeneous);
        if (m.probeGl.divided) ms::ui::vector("posNdc", m.probeGl.posProjected);
        if (t == 0.0f && m.probeGl.divided && m.probeSeed.divided && m.seedFocal.status == mm::ProjectionCase::Ok)
            ms::ui::note(format(_("= the seed's image in the window: (−x′/(h·aspect), y′/h) = {1}"),
                                {ms::ui::list({num(-m.probeSeed.posProjected.x / (h * m.imageAspect)), num(m.probeSeed.posProjected.y / h)})}));
        const mm::Depth d = t == 1.0f ? mm::depthOrtho(rig.probe.z, rig.near, rig.far) : mm::depthPerspective(rig.probe.z, rig.near, rig.far);
        if (d.valid)
            ms::ui::formula(std::string(t == 1.0f ? "z_ndc = (2·z − (far+near)) / (far−near) = "
                                                  : "z_ndc = (far+near)/(far−near) − 2·far·near/((far−near)·z) = ") +
                            num(d.ndc, 3) + format(_(", depth = (z_ndc + 1)/2 = {1}"), {num(d.window, 3)}));
        if (m.probeGl.status != mm::ProjectionCase::Ok) ms::ui::warning(tr(ms::ui::explain(m.probeGl.status)));
        if (t > 0.0f && t < 1.0f) ms::ui::note(_("The image view renders (1 − t)·P/f + t·O, times V."));
    }

    if (pixelProbe) {
        ms::ui::heading(_("Pixel probe: the image view, back through the projection"));
        ms::drawReadout(pixelProbe->text);
        ms::ui::note(_("Click a pixel of the image view: its depth, taken back through P, gives the point seen there."));
    }

    ms::ui::heading(_("Vanishing point of the rails: the image of (d, 0)"));
    const glm::vec3 d = rig.railsDir();
    ms::ui::vector("d", glm::vec4(d, 0.0f));
    if (m.vanishing.status == mm::ProjectionCase::Ok) ms::ui::vector("M·(d, 0) / w", glm::vec4(m.vanishing.posProjected, 1.0f));
    else ms::ui::warning(tr(ms::ui::explain(m.vanishing.status)));
}

PixelProbe measurePixel(const ms::ProbeSample& s, const Rig& rig, const Maths& m) {
    PixelProbe pr;
    pr.pixel = s.pixel;
    pr.inImage = m.image.ok();
    if (!pr.inImage) return pr;
    const glm::vec2 c = s.pane.fractionOf(s.pixel);  // the pixel's centre, 0..1 from the top left
    pr.depth = s.depth;
    pr.color = s.color;
    pr.hit = pr.depth < 1.0f;
    pr.posNdc = {2.0f * c.x - 1.0f, 1.0f - 2.0f * c.y, 2.0f * pr.depth - 1.0f};  // depth = (z_ndc + 1) / 2
    if (!pr.hit) return pr;
    pr.pEye = mm::divideByW(glm::inverse(m.image.matrix) * glm::vec4(pr.posNdc, 1.0f)).posProjected;
    pr.pWorld = rig.toWorld(pr.pEye);
    return pr;
}

std::string pixelReadout(const PixelProbe& pr) {
    const std::string head = format(_("pixel ({1}, {2})"), {std::to_string(pr.pixel.x), std::to_string(pr.pixel.y)});
    if (!pr.inImage) return head + _(": the image view shows no image");
    if (!pr.hit) return head + format(_(": posNdc = ({1}, {2}), nothing drawn there (depth 1)"), {num(pr.posNdc.x, 3), num(pr.posNdc.y, 3)});
    return head + "\n" + format(_("posNdc = {1}, depth = (z_ndc + 1)/2 = {2}"), {ms::ui::tuple(pr.posNdc), num(pr.depth, 4)}) + "\n" +
           format(_("p = P^-1·posNdc = {1} in the eye's frame, {2} in the world"), {ms::ui::tuple(pr.pEye), ms::ui::tuple(pr.pWorld)});
}

ms::json::Value pixelProbeJson(const PixelProbe& pr) {
    ms::json::Value pp = ms::json::Value::object();
    pp["pixel"] = pr.pixel;
    pp["in_image"] = pr.inImage;
    pp["hit"] = pr.hit;
    if (pr.inImage) {
        pp["pos_ndc"] = pr.posNdc;
        pp["depth"] = pr.depth;
        pp["color"] = pr.color;
    }
    if (pr.hit) {
        pp["p_eye"] = pr.pEye;
        pp["p_world"] = pr.pWorld;
    }
    return pp;
}

}  // namespace projections
