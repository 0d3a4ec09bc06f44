// mathsynth 1.3 — Projections, the panel as a record: the seed's M and M·p / w, what OpenGL uses
// (P, posClip, posNdc, the depth), the vanishing point; --report's values; and the pixel probe, a
// pixel of the image view taken back through the projection (its readout and its --report record).
// Everything here formats what deriveMaths (rig.cpp) computed.
#include <string>

#include "core/language.hpp"
#include "panel.hpp"
#include "ui/math_names.hpp"
#include "ui/widgets.hpp"

using ms::i18n::format;
using ms::i18n::tr;
using ms::ui::num;

namespace ms::projections {

namespace {
// The slides' matrices, cell by cell.
const std::vector<std::string> kPerspCells = {"1", "0", "0", "0", "0", "1", "0",   "0",
                                              "0", "0", "1", "0", "0", "0", "1/f", "0"};
const std::vector<std::string> kOrthoCells = {"1", "0", "0", "0", "0", "1", "0", "0",
                                              "0", "0", "0", "f", "0", "0", "0", "1"};

json::Value projectedJson(const mm::Projected& p) {
    json::Value v = json::Value::object();
    v["status"] = mm::caseKey(p.status);
    v["homogeneous"] = p.posHomogeneous;
    if (p.divided) v["divided"] = p.posProjected;
    return v;
}
}  // namespace

void describeValues(panel::Record& r, const Rig& rig, const Maths& m) {
    const float t = m.t;
    r.value("seed.t", t);
    r.value("seed.M", m.seedM);
    r.value("seed.status", mm::caseKey(m.seedFocal.status));
    if (t > 0.0f && m.eyeFinite) r.value("seed.eye_back", m.eyeBack);
    r.value("probe", projectedJson(m.probeSeed));
    r.value("probe.p", rig.probe);
    const mm::FlaggedMatrix& gl = m.gl();
    r.value("opengl.matrix_name", t == 1.0f ? "glOrtho" : "gluPerspective");
    r.value("opengl.status", mm::caseKey(gl.status));
    r.value("opengl.P", gl.matrix);
    r.value("opengl.image_aspect", m.imageAspect);
    // cot(fovy/2) = f / h: "focal_from_fovy" is its old key, kept as an alias (docs/report).
    r.value("opengl.cot_half_fovy", m.cotHalfFovy);
    r.value("opengl.focal_from_fovy", m.cotHalfFovy);
    if (t < 1.0f) {
        const FrustumWindow& w = m.frustum;
        json::Value frustum = json::Value::object();
        for (const auto& [key, value] : {std::pair{"left", w.left},
                                         {"right", w.right},
                                         {"bottom", w.bottom},
                                         {"top", w.top},
                                         {"near", w.near},
                                         {"far", w.far}})
            frustum[key] = value;
        r.value("opengl.frustum", std::move(frustum));
    }
    r.value("opengl.probe", projectedJson(m.probeGl));
    if (m.probeDepth.valid) {
        r.value("opengl.probe.z_ndc", m.probeDepth.ndc);
        r.value("opengl.probe.depth", m.probeDepth.window);
    }
    r.value("vanishing.d", rig.railsDir());
    r.value("vanishing.status", mm::caseKey(m.vanishing.status));
    if (m.vanishing.status == mm::ProjectionCase::Ok) r.value("vanishing.point", m.vanishing.posProjected);
    r.value("image_view.status", mm::caseKey(m.image.status));
    r.value("image_view.matrix", m.image.matrix);
}

void describePanel(panel::Record& r, const Rig& rig, const Maths& m, const ProbeReadout* pixelProbe) {
    const float t = m.t;
    const bool slide = t == 0.0f || t == 1.0f;  // one of the slide's two matrices, not a blend
    constexpr bool kNoValue = false;            // the values are describeValues'
    r.heading("seed", t == 0.0f ? _("Seed: perspective, plane (i, j) at distance f along k")
                                : (t == 1.0f ? _("Seed: orthographic, « it corresponds to the perspective cavalière » "
                                                 "(cavalier perspective)")
                                             : _("Seed: (1 − t)·perspective + t·orthographic")));
    if (!slide)
        r.note("seed_blend",
               _("Beyond the slide: a blend of its two matrices, « perspective » and « orthographique »."));
    if (slide) {
        r.symbolicMatrix("seed_M_symbols", "M", t == 0.0f ? kPerspCells : kOrthoCells, 4, 4);
        r.besideNext(22.0f);  // the numbers beside the slide's symbols when the panel is wide enough, else below
    }
    r.matrix("seed_M", slide ? "" : "M", m.seedM, 0, 2, kNoValue);
    if (m.seedFocal.status != mm::ProjectionCase::Ok && t < 1.0f)
        r.warning("seed_case", tr(ui::explain(m.seedFocal.status)));
    if (t > 0.0f && m.eyeFinite)
        r.note("eye_back",
               format(_("Same as a perspective from an eye moved back by t·f/(1 − t) = {1}, plane still at f."),
                      {num(m.eyeBack)}));

    r.heading("probe", _("Probe p: M·p, then divide by w"));
    r.vector("probe_p", "p", glm::vec4(rig.probe, 1.0f), 2, kNoValue);
    r.vector("probe_Mp", "M·p", m.probeSeed.posHomogeneous, 2, kNoValue);
    if (m.probeSeed.divided)
        r.vector("probe_divided", "M·p / w", glm::vec4(m.probeSeed.posProjected, 1.0f), 2, kNoValue);
    if (t == 0.0f && m.seedFocal.ok() && m.probeSeed.divided)
        r.note("probe_closed_form", format(_("closed form (f·x/z, f·y/z, f) = {1}"),
                                           {ui::list({num(rig.f * rig.probe.x / rig.probe.z),
                                                      num(rig.f * rig.probe.y / rig.probe.z), num(rig.f)})}));
    if (m.probeSeed.status != mm::ProjectionCase::Ok) r.warning("probe_case", tr(ui::explain(m.probeSeed.status)));

    r.heading("opengl", _("What OpenGL uses: posClip = P·V·p, posNdc = posClip / w"));
    const float h = m.filmHalfH;
    r.formula("cot_half_fovy", format(_("cot(fovy/2) = {1} = f / h, film half-height h = f·tan(fovy/2) = {2}"),
                                      {num(m.cotHalfFovy), num(h)}));
    const mm::FlaggedMatrix& gl = m.gl();
    if (!gl.ok()) {
        r.warning("opengl_case", tr(ui::explain(gl.status)));
    } else {
        r.matrix("opengl_P", t == 1.0f ? "glOrtho" : "gluPerspective", gl.matrix, 0, 2, kNoValue);
        if (t < 1.0f)
            r.note("frustum",
                   format(_("= glFrustum(−right, right, −top, top, near, far) with top = near·tan(fovy/2) = {1}, "
                            "right = top·aspect = {2}"),
                          {num(m.frustum.top, 3), num(m.frustum.right, 3)}));
        // Beyond the slide, in its words: OpenGL's own matrices, near and far its planes (f is the slide's).
        r.note("opengl_planes", _("Beyond the slide: OpenGL's planes near and far; f stays the slide's « distance f de "
                                  "l'origine suivant k »."));
        r.note("opengl_V", _("V = half-turn about j: (x, y, z) → (−x, y, −z), GL looks along −z"));
        r.vector("posClip", "posClip = P·V·p", m.probeGl.posHomogeneous, 2, kNoValue);
        if (m.probeGl.divided) r.vector("posNdc", "posNdc", m.probeGl.posProjected, 2, kNoValue);
        if (t == 0.0f && m.probeGl.divided && m.probeSeed.divided && m.seedFocal.status == mm::ProjectionCase::Ok)
            r.note("seed_in_window", format(_("= the seed's image in the window: (−x′/(h·aspect), y′/h) = {1}"),
                                            {ui::list({num(-m.probeSeed.posProjected.x / (h * m.imageAspect)),
                                                       num(m.probeSeed.posProjected.y / h)})}));
        const mm::Depth& d = m.probeDepth;
        if (d.valid)
            r.formula("depth", std::string(t == 1.0f ? "z_ndc = (2·z − (far+near)) / (far−near) = "
                                                     : "z_ndc = (far+near)/(far−near) − 2·far·near/((far−near)·z) = ") +
                                   num(d.ndc, 3) + format(_(", depth = (z_ndc + 1)/2 = {1}"), {num(d.window, 3)}));
        if (m.probeGl.status != mm::ProjectionCase::Ok)
            r.warning("opengl_probe_case", tr(ui::explain(m.probeGl.status)));
        if (t > 0.0f && t < 1.0f) r.note("image_view_blend", _("The image view renders (1 − t)·P/f + t·O, times V."));
    }

    if (pixelProbe) {
        r.heading("pixel_probe_heading", _("Pixel probe: the image view, back through the projection"));
        r.readout("pixel_probe", pixelProbe->text, pixelProbe->values);
        r.note("pixel_probe_hint",
               _("Click a pixel of the image view: its depth, taken back through P, gives the point seen there."));
    }

    r.heading("vanishing", _("Vanishing point of the rails: the image of (d, 0)"));
    r.vector("vanishing_d", "d", glm::vec4(rig.railsDir(), 0.0f), 2, kNoValue);
    if (m.vanishing.status == mm::ProjectionCase::Ok)
        r.vector("vanishing_point", "M·(d, 0) / w", glm::vec4(m.vanishing.posProjected, 1.0f), 2, kNoValue);
    else
        r.warning("vanishing_case", tr(ui::explain(m.vanishing.status)));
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
    pr.pEye = mm::divideByW(m.imageInverse * glm::vec4(pr.posNdc, 1.0f)).posProjected;
    pr.pWorld = rig.toWorld(pr.pEye);
    return pr;
}

std::string pixelReadout(const PixelProbe& pr) {
    const std::string head = format(_("pixel ({1}, {2})"), {std::to_string(pr.pixel.x), std::to_string(pr.pixel.y)});
    if (!pr.inImage) return head + _(": the image view shows no image");
    if (!pr.hit)
        return head + format(_(": posNdc = ({1}, {2}), nothing drawn there (depth 1)"),
                             {num(pr.posNdc.x, 3), num(pr.posNdc.y, 3)});
    return head + "\n" +
           format(_("posNdc = {1}, depth = (z_ndc + 1)/2 = {2}"), {ms::ui::tuple(pr.posNdc), num(pr.depth, 4)}) + "\n" +
           format(_("p = P^-1·posNdc = {1} in the eye's frame, {2} in the world"),
                  {ms::ui::tuple(pr.pEye), ms::ui::tuple(pr.pWorld)});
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

}  // namespace ms::projections
