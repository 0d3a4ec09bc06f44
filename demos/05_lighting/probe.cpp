// mathsynth 3.2 — The illumination model, the probe's readouts: n, d, v, r drawn at the probed
// point with what the course's table computes there (h, the spot's factor and cone, C_af), and
// every term with today's numbers, as the panel's text and as the --report record (keys in
// docs/05_lighting.md). Free functions of the probe's record and the model's inputs.
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/constants.hpp>

#include "core/language.hpp"
#include "lighting.hpp"
#include "math/course.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using ui::num;

namespace ms::lighting {

const char* const kPanelNames[4] = {N_("ambient C_af"), N_("diffuse C_df"), N_("specular C_sf"), N_("final C_f")};
const char* const kTypeNames[3] = {N_("point"), N_("directional"), N_("spot")};

namespace {
constexpr glm::vec3 kColorN{0.3f, 0.6f, 1.0f}, kColorD{1.0f, 0.85f, 0.2f};  // arrows n, d
constexpr glm::vec3 kColorV{0.4f, 1.0f, 0.4f}, kColorR{1.0f, 0.35f, 0.35f};  // arrows v, r
constexpr glm::vec3 kColorH{0.8f, 0.45f, 1.0f}, kColorSpot{1.0f, 0.6f, 0.15f};  // arrow h, the spot's ray and rim
constexpr float kMaxRimDeg = 80.0f;  // as gl::drawLight: a wider cone's rim leaves the screen

// The largest angle θ from the spot's axis, along the generatrix towards `side`, at which the
// table's spot factor is still > 0 (bisection, the factor being 0 outside the cone); < 0 when
// it is 0 on the axis itself (the cone is empty).
float rimAngle(const math::Light& l, const glm::vec3& axis, const glm::vec3& side) {
    const auto factor = [&](float theta) {  // at the point seen from the light at θ: d = −(ray)
        return math::course().spotFactorOf(l, -(std::cos(theta) * axis + std::sin(theta) * side));
    };
    float lo = 0.0f, hi = glm::radians(kMaxRimDeg);
    if (!(factor(lo) > 0.0f)) return -1.0f;
    if (factor(hi) > 0.0f) return hi;
    for (int k = 0; k < 24; ++k) (factor(0.5f * (lo + hi)) > 0.0f ? lo : hi) = 0.5f * (lo + hi);
    return lo;
}

// The spot's cone as the table's factor draws it: its cross-section at the probed point's depth
// along the axis (where the factor falls to 0), and the ray from the light to the point, as
// bright as the factor there (grey at 0). Compare the ring with the lit disc on the object.
void drawSpotAtProbe(gl::Gizmos& g, const math::Light& l, const math::LightTerms& t, const glm::vec3& p) {
    const float shown =
        std::isfinite(t.spotFactor) ? glm::clamp(t.spotFactor, 0.0f, 1.0f) : 0.0f;  // a student's NaN: grey
    g.dashedLine(l.position, p, glm::mix(glm::vec3(0.3f), kColorSpot, shown));
    if (glm::length(l.direction) == 0.0f) return;
    const glm::vec3 axis = glm::normalize(l.direction);
    const float depth = glm::dot(p - l.position, axis);
    if (!(depth > 0.0f)) return;
    const glm::vec3 u =
        glm::normalize(glm::cross(axis, std::fabs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 w = glm::cross(axis, u);
    glm::vec3 prev{0.0f};
    bool hasPrev = false;
    for (int k = 0; k <= 48; ++k) {
        const float a = 2.0f * glm::pi<float>() * float(k) / 48.0f;
        const glm::vec3 side = std::cos(a) * u + std::sin(a) * w;
        const float theta = rimAngle(l, axis, side);
        const bool on = theta >= 0.0f;
        const glm::vec3 q = l.position + depth * (axis + std::tan(std::max(theta, 0.0f)) * side);
        if (on && hasPrev) g.line(prev, q, kColorSpot);
        prev = q;
        hasPrev = on;
    }
}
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

void drawProbeCourseTerms(gl::Gizmos& g, const Probe& pr, std::span<const math::Light> lights) {
    const glm::vec3 p = pr.point.position, n = glm::normalize(pr.point.normal);
    const math::LightTerms& t = pr.result.perLight[0];
    const bool lit = t.flag != math::LightFlag::DegenerateNormal && t.lightDir != glm::vec3(0.0f);
    // h as the table returns it, not normalised here: a longer arrow is an h that is not unit.
    if (lit && pr.options.specularModel == math::SpecularModel::BlinnPhong) {
        g.arrow(p, p + 0.8f * t.halfDir, kColorH);
        g.label(p + 0.9f * t.halfDir, "h", kColorH);
    }
    for (int i = 0; i < pr.result.lightCount; ++i)  // the first spot's cone and ray
        if (lights[size_t(i)].type == math::LightType::Spot) {
            drawSpotAtProbe(g, lights[size_t(i)], pr.result.perLight[size_t(i)], p);
            break;
        }
    // Σ C_af at this point, a swatch beside it (its centre faces the eye: the colour itself).
    glm::vec3 ambient{0.0f};
    for (int i = 0; i < pr.result.lightCount; ++i) ambient += pr.result.perLight[size_t(i)].ambient;
    glm::vec3 side = glm::cross(n, pr.point.viewDir);
    side =
        glm::length(side) > 1e-3f ? glm::normalize(side) : glm::normalize(glm::cross(n, glm::vec3(0.3f, 1.0f, 0.2f)));
    const glm::vec3 swatch = p + 0.45f * side + 0.15f * n;
    g.line(p, swatch, glm::vec3(0.7f));
    if (std::isfinite(ambient.x) && std::isfinite(ambient.y) && std::isfinite(ambient.z))  // a NaN: the rim alone
        g.point(swatch, glm::clamp(ambient, 0.0f, 1.0f), 0.15f);
    g.point(swatch - 0.05f * pr.point.viewDir, glm::vec3(0.75f), 0.17f);  // a grey rim: a dark C_af stays visible
    g.label(swatch + 0.25f * side, "C_af", glm::vec3(0.9f));
}

std::string readout(const Probe& pr, const math::Material& material, std::span<const math::Light> lights,
                    bool fourPanels) {
    char head[96];
    std::snprintf(
        head, sizeof head, "%s",
        i18n::format(_("pixel ({1}, {2})"), {std::to_string(pr.pixel.x), std::to_string(pr.pixel.y)}).c_str());
    if (!pr.hit) return std::string(head) + _(": no object here");
    const math::LightingResult& r = pr.result;
    std::string s =
        std::string(head) + (fourPanels ? i18n::format(_(", panel {1}"), {_(kPanelNames[pr.panel])}) : "") + "\n";
    s += "P = " + ui::tuple(pr.point.position) + "   n = " + ui::tuple(glm::normalize(pr.point.normal)) +
         "   v = " + ui::tuple(pr.point.viewDir) + "\n";
    for (int i = 0; i < r.lightCount; ++i) {
        const math::LightTerms& t = r.perLight[size_t(i)];
        const math::Light& l = lights[size_t(i)];
        s += i18n::format(_("light {1} ({2}): d = {3}"),
                          {std::to_string(i + 1), _(kTypeNames[int(l.type)]), ui::tuple(t.lightDir)}) +
             "   n • d = " + num(t.nDotD) + "\n";
        if (t.flag == math::LightFlag::LightAtPoint || t.flag == math::LightFlag::DegenerateDirection)
            s += std::string("! ") + _("d is undefined here: only the ambient term") + "\n";
        s += "C_af = C_a · I_a = " + ui::tuple(material.ambient) + " · " + ui::tuple(l.ambient) + " = " +
             ui::tuple(t.ambient) + "\n";
        s += "C_df = C_d · I_d · (n • d) = " + ui::tuple(material.diffuse) + " · " + ui::tuple(l.diffuse) + " · " +
             num(t.nDotDUsed) +
             (l.type == math::LightType::Spot ? " · " + i18n::format(_("spot {1}"), {num(t.spotFactor)}) : "") + " = " +
             ui::tuple(t.diffuse) + "\n";
        if (t.flag == math::LightFlag::OutsideSpotCone)
            s += std::string("! ") + _("outside the spot's cone: spot factor 0") + "\n";
        if (pr.options.specularModel == math::SpecularModel::Phong)
            s += "r = 2 · (n • d) n − d = " + ui::tuple(t.reflectDir) + "   v • r = " + num(t.vDotR) + "\n" +
                 "C_sf = C_s · I_s · (v • r)^α = " + ui::tuple(material.specular) + " · " + ui::tuple(l.specular) +
                 " · " + num(t.specularBase) + "^" + num(material.shininess, 0);
        else
            s += "h = (d + v) / ‖d + v‖ = " + ui::tuple(t.halfDir) + "   n • h = " + num(t.nDotH) + "\n" +
                 "C_sf = C_s · I_s · (n • h)^α = " + ui::tuple(material.specular) + " · " + ui::tuple(l.specular) +
                 " · " + num(t.specularBase) + "^" + num(material.shininess, 0);
        s += (l.type == math::LightType::Spot ? " · " + i18n::format(_("spot {1}"), {num(t.spotFactor)}) : "") + " = " +
             ui::tuple(t.specular) + "\n";
        if (t.specularGuarded && t.specularBase > 0.0f)
            s += std::string("! ") + _("n • d <= 0: the behind-guard sets C_sf to 0") + "\n";
    }
    const auto& o = pr.options;
    s += std::string("C_f = ") + (o.emitted ? "C_e + " : "") + (o.ambient ? "ΣC_af + " : "") +
         (o.diffuse ? "ΣC_df + " : "") + (o.specular ? "ΣC_sf" : "0") + " = " + ui::tuple(r.unclamped) +
         (o.clampFinal ? " → " + i18n::format(_("clamped {1}"), {ui::tuple(r.color)}) : "") + "\n";
    if (glm::any(r.saturated)) s += std::string("! ") + _("C_f > 1 in some channel: saturated") + "\n";
    if (glm::any(r.negative))
        s += std::string("! ") + _("C_f < 0 in some channel: the unclamped n • d subtracted light") + "\n";
    s += i18n::format(_("rendered pixel = {1}   (C++ above: {2})"),
                      {ui::tuple(pr.rendered), ui::tuple(glm::clamp(r.color, 0.0f, 1.0f))});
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

}  // namespace ms::lighting
