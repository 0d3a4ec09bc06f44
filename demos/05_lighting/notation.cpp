// mathsynth 3.2 — the panel's model section in the slides' own words ("Modèle d'illumination
// (2/3)–(3/3)", "Calcul d'illumination (1/2)–(2/2)"): the notations and conventions, the formula,
// the slide's groupings of the properties, and one line wherever the suite goes beyond the slide.
// modelLines() is the one source: the panel record holds it, --report writes it ("panel_lines"), the
// tests read it there, in each language.
#include <string>

#include "core/language.hpp"
#include "lighting.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using ui::num;
using ui::tuple;

namespace ms::lighting {

// One row per light, one column per LightField: the labels of the light's parameters, the
// slide's « source » and its symbols (literal msgids, so that they are extracted and translated).
const char* const kLightLabels[math::kMaxLights][kLightFieldCount] = {
    {N_("light 1: type"), N_("light 1: position"), N_("light 1: direction of the light (where it travels)"),
     N_("light 1: I_a"), N_("light 1: I_d"), N_("light 1: I_s"), N_("light 1: spot cutoff"),
     N_("light 1: spot exponent")},
    {N_("light 2: type"), N_("light 2: position"), N_("light 2: direction of the light (where it travels)"),
     N_("light 2: I_a"), N_("light 2: I_d"), N_("light 2: I_s"), N_("light 2: spot cutoff"),
     N_("light 2: spot exponent")},
    {N_("light 3: type"), N_("light 3: position"), N_("light 3: direction of the light (where it travels)"),
     N_("light 3: I_a"), N_("light 3: I_d"), N_("light 3: I_s"), N_("light 3: spot cutoff"),
     N_("light 3: spot exponent")},
    {N_("light 4: type"), N_("light 4: position"), N_("light 4: direction of the light (where it travels)"),
     N_("light 4: I_a"), N_("light 4: I_d"), N_("light 4: I_s"), N_("light 4: spot cutoff"),
     N_("light 4: spot exponent")},
};
// Each light's group of parameters (the page's fieldsets, --report's schema): a msgid per light, as
// above, because a group is kept as its msgid and translated when shown (the language can change).
const char* const kLightGroups[math::kMaxLights] = {N_("Light 1"), N_("Light 2"), N_("Light 3"), N_("Light 4")};

namespace {

std::string lightName(int i) { return i18n::format(_("light {1}"), {std::to_string(i + 1)}); }

// "Propriétés propres à la lumière environnante": the type, its position or its direction of
// travel, and the slide's d (towards the source) that follows from them.
std::string lightLine(int i, const math::Light& l) {
    const std::string head = lightName(i) + " (" + _(kTypeNames[int(l.type)]) + ")";
    if (l.type == math::LightType::Directional)
        return i18n::format(
            _("{1}: direction of the light {2}, so d = −direction / ‖direction‖ = {3}, the same at every point"),
            {head, tuple(l.direction), tuple(math::lightDirAt(l, glm::vec3(0.0f)))});
    const std::string s = i18n::format(
        _("{1}: position {2}, so d = (position − P) / ‖position − P‖, from each point P"), {head, tuple(l.position)});
    if (l.type != math::LightType::Spot) return s;
    return i18n::format(_("{1}; spot axis {2}, cutoff {3}°, exponent {4}"),
                        {s, tuple(l.direction), num(l.spotCutoffDeg, 0), num(l.spotExponent, 0)});
}

}  // namespace

std::vector<PanelLine> modelLines(const math::Material& m, std::span<const math::Light> lights,
                                  const math::LightingOptions& o) {
    using K = PanelLine::Kind;
    const int count = int(lights.size());
    std::vector<PanelLine> out;
    out.push_back({K::Heading, "model", _("The model (\"Calcul d'illumination\")")});
    out.push_back({K::Note, "notations",
                   _("Notations: n normal to the surface of the object, d direction of the light source (from the "
                     "point towards it), "
                     "v direction of the viewpoint")});
    out.push_back({K::Formula, "conventions",
                   _("Conventions: normalised vectors ‖n‖ = ‖d‖ = ‖v‖ = 1; bounded light intensity 0 ≤ C_x, I_x ≤ 1")});
    out.push_back({K::Formula, "C_af", "C_af = C_a · I_a"});
    out.push_back({K::Formula, "C_df", "C_df = C_d · I_d · (n • d)"});
    if (o.specularModel == math::SpecularModel::Phong)
        out.push_back({K::Formula, "C_sf", "C_sf = C_s · I_s · (v • r)^α,   r = 2 · (n • d) n − d"});
    else
        out.push_back({K::Formula, "C_sf", "C_sf = C_s · I_s · (n • h)^α,   h = (d + v) / ‖d + v‖   (Blinn-Phong)"});
    out.push_back({K::Formula, "C_f",
                   std::string("C_f = C_af + C_df + C_sf") + (o.emitted ? " + C_e" : "") + "   " +
                       i18n::format(count > 1 ? _("per R, G, B, summed over {1} lights")
                                              : _("per R, G, B, summed over {1} light"),
                                    {std::to_string(count)})});
    // Where the suite goes beyond the slide, one line each.
    if (count > 1)
        out.push_back(
            {K::Note, "beyond_lights",
             i18n::format(_("Beyond the slide: {1} light sources, each one's C_af = C_a · I_a, C_df and C_sf summed "
                            "(the slide has one source, so one ambient term C_af)"),
                          {std::to_string(count)})});
    std::string clamps = "max(0, v • r)";
    if (o.clampNDotD) clamps = "max(0, n • d), " + clamps;
    if (o.specularBehindGuard) clamps += ", " + std::string(_("C_sf = 0 where n • d ≤ 0"));
    if (o.clampFinal) clamps += ", " + std::string(_("C_f bounded to [0, 1]"));
    out.push_back(
        {K::Note, "beyond_clamps",
         i18n::format(
             _("Beyond the slide: {1}, which the slide does not write (its convention: bounded light intensity)"),
             {clamps})});
    out.push_back(
        {K::Note, "beyond_fragment",
         _("Beyond the slide: computed at each fragment (Phong shading, chapter 3.3), where the slide computes "
           "« la couleur d'un sommet »")});

    // The slide's groupings of what the formula reads.
    out.push_back({K::Heading, "common_properties", _("Common properties (object and light source)")});
    out.push_back({K::Formula, "object",
                   i18n::format(_("object: C_a = {1}   C_d = {2}   C_s = {3}"),
                                {tuple(m.ambient), tuple(m.diffuse), tuple(m.specular)}) +
                       (o.emitted ? "   C_e = " + tuple(m.emitted) : "")});
    for (int i = 0; i < count; ++i)
        out.push_back({K::Formula, "light_" + std::to_string(i + 1) + "_intensities",
                       i18n::format(_("{1}: I_a = {2}   I_d = {3}   I_s = {4}"),
                                    {lightName(i), tuple(lights[size_t(i)].ambient), tuple(lights[size_t(i)].diffuse),
                                     tuple(lights[size_t(i)].specular)})});
    out.push_back({K::Heading, "intrinsic", _("Intrinsic to the objects")});
    out.push_back(
        {K::Formula, "shininess",
         i18n::format(_("n, the normal to the surface at the vertex considered;   α = {1}, the object's shininess"),
                      {num(m.shininess, 1)})});
    out.push_back({K::Heading, "surrounding", _("Properties of the surrounding light")});
    for (int i = 0; i < count; ++i)
        out.push_back({K::Formula, "light_" + std::to_string(i + 1) + "_source", lightLine(i, lights[size_t(i)])});
    return out;
}

void describeLines(const std::vector<PanelLine>& lines, panel::Record& r) {
    for (const PanelLine& l : lines) {
        switch (l.kind) {
            case PanelLine::Kind::Heading: r.heading(l.key, l.text); break;
            case PanelLine::Kind::Formula: r.formula(l.key, l.text); break;
            case PanelLine::Kind::Note: r.note(l.key, l.text); break;
        }
    }
}

json::Value linesJson(const std::vector<PanelLine>& lines) {
    json::Value a = json::Value::array();
    for (const PanelLine& l : lines) a.push(l.text);
    return a;
}

}  // namespace ms::lighting
