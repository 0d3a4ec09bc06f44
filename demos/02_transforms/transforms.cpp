/*******************************************************************************************
 *  mathsynth — 1.2 Transformations                                    course chapter 1.2
 *  (slides "Appliquer une transformation", "Les translations", "Les rotations",
 *   "Les homothéties")
 *
 *  q = M·p,  M = S1·S2·…·Sn
 *  T      = [1 0 0 t_x; 0 1 0 t_y; 0 0 1 t_z; 0 0 0 1],   t = (t_x, t_y, t_z)'
 *  M      = [R_3×3 0_3×1; 0_1×3 1],   (O, i, j, k)
 *  R_i(α) = [1 0 0 0; 0 cos α −sin α 0; 0 sin α cos α 0; 0 0 0 1]
 *  R_j(β) = [cos β 0 sin β 0; 0 1 0 0; −sin β 0 cos β 0; 0 0 0 1]
 *  R_k(γ) = [cos γ −sin γ 0 0; sin γ cos γ 0 0; 0 0 1 0; 0 0 0 1]
 *  H      = [h_x 0 0 0; 0 h_y 0 0; 0 0 h_z 0; 0 0 0 1]
 *  n' = M^-T·n
 *
 *  The steps are written as composed: Sn acts on p first. A rotation is M = [R_3×3 0; 0 1];
 *  α turns about i, β about j, γ about k. H with h_x = h_y = h_z is a homothety, otherwise an
 *  anisotropic dilation.
 *
 *  Scene: an F-shaped object (coloured faces: +x red, +y green, +z blue, darker on the
 *  opposite faces) under M, with its own axes i', j', k'; world axes and grid; the probe p
 *  and its path through every step to q. "ghost" adds the same F under the reversed product.
 *  Controls: the step list in the panel (+ adds, arrows reorder, × removes), sliders for
 *  the steps in use (steps of one kind share theirs), "uniform" links h_x = h_y = h_z,
 *  "highlight" marks the entries of M a slider changes; PageUp/PageDown step through presets.
 *  Normals: a face's normal n maps by the inverse transpose M^-T·n (the shader uses the
 *  cofactor, det·M^-T, defined even when det M = 0), not by M·n: "normals" draws both
 *  on the top bar's top face under M = H·R_k — only M^-T·n stays perpendicular to it.
 *  Presets: translation, rotation-i, rotation-j, rotation-k, homothety, dilation, mirror,
 *           trs-vs-srt, rotate-then-translate, normals
 ********************************************************************************************/
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "core/language.hpp"
#include "geometry/tessellation.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "math/course.hpp"
#include "math/homogeneous.hpp"
#include "transforms.hpp"
#include "ui/math_names.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using namespace ms::transforms;
using math::Step;
using ui::num;
using ui::tuple;
using i18n::format;
using i18n::tr;

namespace {
constexpr glm::vec3 kLightDir{0.4f, 0.8f, 0.45f};   // d, towards the light (normalised when set)
constexpr float kGhostOpacity = 0.45f;
constexpr float kOriginalOpacity = 0.2f;            // the F before M: where p sits
constexpr glm::vec3 kColorGhost{0.75f, 0.8f, 1.0f};
}  // namespace

class Transforms final : public Demo {
public:
    Transforms() { camera = {.yawDeg = 28.0f, .pitchDeg = 22.0f, .distance = 10.5f, .target = {0.6f, 1.0f, 0.0f}}; }

    void declareParams(Params& p) override {
        for (int i = 0; i < kMaxSteps; ++i)
            p.addEnum("step" + std::to_string(i + 1), &slots_[size_t(i)], kSlotNames,
                      i == 0 ? kSlotT : i == 1 ? kSlotRk : i == 2 ? kSlotH : kEmpty)
                .hidden().help("a step of M = S1·S2·…·S5, S1 written first (- for none)");
        slider(kSlotT, p.addFloat("t_x", &t_.x, 1.5f, -4.0f, 4.0f)).group("T")
            .help("translation along i, t = (t_x, t_y, t_z)'");
        slider(kSlotT, p.addFloat("t_y", &t_.y, 0.0f, -4.0f, 4.0f)).group("T")
            .help("translation along j, t = (t_x, t_y, t_z)'");
        slider(kSlotT, p.addFloat("t_z", &t_.z, 0.5f, -4.0f, 4.0f)).group("T")
            .help("translation along k, t = (t_x, t_y, t_z)'");
        slider(kSlotRi, p.addFloat("alpha", &alphaDeg_, 0.0f, -180.0f, 180.0f)).label("α (about i)").unit("°");
        slider(kSlotRj, p.addFloat("beta", &betaDeg_, 0.0f, -180.0f, 180.0f)).label("β (about j)").unit("°");
        slider(kSlotRk, p.addFloat("gamma", &gammaDeg_, 30.0f, -180.0f, 180.0f)).label("γ (about k)").unit("°");
        p.addBool("uniform", &uniform_, true).help("link h_x = h_y = h_z (a homothety)").visibleWhen(&d_.used[kSlotH]);
        slider(kSlotH, p.addFloat("h_x", &h_.x, 1.2f, -3.0f, 3.0f)).group("H")
            .help("factor along i (slide \"Les homothéties\")");
        slider(kSlotH, p.addFloat("h_y", &h_.y, 1.2f, -3.0f, 3.0f)).group("H").visibleWhen(&d_.showHyz)
            .help("factor along j (slide \"Les homothéties\")");
        slider(kSlotH, p.addFloat("h_z", &h_.z, 1.2f, -3.0f, 3.0f)).group("H").visibleWhen(&d_.showHyz)
            .help("factor along k (slide \"Les homothéties\")");
        p.addBool("ghost", &ghost_, false).help("the same F under the steps in reverse order");
        p.addBool("original", &original_, true).help("a faint F where it stands before M (M = I)");
        p.addVec3("p", &probeP_, {1.4f, 2.0f, 0.4f}, -3.0f, 3.0f).help("probe vertex, object coordinates (w = 1)");
        p.addBool("normals", &normals_, false).help("the top face's normal mapped by M^-T (right) and by M (wrong)");
        p.addEnum("highlight", &highlightWhich_,
                  {N_("dragged"), N_("t"), N_("alpha"), N_("beta"), N_("gamma"), N_("h")}, 0)
            .help("entries of M to highlight: those the dragged slider (or this one) changes");
    }

    void init() override {
        object_ = &loadProgram("transforms.vert", "transforms.frag");
        const geometry::MeshData letter = makeLetterF();
        letterF_.upload(letter);
        mesh_ = geometry::tessellation(letter);
    }

    // Everything the scene, the panel and --report show, derived once per change (State).
    void paramsChanged() override { sync(); }

    void render(const Frame& f) override {
        const State& d = d_;
        gizmos().grid(6, 1.0f);
        gizmos().axes({0, 0, 0}, 3.0f);
        drawObjectAxes(gizmos(), d.M);
        drawProbePath(gizmos(), d.trace);
        if (normals_) drawNormals(gizmos(), d.M, d.normals);
        drawRotationArcs(gizmos(), d.steps);
        if (d.used[kSlotH])
            gizmos().label(d.origin - glm::vec3(0, 0.35f, 0), format(_("H: {1}"), {scaleText()}), kColorArc);
        if (ghost_) gizmos().label(d.ghostLabelAt, format(_("ghost: {1}"), {d.ghostProduct}), kColorGhost);
        gizmos().flush(f.view, f.proj, f.viewport, f.framebuffer);  // opaque gizmos first, then the F
        drawLetter(f, d.M, d.cofactor, 1.0f);
        if (original_) drawLetter(f, glm::mat4(1.0f), d.originalCofactor, kOriginalOpacity);
        if (ghost_) drawLetter(f, d.ghostM, d.ghostCofactor, kGhostOpacity);
    }

    // The panel and --report (keys in docs/02_transforms.md): one record, from the derived state.
    void describe(panel::Record& r) const override {
        const State& d = d_;
        r.heading("composition", _("Composition M = S1·S2·…·Sn"));
        r.note("order", _("Sn acts on p first, S1 last."));
        describeStepList(r, slots_, d);
        r.formula("product", "M = " + d.product, d.product);
        const unsigned mask = d.masks[size_t(highlightedParam())];
        r.matrix("M", "M", d.M, mask);
        r.value("det_M", d.detM);
        if (mask)
            r.note("highlighted", format(_("Highlighted: the entries of M that the {1} slider changes."),
                                         {highlightName(highlightedParam())}));
        if (d.used[kSlotH]) describeScale(r);
        if (ghost_) {
            r.formula("ghost.product", format(_("ghost: M' = {1}"), {d.ghostProduct}), d.ghostProduct);
            r.matrix("ghost.M", "M'", d.ghostM);
            r.value("ghost.max_difference", d.ghostDifference);
            if (d.ghostDifference > 1e-4f)
                r.warning("ghost_differs", format(_("M ≠ M' (largest gap {1}): the order of the steps matters"),
                                                  {num(d.ghostDifference)}));
            else r.note("ghost_commutes", _("M = M': these steps commute, the ghost hides under the F."));
        }

        r.heading("probe", _("Probe: q = M·p, one step at a time"));
        json::Value trace = json::Value::array();
        for (const glm::vec4& p : d.trace) trace.push(p);
        r.value("trace", std::move(trace));
        r.formula("p", "p = " + tuple(d.trace.front()), d.trace.front());
        if (d.steps.empty()) r.formula("q", "q = I·p = p", d.trace.back());
        for (size_t k = 1; k < d.trace.size(); ++k) {  // the k-th step to act is S(n+1-k)
            const std::string line =
                d.symbols[d.steps.size() - k] + " · " + tuple(d.trace[k - 1]) + " = " + tuple(d.trace[k]);
            if (k + 1 == d.trace.size()) r.formula("q", "q = " + line, d.trace.back());
            else r.formula("trace_" + std::to_string(k), line);
        }

        if (normals_) {
            const NormalsReadout& n = d.normals;
            r.heading("normals_heading", _("Normals: n = (0, 1, 0), tangent t = (1, 0, 0)"));
            r.note("normals_beyond", _("Beyond the slides of chapter 1.2: how a normal follows M."));
            const std::string angle = _(", angle to M·t {1}°");
            r.formula("normals.inverse_transpose_n",
                      "M^-T·n = " + tuple(n.right) + format(angle, {num(n.rightAngleDeg, 1)}), n.right);
            r.formula("normals.M_n", "M·n = " + tuple(n.wrong) + format(angle, {num(n.wrongAngleDeg, 1)}), n.wrong);
            r.value("normals.inverse_transpose_angle_deg", n.rightAngleDeg);
            r.value("normals.M_n_angle_deg", n.wrongAngleDeg);
        }
        describeSlideMatrices(r, d);
        r.value("mesh", mesh_);
    }

private:
    // A slider of a kind of step: shown while M has a step of that kind, highlighted with it.
    Param& slider(int kind, Param& q) {
        sliders_[size_t(kind)].push_back(&q);
        return q.visibleWhen(&d_.used[size_t(kind)]);
    }

    // Derived state, from the parameters only; the steps' sliders write h_y = h_z = h_x.
    void sync() {
        State& d = d_;
        slots_ = compacted(slots_);
        if (uniform_) h_.y = h_.z = h_.x;  // one factor for the three: h_x = h_y = h_z
        d.used.fill(false);
        d.steps.clear();
        for (int s : slots_)
            if (s != kEmpty) {
                d.used[size_t(s)] = true;
                d.steps.push_back(stepOfKind(s));
            }
        d.showHyz = d.used[kSlotH] && !uniform_;
        d.kindsUsed = int(std::count(d.used.begin(), d.used.end(), true));
        d.symbols.clear();
        d.stepMatrices.clear();
        for (const Step& s : d.steps) {
            d.symbols.push_back(math::stepSymbol(s));
            d.stepMatrices.push_back(math::stepMatrixInCourse(s));
        }
        for (int kind = kSlotT; kind < kSlotCount; ++kind) {
            const Step s = stepOfKind(kind);
            d.kindSymbols[size_t(kind)] = math::stepSymbol(s);
            d.kindMatrices[size_t(kind)] = math::stepMatrixInCourse(s);
        }
        const std::vector<Step> ghostSteps = math::reversed(d.steps);
        d.product = math::productLabel(d.steps);
        d.ghostProduct = math::productLabel(ghostSteps);
        d.M = math::course().compose(d.steps);
        d.ghostM = math::course().compose(ghostSteps);
        d.cofactor = math::cofactor(glm::mat3(d.M));
        d.ghostCofactor = math::cofactor(glm::mat3(d.ghostM));
        d.originalCofactor = math::cofactor(glm::mat3(1.0f));
        d.detM = glm::determinant(d.M);
        d.ghostDifference = math::maxAbsDifference(d.M, d.ghostM);
        d.trace = math::applyStepByStepInCourse(d.steps, glm::vec4(probeP_, 1.0f));
        d.origin = glm::vec3(math::apply(d.M, {0, 0, 0, 1}));
        d.ghostLabelAt = glm::vec3(math::apply(d.ghostM, {1.4f, 2.3f, 0.2f, 1.0f}));
        d.scale = math::classifyScale(h_);
        if (normals_) d.normals = normalsReadout(d.M);
        for (int kind = kEmpty; kind < kSlotCount; ++kind) d.masks[size_t(kind)] = changedMask(kind);
    }

    Step stepOfKind(int kind) const { return stepOfKind(kind, t_, {alphaDeg_, betaDeg_, gammaDeg_}, h_); }
    static Step stepOfKind(int kind, const glm::vec3& t, const glm::vec3& anglesDeg, const glm::vec3& h) {
        switch (kind) {
            case kSlotT: return math::translationStep(t);
            case kSlotRi: return math::rotationStep(math::Axis::I, anglesDeg.x);
            case kSlotRj: return math::rotationStep(math::Axis::J, anglesDeg.y);
            case kSlotRk: return math::rotationStep(math::Axis::K, anglesDeg.z);
            default: return math::scaleStep(h);
        }
    }

    // The slot kind whose values are highlighted (kEmpty: none): the "highlight" choice, else the
    // slider being dragged. The choices t, alpha, beta, gamma, h follow the slot order.
    int highlightedParam() const {
        if (highlightWhich_ > 0) return highlightWhich_;
        for (int k = kSlotT; k < kSlotCount; ++k)
            for (const Param* q : sliders_[size_t(k)])
                if (q->isActive()) return k;
        return kEmpty;
    }
    static std::string highlightName(int which) {
        const char* names[] = {"", "t", "α", "β", "γ", "h"};
        return names[which];
    }

    // The cells of M that move when the slider(s) of `which` move: M against M with them nudged.
    unsigned changedMask(int which) const {
        if (which == kEmpty) return 0;
        glm::vec3 t = t_, angles{alphaDeg_, betaDeg_, gammaDeg_}, h = h_;
        if (which == kSlotT) t += glm::vec3(0.37f, 0.41f, 0.43f);
        if (which >= kSlotRi && which <= kSlotRk) angles[which - kSlotRi] += 11.0f;
        if (which == kSlotH) h += uniform_ ? glm::vec3(0.3f) : glm::vec3(0.3f, 0.35f, 0.4f);
        std::vector<Step> nudged;
        for (int s : slots_)
            if (s != kEmpty) nudged.push_back(stepOfKind(s, t, angles, h));
        const math::CellMask cells = math::changedCells(d_.M, math::course().compose(nudged), 1e-5f);
        unsigned bits = 0;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                if (cells[size_t(r)][size_t(c)]) bits |= 1u << (r * 4 + c);
        return bits;
    }

    // The slide's remark in a few words, for the scene.
    std::string scaleText() const {
        const math::ScaleClass& c = d_.scale;
        return std::string(tr(ui::scaleKindName(c.kind))) +
               (c.flattens ? _(", flattened (det = 0)") : c.mirror ? _(", a mirror (det < 0)") : "");
    }

    // The slide's remark, and the cases it does not mention: values.scale.
    void describeScale(panel::Record& r) const {
        const math::ScaleClass& c = d_.scale;
        r.formula("scale.h",
                  format(_("H: h = {1}"), {tuple(h_)}) + " → " + tr(ui::scaleKindName(c.kind)) +
                      (c.kind == math::ScaleKind::Homothety ? " (h_x = h_y = h_z)" : _(" (the h's differ)")),
                  h_);
        r.value("scale.kind", ui::scaleKindName(c.kind));
        r.value("scale.determinant", c.determinant);
        r.value("scale.mirror", c.mirror);
        r.value("scale.flattens", c.flattens);
        if (c.flattens)
            r.warning("scale_flattens", _("A factor is 0: det H = 0, space is flattened and H has no inverse."));
        else if (c.mirror)
            r.warning("scale_mirror",
                      format(_("det H = {1} < 0: a mirror, the F reads backwards."), {num(c.determinant)}));
        else if (c.identity) r.note("scale_identity", _("h = (1, 1, 1): H is the identity."));
    }

    void drawLetter(const Frame& f, const glm::mat4& model, const glm::mat3& cofactor, float opacity) {
        glViewport(f.viewport.x, f.viewport.y, f.viewport.z, f.viewport.w);
        const gl::Blend blend(opacity < 1.0f, gl::Blend::Mode::Alpha, false);  // a ghost: seen through, hiding nothing
        object_->use();
        object_->set("model", model);
        object_->set("cofactor", cofactor);
        object_->set("view", f.view);
        object_->set("proj", f.proj);
        object_->set("lightDir", glm::normalize(kLightDir));
        object_->set("opacity", opacity);
        letterF_.draw();
    }

    // Parameters
    Slots slots_{};
    glm::vec3 t_{0.0f}, h_{1.0f}, probeP_{0.0f};
    float alphaDeg_ = 0.0f, betaDeg_ = 0.0f, gammaDeg_ = 0.0f;
    bool uniform_ = true, ghost_ = false, original_ = true, normals_ = false;
    int highlightWhich_ = 0;
    State d_;
    json::Value mesh_;  // the F's tessellation (init)
    // GL
    gl::Program* object_ = nullptr;
    gl::Mesh letterF_;
    std::array<std::vector<const Param*>, kSlotCount> sliders_;  // per kind of step: the handles "highlight" follows
};

MATHSYNTH_DEMO(Transforms, "transforms", N_("Transformations"), "1.2", "02_transforms",
               N_("Translation, elementary rotations, homothety and dilation; their composition and its order"))
