/*******************************************************************************************
 *  mathsynth — 3.2 The illumination model, term by term                  course chapter 3.1–3.2
 *  (slides "Modèle d'illumination (1/3)–(3/3)", "Calcul d'illumination (1/2)–(2/2)")
 *
 *  C_af = C_a · I_a
 *  C_df = C_d · I_d · (n • d)
 *  C_sf = C_s · I_s · (v • r)^α,   r = 2 · (n • d) n − d
 *  C_f = C_af + C_df + C_sf
 *  ‖n‖ = ‖d‖ = ‖v‖ = 1,   0 ≤ C_x, I_x ≤ 1
 *  C_sf = C_s · I_s · (n • h)^α,   h = (d + v) / ‖d + v‖
 *
 *  Ambient, diffuse (Lambert), specular (Phong; Blinn-Phong with h, beyond the slide), C_f per
 *  R, G, B (+ C_e, the emitted colour, off by default), with the slide's notations: n the normal,
 *  d "la direction de la source de lumière" (from the point towards the light), v the direction
 *  of the viewpoint. Beyond the slide (each said in the panel): up to 4 lights, point,
 *  directional or spot (cutoff, exponent), each one's C_af, C_df, C_sf summed (so one ambient
 *  term per light, where the slide has one source); a directional light is given by its
 *  direction of travel, the slide's "direction de la lumière", and d = −direction; the clamps
 *  max(0, ·); per fragment.
 *
 *  Views: one object, or four panels ambient | diffuse | specular | final ("composition de
 *  trois couleurs"). Toggles show what the formula leaves implicit: n • d clamped at 0, no
 *  highlight when the light is behind, the final clamp (hatched: magenta > 1, cyan < 0).
 *  Controls: click a pixel to probe it (n, d, v, r drawn there, with h in Blinn-Phong, the
 *  spot's cone where its factor falls to 0 and the swatch of C_af; every term with today's
 *  numbers; `--probe X,Y` prints the same offscreen); sliders; PageUp/PageDown presets.
 *  Presets: default, ambient-only, diffuse-only, specular-only, emitted, four-panels,
 *           point, directional, spot, four-lights, phong, blinn-phong, half-vector, no-clamp,
 *           no-guard, guard, saturation, probe
 ********************************************************************************************/
#include <array>
#include <cmath>
#include <span>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>
#include <vector>

#include "app/demo.hpp"
#include "core/language.hpp"
#include "geometry/bodies.hpp"
#include "geometry/mesh_data.hpp"
#include "geometry/tessellation.hpp"
#include "gl/gizmos.hpp"
#include "light_gizmos.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "surface_probe.hpp"
#include "lighting.hpp"
#include "math/course.hpp"
#include "math/lighting.hpp"
#include "math/transforms.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using namespace ms::lighting;
using ui::num;

class Lighting final : public Demo {
public:
    Lighting() { camera = {.yawDeg = 25.0f, .pitchDeg = 20.0f, .distance = 6.0f}; }

    void declareParams(Params& p) override {
        p.addEnum("view", &view_, {N_("single"), N_("four-panels")}, 0)
            .help("one object, or ambient | diffuse | specular | final");
        p.addEnum("object", &object_, {N_("sphere"), N_("torus"), N_("plane"), N_("cube"), N_("knot")}, 0);
        // "Propriétés communes (objet et source de lumière)": the object's colours here, the lights' I_x below.
        p.addColor("C_a", &material_.ambient, {0.25f, 0.1f, 0.1f})
            .group(N_("Common"))
            .help("the object's ambient colour (« la couleur ambiante »)");
        p.addColor("C_d", &material_.diffuse, {0.8f, 0.3f, 0.25f})
            .group(N_("Common"))
            .help("the object's diffuse colour (« la couleur de diffusion »)");
        p.addColor("C_s", &material_.specular, {0.9f, 0.9f, 0.9f})
            .group(N_("Common"))
            .help("the object's specular colour (« la couleur spéculaire »)");
        p.addColor("C_e", &material_.emitted, {0.0f, 0.15f, 0.35f}).group(N_("Common"))
            .help("the object's emitted colour (« la couleur émise »), added once; the term is off by default");
        p.addFloat("alpha", &material_.shininess, 32.0f, 1.0f, 256.0f)
            .group(N_("Object"))
            .help("α, the object's shininess (« brillance de l'objet »)");
        p.addInt("light_count", &lightCount_, 1, 1, math::kMaxLights)
            .group(N_("Lights"))
            .help("beyond the slide's one source: each light's terms are summed");
        const glm::vec3 pos[4] = {{1.8f, 1.5f, 2.2f}, {-3.0f, 1.0f, 1.5f}, {0.5f, 3.0f, -2.5f}, {1.5f, -2.0f, 2.0f}};
        const glm::vec3 tint[4] = {{1.0f, 1.0f, 1.0f}, {0.3f, 0.5f, 1.0f}, {0.4f, 1.0f, 0.4f}, {1.0f, 0.7f, 0.3f}};
        for (int i = 0; i < math::kMaxLights; ++i) {
            // "Propriétés propres à la lumière environnante"; the parameter names stay light1_type, ... (presets,
            // --from).
            const std::string n = "light" + std::to_string(i + 1) + "_", g = kLightGroups[i];
            const char* const* label = kLightLabels[i];
            math::Light& l = lights_[size_t(i)];
            const bool* on = &shown_[size_t(i)].on;
            p.addEnum(n + "type", &lightType_[size_t(i)], {N_("point"), N_("directional"), N_("spot")}, 0)
                .label(label[kLightType])
                .group(g)
                .visibleWhen(on)
                .help("the slide's « type de source lumineuse »: point, directional or spot");
            p.addVec3(n + "position", &l.position, pos[i], -6.0f, 6.0f)
                .label(label[kLightPosition])
                .group(g)
                .visibleWhen(&shown_[size_t(i)].position)
                .help("« position de la source de lumière » (point, spot): d = (position − P) / ‖position − P‖");
            p.addVec3(n + "direction", &l.direction, -pos[i], -6.0f, 6.0f)
                .label(label[kLightDirection])
                .group(g)
                .visibleWhen(&shown_[size_t(i)].direction)
                .help(
                    "« direction de la lumière », where it travels (directional; a spot's axis); d, towards the "
                    "source, = −direction / ‖direction‖");
            p.addColor(n + "I_a", &l.ambient, glm::vec3(i == 0 ? 1.0f : 0.0f))
                .label(label[kLightIa])
                .group(g)
                .visibleWhen(on)
                .help("the light's ambient colour (« couleur intrinsèque de la lumière »)");
            p.addColor(n + "I_d", &l.diffuse, tint[i])
                .label(label[kLightId])
                .group(g)
                .visibleWhen(on)
                .help("the light's diffuse colour");
            p.addColor(n + "I_s", &l.specular, tint[i])
                .label(label[kLightIs])
                .group(g)
                .visibleWhen(on)
                .help("the light's specular colour");
            p.addFloat(n + "cutoff", &l.spotCutoffDeg, 20.0f, 0.0f, 90.0f)
                .unit("°")
                .label(label[kLightCutoff])
                .group(g)
                .visibleWhen(&shown_[size_t(i)].spot)
                .help("spot: half-angle of the cone");
            p.addFloat(n + "exponent", &l.spotExponent, 8.0f, 0.0f, 128.0f)
                .label(label[kLightExponent])
                .group(g)
                .visibleWhen(&shown_[size_t(i)].spot)
                .help("spot: falloff (cos θ)^exponent");
        }
        p.addBool("ambient", &options_.ambient, true).group(N_("Terms"));
        p.addBool("diffuse", &options_.diffuse, true).group(N_("Terms"));
        p.addBool("specular", &options_.specular, true).group(N_("Terms"));
        p.addBool("emitted", &options_.emitted, false).group(N_("Terms"));
        p.addEnum("specular_model", &specularModel_, {N_("phong"), N_("blinn-phong")}, 0)
            .group(N_("Terms"))
            .help("(v • r)^α or (n • h)^α");
        p.addBool("clamp_n_dot_d", &options_.clampNDotD, true)
            .group(N_("Implicit"))
            .help("max(0, n • d): off, light subtracts on the dark side");
        p.addBool("specular_guard", &options_.specularBehindGuard, true)
            .group(N_("Implicit"))
            .help("no highlight when n • d ≤ 0");
        p.addBool("clamp_final", &options_.clampFinal, true).group(N_("Implicit")).help("C_f clamped to [0, 1]");
        p.addBool("show_saturation", &showSaturation_, false)
            .group(N_("Implicit"))
            .help("hatch pixels whose C_f leaves [0, 1]");
        p.addBool("show_light", &showLight_, true).help("the light gizmos: point, arrow, cone");
        useProbe({.withSwitch = true});  // probe, probe_x, probe_y: the framework's, fractions of the scene view
    }

    void init() override {
        for (const geometry::MeshData& m : {geometry::makeSphere(32, 16), geometry::makeTorus(1.0f, 0.4f, 48, 20),
                                            geometry::makePlane(), geometry::makeCube(), geometry::makeKnot()}) {
            meshes_.emplace_back(m);
            tessellation_.push_back(geometry::tessellation(m));
        }
    }

    // The object's matrices: derived once per change.
    void paramsChanged() override {
        model_ = model();
        normalMatrix_ = math::course().inverseTranspose(model_);
    }

    void render(const Frame& f) override {
        syncLights();
        for (int panel = view_ == 0 ? 3 : 0; panel < 4; ++panel) {
            const Pane pane = paneOf(f, panel);
            drawObject(pane, panelOptions(panel), f, false);
            if (showLight_) drawLightGizmos();
            if (view_ == 1) gizmos().label({0.0f, 1.35f, 0.0f}, _(kPanelNames[panel]));
            gizmos().flush(f.view, pane.proj, pane.viewport, f.framebuffer);
        }
    }

    // The framework's probe, a click or --probe X,Y: the pixel's colour read back, then the
    // surface there (n, d, v, r drawn at it) and every term with today's numbers.
    ProbeReadout measureProbe(const ProbeSample& s, const Frame& f) override {
        probe_ = measure(s, f);
        if (probe_.hit && s.shown) flushProbeArrows(f);
        std::string text = readout(probe_, material_, lights_, view_ == 1);
        json::Value values = probeJson(probe_, view_ == 1, text);
        return {std::move(text), std::move(values)};
    }

    // The panel and --report (keys in docs/05_lighting.md): the model's inputs, the model
    // section in the slides' words, and the probe's record while it is measured (its switch on,
    // or --probe X,Y).
    void describe(panel::Record& r) const override {
        r.value("material.C_a", material_.ambient);
        r.value("material.C_d", material_.diffuse);
        r.value("material.C_s", material_.specular);
        r.value("material.C_e", material_.emitted);
        r.value("material.alpha", material_.shininess);
        json::Value lights = json::Value::array();
        for (int i = 0; i < lightCount_; ++i) {
            const math::Light& l = lights_[size_t(i)];
            json::Value& light = lights.push(json::Value::object());
            light["type"] = kTypeNames[int(l.type)];
            light["position"] = l.position;
            light["direction"] = l.direction;  // where the light travels (kept under its old key)
            // The slide's d, towards the source: the same everywhere for a directional light only.
            light["d"] = l.type == math::LightType::Directional ? json::Value(math::lightDirAt(l, glm::vec3(0.0f)))
                                                                : json::Value();
            light["I_a"] = l.ambient;
            light["I_d"] = l.diffuse;
            light["I_s"] = l.specular;
        }
        r.value("lights", std::move(lights));
        r.value("specular_model", options_.specularModel == math::SpecularModel::Phong ? "phong" : "blinn-phong");
        r.value("mesh", tessellation_[size_t(object_)]);
        const std::vector<PanelLine> lines =
            modelLines(material_, std::span(lights_).first(size_t(lightCount_)), options_);
        r.value("panel_lines", linesJson(lines));
        describeLines(lines, r);
        if (!options_.clampNDotD)
            r.warning("no_clamp",
                      _("n • d not clamped: where n • d < 0 the diffuse term is negative and subtracts light."));
        if (!options_.specularBehindGuard)
            r.warning("no_guard", _("No behind-guard: a highlight can appear where the light is behind the surface."));
        if (!options_.clampFinal)
            r.note("no_final_clamp",
                   _("C_f not clamped: the 8-bit framebuffer clamps it anyway; show_saturation marks where."));
        r.heading("probe_heading", _("Pixel probe"));
        const ProbeReadout* probe = probeReadout();
        if (!probe)
            r.note("probe_hint", _("Click a pixel of the object to see every term there with today's numbers."));
        else if (!probe_.hit) {
            r.note("probe_miss", _("The probed pixel shows no object."));
            r.value("probe", probe->values);
        } else r.readout("probe", probe->text, probe->values);
    }

private:
    // The light types from their enum parameters, and which light widgets the panel shows.
    // Called by render(), not by paramsChanged(): the two frames that settle ImGui's layout
    // offscreen draw the panel before the first render, with the types not yet copied, and the
    // panel's scrollbar in today's pictures was laid out after them (syncing them there moves it).
    void syncLights() {
        for (int i = 0; i < math::kMaxLights; ++i) {
            const auto type = lights_[size_t(i)].type = math::LightType(lightType_[size_t(i)]);
            ShownWidgets& w = shown_[size_t(i)];
            w.on = i < lightCount_;
            w.position = w.on && type != math::LightType::Directional;
            w.direction = w.on && type != math::LightType::Point;
            w.spot = w.on && type == math::LightType::Spot;
        }
        options_.specularModel = math::SpecularModel(specularModel_);
    }

    // Four panels in a 2x2 grid (panel 0 top-left), or the whole scene area.
    Pane paneOf(const Frame& f, int panel) const { return view_ == 0 ? f.whole() : f.pane(2, 2, panel); }

    // Panels 0–2 show one term alone (the user's clamp and model choices kept); 3 is the final colour.
    math::LightingOptions panelOptions(int panel) const {
        math::LightingOptions o = options_;
        if (panel == 3) return o;
        o.ambient = panel == 0;
        o.diffuse = panel == 1;
        o.specular = panel == 2;
        o.emitted = false;
        return o;
    }

    glm::mat4 model() const {
        if (object_ == 2) return glm::scale(glm::mat4(1.0f), glm::vec3(1.6f));  // plane: 3.2 wide
        if (object_ == 3) return glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(1.3f)), 0.5f, glm::vec3(0, 1, 0));
        return glm::mat4(1.0f);
    }

    // The scene program's variant for today's lights (gl::lightingDefines), with the probe's
    // extra outputs only when rendering into its float targets.
    void drawObject(const Pane& pane, const math::LightingOptions& o, const Frame& f, bool probeTargets) {
        glViewport(pane.viewport.x, pane.viewport.y, pane.viewport.z, pane.viewport.w);
        glEnable(GL_DEPTH_TEST);  // also called between gizmo flushes (the probe's second pass)
        glDisable(GL_CULL_FACE);
        const std::span<const math::Light> lights = std::span(lights_).first(size_t(lightCount_));
        gl::Program& scene =
            loadProgram("lighting.vert", "lighting.frag",
                        gl::lightingDefines(lights, o) + (probeTargets ? "#define PROBE_OUTPUTS 1\n" : "") +
                            (showSaturation_ ? "#define SHOW_SATURATION 1\n" : ""));
        scene.use();
        scene.set("model", model_);
        scene.set("normalMatrix", normalMatrix_);
        scene.set("view", f.view);
        scene.set("proj", pane.proj);
        scene.set("eyePos", camera.eye());
        gl::setLightingUniforms(scene, material_, lights, o);
        meshes_[size_t(object_)].draw();
    }

    void drawLightGizmos() {
        for (int i = 0; i < lightCount_; ++i)
            gl::drawLight(gizmos(), lights_[size_t(i)], glm::clamp(lights_[size_t(i)].diffuse, 0.25f, 1.0f));
    }

    // The colour the framework read at the pixel, then the surface's world position and normal
    // there (rendered into float targets), and the C++ model evaluated at that point.
    Probe measure(const ProbeSample& s, const Frame& f) {
        Probe pr;
        pr.pixel = s.pixel;
        pr.rendered = s.color;
        for (int k = view_ == 0 ? 3 : 0; k < 4; ++k)
            if (paneOf(f, k).contains(s.pixel)) pr.panel = k;
        pr.options = panelOptions(pr.panel);
        surfaceProbe_.begin(f.framebuffer, Pane::toGl(s.pixel, f.framebuffer));  // the same program, into float targets
        drawObject(paneOf(f, pr.panel), pr.options, f, true);
        const gl::SurfaceSample sample = surfaceProbe_.end();
        glViewport(f.viewport.x, f.viewport.y, f.viewport.z, f.viewport.w);
        pr.hit = sample.hit;
        if (!pr.hit) return pr;
        pr.point.position = sample.position;
        pr.point.normal = sample.normal;
        pr.point.viewDir = math::viewDirTowards(camera.eye(), pr.point.position);
        pr.result = math::shade(material_, std::span(lights_).first(size_t(lightCount_)), pr.point, pr.options);
        return pr;
    }

    // n, d, v, r (and h, the spot's cone, C_af from the course's table) at the probed point, drawn over the object (its
    // depth cleared in this panel) so
    // that no arrow hides inside it.
    void flushProbeArrows(const Frame& f) {
        drawProbeArrows(gizmos(), probe_);
        drawProbeCourseTerms(gizmos(), probe_, std::span(lights_).first(size_t(lightCount_)));
        const Pane pane = paneOf(f, probe_.panel);
        gl::clearViewport(pane.viewport, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        gizmos().flush(f.view, pane.proj, pane.viewport, f.framebuffer);
    }

    struct ShownWidgets {
        bool on = true, position = true, direction = true, spot = true;
    };
    std::array<ShownWidgets, math::kMaxLights> shown_{};
    math::Material material_;
    std::array<math::Light, math::kMaxLights> lights_{};
    std::array<int, math::kMaxLights> lightType_{};
    math::LightingOptions options_;
    glm::mat4 model_{1.0f};
    glm::mat3 normalMatrix_{1.0f};  // the normals' matrix: the inverse transpose of model_
    int view_ = 0, object_ = 0, lightCount_ = 1, specularModel_ = 0;
    bool showSaturation_ = false, showLight_ = true;
    Probe probe_;                            // the last measured pixel's (measureProbe)
    std::vector<json::Value> tessellation_;  // per object
    std::vector<gl::Mesh> meshes_;
    gl::SurfaceProbe surfaceProbe_;
};

MATHSYNTH_DEMO(Lighting, "lighting", N_("The illumination model"), "3.1–3.2", "05_lighting",
               N_("C_f = C_a·I_a + C_d·I_d·(n • d) + C_s·I_s·(v • r)^α, term by term, with a pixel probe"))
