// mathsynth 3.2 — The illumination model, the probe's readouts: n, d, v, r drawn at the probed
// point, and every term with today's numbers, as the panel's text and as the --report record
// (keys in docs/05_lighting.md). Free functions of the probe's record and the model's inputs.
#include <cstdio>
#include <string>

#include "core/language.hpp"
#include "lighting.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using ui::num;

namespace lighting {

const char* const kPanelNames[4] = {N_("ambient C_af"), N_("diffuse C_df"), N_("specular C_sf"), N_("final C_f")};
const char* const kTypeNames[3] = {N_("point"), N_("directional"), N_("spot")};

namespace {
constexpr glm::vec3 kColorN{0.3f, 0.6f, 1.0f}, kColorD{1.0f, 0.85f, 0.2f};  // arrows n, d
constexpr glm::vec3 kColorV{0.4f, 1.0f, 0.4f}, kColorR{1.0f, 0.35f, 0.35f};  // arrows v, r
}  // namespace

void drawProbeArrows(gl::Gizmos& g, const Probe& pr) {
    const glm::vec3 p = pr.point.position, n = glm::normalize(pr.point.normal);
    g.arrow(p, p + 0.8f * n, kColorN);
    g.label(p + 0.9f * n, "n", kColorN);
    g.arrow(p, p + 0.8f * pr.point.viewDir, kColorV);
    g.label(p + 0.9f * pr.point.viewDir, "v", kColorV);
    const math::LightTerms& t = pr.result.perLight[0];
    if (t.flag != math::LightFlag::DegenerateNormal && t.lightDir != glm::vec3(0.0f)) {
        g.arrow(p, p + 0.8f * t.lightDir, kColorD);
        g.label(p + 0.9f * t.lightDir, "d", kColorD);
        g.arrow(p, p + 0.8f * t.reflectDir, kColorR);
        g.label(p + 0.9f * t.reflectDir, "r", kColorR);
    }
}

std::string readout(const Probe& pr, const math::Material& material, std::span<const math::Light> lights, bool fourPanels) {
    char head[96];
    std::snprintf(head, sizeof head, "%s", i18n::format(_("pixel ({1}, {2})"), {std::to_string(pr.pixel.x), std::to_string(pr.pixel.y)}).c_str());
    if (!pr.hit) return std::string(head) + _(": no object here");
    const math::LightingResult& r = pr.result;
    std::string s = std::string(head) + (fourPanels ? i18n::format(_(", panel {1}"), {_(kPanelNames[pr.panel])}) : "") + "\n";
    s += "P = " + ui::tuple(pr.point.position) + "   n = " + ui::tuple(glm::normalize(pr.point.normal)) + "   v = " + ui::tuple(pr.point.viewDir) + "\n";
    for (int i = 0; i < r.lightCount; ++i) {
        const math::LightTerms& t = r.perLight[size_t(i)];
        const math::Light& l = lights[size_t(i)];
        s += i18n::format(_("light {1} ({2}): d = {3}"), {std::to_string(i + 1), _(kTypeNames[int(l.type)]), ui::tuple(t.lightDir)}) + "   n • d = " + num(t.nDotD) + "\n";
        if (t.flag == math::LightFlag::LightAtPoint || t.flag == math::LightFlag::DegenerateDirection) s += std::string("! ") + _("d is undefined here: only the ambient term") + "\n";
        s += "C_af = C_a · I_a = " + ui::tuple(material.ambient) + " · " + ui::tuple(l.ambient) + " = " + ui::tuple(t.ambient) + "\n";
        s += "C_df = C_d · I_d · (n • d) = " + ui::tuple(material.diffuse) + " · " + ui::tuple(l.diffuse) + " · " + num(t.nDotDUsed) +
             (l.type == math::LightType::Spot ? " · " + i18n::format(_("spot {1}"), {num(t.spotFactor)}) : "") + " = " + ui::tuple(t.diffuse) + "\n";
        if (t.flag == math::LightFlag::OutsideSpotCone) s += std::string("! ") + _("outside the spot's cone: spot factor 0") + "\n";
        if (pr.options.specularModel == math::SpecularModel::Phong)
            s += "r = 2 · (n • d) n − d = " + ui::tuple(t.reflectDir) + "   v • r = " + num(t.vDotR) + "\n" +
                 "C_sf = C_s · I_s · (v • r)^α = " + ui::tuple(material.specular) + " · " + ui::tuple(l.specular) + " · " +
                 num(t.specularBase) + "^" + num(material.alpha, 0);
        else
            s += "h = (d + v) / ‖d + v‖ = " + ui::tuple(t.halfDir) + "   n • h = " + num(t.nDotH) + "\n" +
                 "C_sf = C_s · I_s · (n • h)^α = " + ui::tuple(material.specular) + " · " + ui::tuple(l.specular) + " · " +
                 num(t.specularBase) + "^" + num(material.alpha, 0);
        s += (l.type == math::LightType::Spot ? " · " + i18n::format(_("spot {1}"), {num(t.spotFactor)}) : "") + " = " + ui::tuple(t.specular) + "\n";
        if (t.specularGuarded && t.specularBase > 0.0f) s += std::string("! ") + _("n • d <= 0: the behind-guard sets C_sf to 0") + "\n";
    }
    const auto& o = pr.options;
    s += std::string("C_f = ") + (o.emitted ? "C_e + " : "") + (o.ambient ? "ΣC_af + " : "") + (o.diffuse ? "ΣC_df + " : "") +
         (o.specular ? "ΣC_sf" : "0") + " = " + ui::tuple(r.unclamped) + (o.clampFinal ? " → " + i18n::format(_("clamped {1}"), {ui::tuple(r.color)}) : "") + "\n";
    if (glm::any(r.saturated)) s += std::string("! ") + _("C_f > 1 in some channel: saturated") + "\n";
    if (glm::any(r.negative)) s += std::string("! ") + _("C_f < 0 in some channel: the unclamped n • d subtracted light") + "\n";
    s += i18n::format(_("rendered pixel = {1}   (C++ above: {2})"), {ui::tuple(pr.rendered), ui::tuple(glm::clamp(r.color, 0.0f, 1.0f))});
    return s;
}

json::Value probeJson(const Probe& pr, bool fourPanels, const std::string& readoutText) {
    json::Value v = json::Value::object();
    v["pixel"] = pr.pixel;
    v["hit"] = pr.hit;
    if (!pr.hit) return v;
    v["panel"] = fourPanels ? json::Value(kPanelNames[pr.panel]) : json::Value();
    v["P"] = pr.point.position;
    v["n"] = glm::normalize(pr.point.normal);
    v["v"] = pr.point.viewDir;
    const math::LightingResult& r = pr.result;
    json::Value& perLight = v["lights"];
    perLight = json::Value::array();
    for (int i = 0; i < r.lightCount; ++i) {
        const math::LightTerms& t = r.perLight[size_t(i)];
        json::Value& l = perLight.push(json::Value::object());
        l["d"] = t.lightDir;
        l["n_dot_d"] = t.nDotD;
        l["n_dot_d_used"] = t.nDotDUsed;
        l["r"] = t.reflectDir;
        l["v_dot_r"] = t.vDotR;
        l["h"] = t.halfDir;
        l["n_dot_h"] = t.nDotH;
        l["specular_base"] = t.specularBase;
        l["specular_guarded"] = t.specularGuarded;
        l["spot_factor"] = t.spotFactor;
        l["C_af"] = t.ambient;
        l["C_df"] = t.diffuse;
        l["C_sf"] = t.specular;
    }
    v["C_f_unclamped"] = r.unclamped;
    v["C_f"] = r.color;
    v["rendered"] = pr.rendered;
    v["readout"] = readoutText;
    return v;
}

}  // namespace lighting
