/*******************************************************************************************
 *  mathsynth — 1.2 Transformations                                    course chapter 1.2
 *  (slides "Appliquer une transformation", "Les translations", "Les rotations",
 *   "Les homothéties")
 *
 *  q = M·p,  M = S1·S2·…·Sn          the steps as written; Sn acts on p first
 *  T      = [1 0 0 t_x; 0 1 0 t_y; 0 0 1 t_z; 0 0 0 1]
 *  R_i(α) = [1 0 0 0; 0 cos α −sin α 0; 0 sin α cos α 0; 0 0 0 1]
 *  R_j(β) = [cos β 0 sin β 0; 0 1 0 0; −sin β 0 cos β 0; 0 0 0 1]
 *  R_k(γ) = [cos γ −sin γ 0 0; sin γ cos γ 0 0; 0 0 1 0; 0 0 0 1]
 *  H      = [h_x 0 0 0; 0 h_y 0 0; 0 0 h_z 0; 0 0 0 1]
 *           h_x = h_y = h_z: homothety, otherwise anisotropic dilation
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
#include <cmath>
#include <imgui.h>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "exercise/slots.hpp"
#include "geometry/gizmos.hpp"
#include "geometry/mesh_data.hpp"
#include "geometry/tessellation.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "math/homogeneous.hpp"
#include "math/transforms.hpp"
#include "ui/language.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using math::Step;
using math::StepKind;
using ui::num;
using i18n::format;
using i18n::tr;

namespace {
constexpr int kMaxSteps = 5;
// What a slot of the step list holds (the order of kSlotNames).
enum Slot { kEmpty, kSlotT, kSlotRi, kSlotRj, kSlotRk, kSlotH, kSlotCount };
const std::vector<std::string> kSlotNames = {"-", "T", "Ri", "Rj", "Rk", "H"};
const char* const kAddLabels[] = {"", "+ T", "+ R_i", "+ R_j", "+ R_k", "+ H"};
constexpr glm::vec3 kColorP{1.0f, 0.85f, 0.2f};     // the probe p and its path
constexpr glm::vec3 kColorQ{0.35f, 1.0f, 0.4f};     // q = M·p
constexpr glm::vec3 kLightDir{0.4f, 0.8f, 0.45f};   // d, towards the light (normalised when set)
constexpr float kGhostOpacity = 0.45f;
constexpr float kOriginalOpacity = 0.2f;            // the F before M: where p sits
constexpr float kAxisLength = 2.4f;                 // i', j', k' drawn past the F's size
constexpr float kArcRadius = 1.3f;                  // the arcs that show α, β, γ
constexpr glm::vec3 kColorArc{1.0f, 0.6f, 0.9f};
constexpr glm::vec3 kColorGhost{0.75f, 0.8f, 1.0f};
constexpr glm::vec3 kColorWrong{1.0f, 0.3f, 0.25f};  // M·n, the normal mapped the wrong way

// The letter F from three boxes (min, max corners): no symmetry, so every mirror shows.
geometry::MeshData makeLetterF() {
    const glm::vec3 boxes[3][2] = {{{0.0f, 0.0f, 0.0f}, {0.4f, 2.0f, 0.4f}},   // stem
                                   {{0.4f, 1.6f, 0.0f}, {1.4f, 2.0f, 0.4f}},   // top bar
                                   {{0.4f, 0.8f, 0.0f}, {1.0f, 1.2f, 0.4f}}};  // middle bar
    geometry::MeshData letter;
    for (const auto& box : boxes) {
        geometry::MeshData cube = geometry::makeCube();  // side 1, centred, one colour per face
        // Placed with the chapter's own matrices: T(centre)·H(size).
        const glm::mat4 place = math::product(math::translation(0.5f * (box[0] + box[1])), math::homothety(box[1] - box[0]));
        for (auto& v : cube.vertices) v.position = glm::vec3(math::apply(place, glm::vec4(v.position, 1.0f)));
        letter.append(cube);
    }
    return letter;
}

// The step1..step5 values of a preset whose steps are written "T,Rk,H" (the rest "-").
PresetValues stepValues(const std::string& steps) {
    PresetValues values;
    size_t from = 0;
    for (int i = 0; i < kMaxSteps; ++i) {
        const size_t comma = std::min(steps.find(',', from), steps.size());
        values.push_back({"step" + std::to_string(i + 1), from < steps.size() ? steps.substr(from, comma - from) : "-"});
        from = comma + 1;
    }
    return values;
}

// The slide's symbolic matrices, row by row.
const char* const kSymT[16] = {"1", "0", "0", "t_x", "0", "1", "0", "t_y", "0", "0", "1", "t_z", "0", "0", "0", "1"};
const char* const kSymRi[16] = {"1", "0", "0", "0", "0", "cos α", "−sin α", "0", "0", "sin α", "cos α", "0", "0", "0", "0", "1"};
const char* const kSymRj[16] = {"cos β", "0", "sin β", "0", "0", "1", "0", "0", "−sin β", "0", "cos β", "0", "0", "0", "0", "1"};
const char* const kSymRk[16] = {"cos γ", "−sin γ", "0", "0", "sin γ", "cos γ", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1"};
const char* const kSymH[16] = {"h_x", "0", "0", "0", "0", "h_y", "0", "0", "0", "0", "h_z", "0", "0", "0", "0", "1"};
const char* const* const kSymbolic[] = {nullptr, kSymT, kSymRi, kSymRj, kSymRk, kSymH};
}  // namespace

class Transforms final : public Demo {
public:
    Transforms() { camera = {.yawDeg = 28.0f, .pitchDeg = 22.0f, .distance = 10.5f, .target = {0.6f, 1.0f, 0.0f}}; }

    void declareParams(Params& p) override {
        for (int i = 0; i < kMaxSteps; ++i)
            p.addEnum("step" + std::to_string(i + 1), &slots_[size_t(i)], kSlotNames, i == 0 ? kSlotT : i == 1 ? kSlotRk : i == 2 ? kSlotH : kEmpty)
                .hidden().help("a step of M = S1·S2·…·S5, S1 written first (- for none)");
        sliders_.t_x = &p.addFloat("t_x", &t_.x, 1.5f, -4.0f, 4.0f).group("T").help("translation along i, t = (t_x, t_y, t_z)'").visibleWhen(&used_[kSlotT]);
        sliders_.t_y = &p.addFloat("t_y", &t_.y, 0.0f, -4.0f, 4.0f).group("T").help("translation along j, t = (t_x, t_y, t_z)'").visibleWhen(&used_[kSlotT]);
        sliders_.t_z = &p.addFloat("t_z", &t_.z, 0.5f, -4.0f, 4.0f).group("T").help("translation along k, t = (t_x, t_y, t_z)'").visibleWhen(&used_[kSlotT]);
        sliders_.alpha = &p.addFloat("alpha", &alphaDeg_, 0.0f, -180.0f, 180.0f).label("α (about i)").unit("°").visibleWhen(&used_[kSlotRi]);
        sliders_.beta = &p.addFloat("beta", &betaDeg_, 0.0f, -180.0f, 180.0f).label("β (about j)").unit("°").visibleWhen(&used_[kSlotRj]);
        sliders_.gamma = &p.addFloat("gamma", &gammaDeg_, 30.0f, -180.0f, 180.0f).label("γ (about k)").unit("°").visibleWhen(&used_[kSlotRk]);
        p.addBool("uniform", &uniform_, true).help("link h_x = h_y = h_z (a homothety)").visibleWhen(&used_[kSlotH]);
        sliders_.h_x = &p.addFloat("h_x", &h_.x, 1.2f, -3.0f, 3.0f).group("H").help("factor along i (slide \"Les homothéties\")").visibleWhen(&used_[kSlotH]);
        sliders_.h_y = &p.addFloat("h_y", &h_.y, 1.2f, -3.0f, 3.0f).group("H").help("factor along j (slide \"Les homothéties\")").visibleWhen(&showHyz_);
        sliders_.h_z = &p.addFloat("h_z", &h_.z, 1.2f, -3.0f, 3.0f).group("H").help("factor along k (slide \"Les homothéties\")").visibleWhen(&showHyz_);
        p.addBool("ghost", &ghost_, false).help("the same F under the steps in reverse order");
        p.addBool("original", &original_, true).help("a faint F where it stands before M (M = I)");
        p.addVec3("p", &probeP_, {1.4f, 2.0f, 0.4f}, -3.0f, 3.0f).help("probe vertex, object coordinates (w = 1)");
        p.addBool("normals", &normals_, false).help("the top face's normal mapped by M^-T (right) and by M (wrong)");
        p.addEnum("highlight", &highlightWhich_, {N_("dragged"), N_("t"), N_("alpha"), N_("beta"), N_("gamma"), N_("h")}, 0)
            .help("entries of M to highlight: those the dragged slider (or this one) changes");

        // A preset names its steps in written order ("T,Rk,H"), then the values it changes.
        const auto preset = [&p](const char* name, const char* title, const char* steps, const PresetValues& values) {
            p.addPreset(name, title, combine(values, stepValues(steps)));
        };
        const PresetValues ghostView = {{"ghost", "true"}, {"original", "false"}, {"camera_target", "-0.5,1.2,0"}, {"camera_distance", "10"}};
        preset("translation", N_("Translation by t: q = p + t"), "T", {{"t_x", "2"}, {"t_y", "0.5"}, {"t_z", "-1"}, {"highlight", "t"}});
        preset("rotation-i", N_("Rotation α = 40° about i"), "Ri",
               {{"alpha", "40"}, {"highlight", "alpha"}, {"camera_yaw", "50"}, {"camera_pitch", "12"},
                {"camera_distance", "8"}, {"camera_target", "0.4,0.9,0.6"}});
        preset("rotation-j", N_("Rotation β = 60° about j"), "Rj", {{"beta", "60"}, {"highlight", "beta"}, {"camera_pitch", "50"}});
        preset("rotation-k", N_("Rotation γ = 60° about k"), "Rk", {{"gamma", "60"}, {"highlight", "gamma"}});
        preset("homothety", N_("Homothety h = 1.5"), "H", {{"h_x", "1.5"}, {"highlight", "h"}});
        preset("dilation", N_("Dilation h = (1.8, 0.6, 1)"), "H",
               {{"uniform", "false"}, {"h_x", "1.8"}, {"h_y", "0.6"}, {"h_z", "1"}, {"highlight", "h"}});
        preset("mirror", N_("Mirror h_x = −1, det H < 0"), "H", {{"uniform", "false"}, {"h_x", "-1"}, {"h_y", "1"}, {"h_z", "1"}});
        preset("trs-vs-srt", N_("T·R·S vs S·R·T (ghost)"), "T,Rk,H",
               combine({{"t_x", "2"}, {"t_z", "0"}, {"gamma", "90"}, {"uniform", "false"}, {"h_x", "1.5"}, {"h_y", "0.75"}, {"h_z", "1"}},
                       ghostView));
        preset("rotate-then-translate", N_("T·R_k vs R_k·T (ghost)"), "T,Rk", combine({{"t_x", "2"}, {"t_z", "0"}, {"gamma", "90"}}, ghostView));
        preset("normals", N_("Normals: M^-T·n, not M·n"), "H,Rk",
               {{"gamma", "45"}, {"uniform", "false"}, {"h_x", "2"}, {"h_y", "0.5"}, {"h_z", "1"}, {"normals", "true"},
                {"original", "false"}, {"camera_yaw", "0"}, {"camera_pitch", "6"}, {"camera_distance", "7"},
                {"camera_target", "-0.6,1.1,0"}});
        // What the class should notice at each step (lecture mode L, --list-presets).
        p.caption("translation", "The translation matrix carries t = (t_x, t_y, t_z) in its last column: every point moves by the same vector, q = p + t.");
        p.caption("rotation-i", "Elementary rotation by α about i: the axis i stays fixed while cos α, −sin α, sin α, cos α fill the (j, k) block.");
        p.caption("rotation-j", "Rotation by β about j: mind the sign, sin β is above the diagonal and −sin β below it, unlike the other two.");
        p.caption("rotation-k", "Rotation by γ about k: the axis k stays fixed and the letter F turns in the (i, j) plane.");
        p.caption("homothety", "h_x = h_y = h_z: a homothety. The object grows by the same factor in every direction and keeps its shape.");
        p.caption("dilation", "h_x, h_y, h_z different: an anisotropic dilation, stretched along i, squashed along j; angles are no longer kept.");
        p.caption("mirror", "A negative h_x mirrors the object: det H < 0, the F reads backwards, the orientation is reversed.");
        p.caption("trs-vs-srt", "The same three matrices in the other order give another object: the matrix product is not commutative, T·R·S ≠ S·R·T.");
        p.caption("rotate-then-translate", "Rotating then translating is not translating then rotating: R_k·T also turns the translation vector t.");
        p.caption("normals", "Under a dilation, M·n is no longer perpendicular to the surface: normals are transformed by M^-T.");
    }

    void init() override {
        object_ = &loadProgram("object.vert", "object.frag");
        const geometry::MeshData letter = makeLetterF();
        letterF_.upload(letter);
        mesh_ = geometry::tessellation(letter);
    }

    void render(const Frame& f) override {
        sync();
        gizmos().grid(6, 1.0f);
        gizmos().axes({0, 0, 0}, 3.0f);
        drawObjectAxes(model_);
        drawProbePath();
        if (normals_) drawNormals();
        drawRotationArcs();
        if (used_[kSlotH]) gizmos().label(glm::vec3(math::apply(model_, {0, 0, 0, 1})) - glm::vec3(0, 0.35f, 0), i18n::format(_("H: {1}"), {scaleText()}), kColorArc);
        if (ghost_) gizmos().label(glm::vec3(math::apply(ghostModel_, {1.4f, 2.3f, 0.2f, 1.0f})),
                                   format(_("ghost: {1}"), {math::productLabel(math::reversed(steps_))}), kColorGhost);
        gizmos().flush(f.view, f.proj, f.viewport, f.framebuffer);  // opaque gizmos first, then the F
        drawLetter(f, model_, 1.0f);
        if (original_) drawLetter(f, glm::mat4(1.0f), kOriginalOpacity);
        if (ghost_) drawLetter(f, ghostModel_, kGhostOpacity);
    }

    void drawUi() override {
        sync();
        ui::heading(_("Composition M = S1·S2·…·Sn"));
        ui::note(_("Sn acts on p first, S1 last."));
        drawStepList();
        ui::formula("M = " + math::productLabel(steps_));
        const unsigned mask = highlightMask();
        ui::matrix("M", model_, mask);
        if (mask) ui::note(format(_("Highlighted: the entries of M that the {1} slider changes."), {highlightName()}));
        if (used_[kSlotH]) drawScaleKind();
        if (ghost_) {
            ui::formula(format(_("ghost: M' = {1}"), {math::productLabel(math::reversed(steps_))}));
            ui::matrix("M'", ghostModel_);
            const float diff = math::maxAbsDifference(model_, ghostModel_);
            if (diff > 1e-4f) ui::warning(format(_("M ≠ M' (largest gap {1}): the order of the steps matters"), {num(diff)}));
            else ui::note(_("M = M': these steps commute, the ghost hides under the F."));
        }

        ui::heading(_("Probe: q = M·p, one step at a time"));
        const std::vector<glm::vec4>& trace = trace_;
        ui::formula("p = " + ui::tuple(trace.front()));
        if (steps_.empty()) ui::formula("q = I·p = p");
        for (size_t k = 1; k < trace.size(); ++k) {
            const Step& s = steps_[steps_.size() - k];
            ui::formula((k + 1 == trace.size() ? "q = " : "") + math::stepSymbol(s) + " · " + ui::tuple(trace[k - 1]) + " = " + ui::tuple(trace[k]));
        }

        if (normals_) drawNormalsUi();

        if (!steps_.empty()) ui::heading(_("The seed's matrices (slides 1.2)"));
        for (int kind = kSlotT; kind < kSlotCount; ++kind) {
            if (!used_[size_t(kind)]) continue;
            const Step& s = stepOfKind(kind);
            const std::string symbol = math::stepSymbol(s);
            ui::matrixSymbolic(symbol.c_str(), kSymbolic[kind], 4, 4);
            // Today's numbers beside the symbols when the panel is wide enough, else below.
            const float numericWidth = 4.0f * ImGui::CalcTextSize("-0.00  ").x + ImGui::GetFontSize();
            const bool beside = ImGui::GetContentRegionAvail().x - ImGui::GetItemRectSize().x > numericWidth;
            if (beside) ImGui::SameLine();
            ui::matrix(beside ? "" : symbol.c_str(), math::stepMatrix(s));
        }
    }

    // --report: what sync() derives and the panel draws (keys in docs/02_transforms.md).
    void report(json::Value& v) override {
        sync();
        json::Value& steps = v["steps"];
        steps = json::Value::array();
        for (const Step& s : steps_) {
            json::Value& step = steps.push(json::Value::object());
            step["symbol"] = math::stepSymbol(s);
            step["matrix"] = math::stepMatrix(s);
        }
        v["product"] = math::productLabel(steps_);
        v["M"] = model_;
        v["det_M"] = glm::determinant(model_);
        json::Value& trace = v["trace"];
        trace = json::Value::array();
        for (const glm::vec4& p : trace_) trace.push(p);
        v["p"] = trace_.front();
        v["q"] = trace_.back();
        if (ghost_) {
            v["ghost"]["product"] = math::productLabel(math::reversed(steps_));
            v["ghost"]["M"] = ghostModel_;
            v["ghost"]["max_difference"] = math::maxAbsDifference(model_, ghostModel_);
        }
        if (used_[kSlotH]) {
            const math::ScaleClass c = math::classifyScale(h_);
            v["scale"]["h"] = h_;
            v["scale"]["kind"] = math::scaleKindName(c.kind);
            v["scale"]["determinant"] = c.determinant;
            v["scale"]["mirror"] = c.mirror;
            v["scale"]["flattens"] = c.flattens;
        }
        if (normals_) {
            const NormalsReadout r = normalsReadout();
            v["normals"]["inverse_transpose_n"] = r.right;
            v["normals"]["M_n"] = r.wrong;
            v["normals"]["inverse_transpose_angle_deg"] = r.rightAngleDeg;
            v["normals"]["M_n_angle_deg"] = r.wrongAngleDeg;
        }
        v["mesh"] = mesh_;
    }

private:
    // Derived state, from the parameters only (render and drawUi both start here).
    void sync() {
        compactSlots();
        if (uniform_) h_.y = h_.z = h_.x;  // one factor for the three: h_x = h_y = h_z
        used_.fill(false);
        steps_.clear();
        for (int s : slots_)
            if (s != kEmpty) {
                used_[size_t(s)] = true;
                steps_.push_back(stepOfKind(s));
            }
        showHyz_ = used_[kSlotH] && !uniform_;
        model_ = exercise::slots().compose(steps_);  // ./run exercise compose puts the student's here
        ghostModel_ = math::compose(math::reversed(steps_));
        trace_ = math::applyStepByStep(steps_, glm::vec4(probeP_, 1.0f));
    }

    // Removing a step leaves no hole: the later steps move up.
    void compactSlots() {
        std::array<int, kMaxSteps> packed{};
        size_t n = 0;
        for (int s : slots_)
            if (s > kEmpty && s < kSlotCount) packed[n++] = s;
        slots_ = packed;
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
        const Sliders& w = sliders_;
        const Param* bySlot[kSlotCount][3] = {{}, {w.t_x, w.t_y, w.t_z}, {w.alpha}, {w.beta}, {w.gamma}, {w.h_x, w.h_y, w.h_z}};
        for (int k = kSlotT; k < kSlotCount; ++k)
            for (const Param* q : bySlot[k])
                if (q && q->isActive()) return k;
        return kEmpty;
    }
    std::string highlightName() const {
        const char* names[] = {"", "t", "α", "β", "γ", "h"};
        return names[highlightedParam()];
    }

    // The cells of M that move when the highlighted parameter moves: M against M with it nudged.
    unsigned highlightMask() const {
        const int which = highlightedParam();
        if (which == kEmpty) return 0;
        glm::vec3 t = t_, angles{alphaDeg_, betaDeg_, gammaDeg_}, h = h_;
        if (which == kSlotT) t += glm::vec3(0.37f, 0.41f, 0.43f);
        if (which >= kSlotRi && which <= kSlotRk) angles[which - kSlotRi] += 11.0f;
        if (which == kSlotH) h += uniform_ ? glm::vec3(0.3f) : glm::vec3(0.3f, 0.35f, 0.4f);
        std::vector<Step> nudged;
        for (int s : slots_)
            if (s != kEmpty) nudged.push_back(stepOfKind(s, t, angles, h));
        const math::CellMask cells = math::changedCells(model_, math::compose(nudged), 1e-5f);
        unsigned bits = 0;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                if (cells[size_t(r)][size_t(c)]) bits |= 1u << (r * 4 + c);
        return bits;
    }

    void drawStepList() {
        int count = 0;
        while (count < kMaxSteps && slots_[size_t(count)] != kEmpty) ++count;
        for (int i = 0; i < count; ++i) {
            ImGui::PushID(i);
            ImGui::Text("S%d = %s", i + 1, math::stepSymbol(steps_[size_t(i)]).c_str());
            ImGui::SameLine(ImGui::GetFontSize() * 7.0f);
            if (ImGui::ArrowButton("up", ImGuiDir_Up) && i > 0) std::swap(slots_[size_t(i)], slots_[size_t(i - 1)]);
            ImGui::SameLine();
            if (ImGui::ArrowButton("down", ImGuiDir_Down) && i + 1 < count) std::swap(slots_[size_t(i)], slots_[size_t(i + 1)]);
            ImGui::SameLine();
            if (ImGui::SmallButton("×")) slots_[size_t(i)] = kEmpty;
            ImGui::PopID();
        }
        if (count == 0) ui::note(_("No step: M = I, the identity."));
        if (int(steps_.size()) > std::count(used_.begin(), used_.end(), true))
            ui::note(_("Steps of one kind share one set of sliders."));
        if (count < kMaxSteps)
            for (int kind = kSlotT; kind < kSlotCount; ++kind) {
                if (kind > kSlotT) ImGui::SameLine();
                if (ImGui::SmallButton(kAddLabels[kind])) slots_[size_t(count)] = kind;
            }
        sync();  // the buttons may have changed the list
    }

    // The slide's remark in a few words, for the scene.
    std::string scaleText() const {
        const math::ScaleClass c = math::classifyScale(h_);
        return std::string(tr(math::scaleKindName(c.kind))) + (c.flattens ? _(", flattened (det = 0)") : c.mirror ? _(", a mirror (det < 0)") : "");
    }

    // The slide's remark, and the cases it does not mention.
    void drawScaleKind() {
        const math::ScaleClass c = math::classifyScale(h_);
        ui::formula(i18n::format(_("H: h = {1}"), {ui::tuple(h_)}) + " → " + tr(math::scaleKindName(c.kind)) +
                    (c.kind == math::ScaleKind::Homothety ? " (h_x = h_y = h_z)" : _(" (the h's differ)")));
        if (c.flattens) ui::warning(_("A factor is 0: det H = 0, space is flattened and H has no inverse."));
        else if (c.mirror) ui::warning(format(_("det H = {1} < 0: a mirror, the F reads backwards."), {num(c.determinant)}));
        else if (c.identity) ui::note(_("h = (1, 1, 1): H is the identity."));
    }

    void drawLetter(const Frame& f, const glm::mat4& model, float opacity) {
        glViewport(f.viewport.x, f.viewport.y, f.viewport.z, f.viewport.w);
        const gl::Blend blend(opacity < 1.0f, gl::Blend::Mode::Alpha, false);  // a ghost: seen through, hiding nothing
        object_->use();
        object_->set("model", model);
        object_->set("normalCofactor", math::cofactor(glm::mat3(model)));
        object_->set("view", f.view);
        object_->set("proj", f.proj);
        object_->set("lightDir", glm::normalize(kLightDir));
        object_->set("opacity", opacity);
        letterF_.draw();
    }

    // The object's own frame: the images of i, j, k under M, from M's origin.
    void drawObjectAxes(const glm::mat4& m) {
        const glm::vec3 origin(math::apply(m, {0, 0, 0, 1}));
        const char* names[3] = {"i'", "j'", "k'"};
        const glm::vec3 colors[3] = {{1.0f, 0.45f, 0.45f}, {0.45f, 1.0f, 0.45f}, {0.5f, 0.6f, 1.0f}};
        for (int a = 0; a < 3; ++a) {
            glm::vec4 e(0.0f);
            e[a] = 1.0f;
            const glm::vec3 dir(math::apply(m, e));  // a direction (w = 0): no translation
            if (glm::length(dir) < 1e-3f) continue;  // flattened axis
            const glm::vec3 tip = origin + kAxisLength * glm::normalize(dir);
            gizmos().arrow(origin, tip, colors[a], 0.015f);
            gizmos().label(tip + 0.15f * glm::normalize(dir), names[a], colors[a]);
        }
    }

    // Each rotation's angle as an arc about its axis at the origin: R_i turns j towards k,
    // R_j turns k towards i, R_k turns i towards j (positive angles).
    void drawRotationArcs() {
        const char* angleNames[3] = {"α", "β", "γ"};
        for (const Step& s : steps_) {
            if (s.kind == StepKind::Translation || s.kind == StepKind::Scale) continue;
            const int axis = int(s.kind) - int(StepKind::RotationI);  // 0 i, 1 j, 2 k
            glm::vec4 from(0.0f);
            from[(axis + 1) % 3] = 1.0f;
            glm::vec3 prev = kArcRadius * glm::vec3(from), middle = prev;
            gizmos().line({0, 0, 0}, prev, kColorArc * 0.7f);
            constexpr int kSegments = 32;
            for (int k = 1; k <= kSegments; ++k) {
                Step part = s;
                part.angleDeg = s.angleDeg * float(k) / float(kSegments);
                const glm::vec3 next = kArcRadius * glm::vec3(math::apply(math::stepMatrix(part), from));
                gizmos().line(prev, next, kColorArc);
                prev = next;
                if (k == kSegments / 2) middle = next;
            }
            gizmos().line({0, 0, 0}, prev, kColorArc * 0.7f);
            gizmos().label(1.25f * middle, std::string(angleNames[axis]) + " = " + num(s.angleDeg, 0) + "°", kColorArc);
        }
    }

    // p, then the point after each step, then q.
    void drawProbePath() {
        const std::vector<glm::vec4>& trace = trace_;
        for (size_t k = 0; k < trace.size(); ++k) {
            const glm::vec3 at(trace[k]);
            const bool last = k + 1 == trace.size();
            gizmos().point(at, last ? kColorQ : kColorP, last ? 0.09f : 0.06f);
            if (k > 0) gizmos().dashedLine(glm::vec3(trace[k - 1]), at, kColorP * 0.8f, 0.1f);
            if (k == 0) gizmos().label(at + glm::vec3(0, 0.25f, 0), "p", kColorP);
        }
        gizmos().label(glm::vec3(trace.back()) + glm::vec3(0, 0.3f, 0), "q = M·p", kColorQ);
    }

    // The top bar's top face (normal +y): its image under M, the normal mapped by M^-T, which
    // stays perpendicular to the face, and M·n, which a dilation tilts off it.
    void drawNormals() {
        // on the face's front edge (z = 0.4), so that a camera facing k sees the angles true
        const glm::vec3 centre(math::apply(model_, {0.9f, 2.0f, 0.4f, 1.0f}));
        const glm::vec3 from(math::apply(model_, {0.4f, 2.0f, 0.4f, 1.0f})), to(math::apply(model_, {1.4f, 2.0f, 0.4f, 1.0f}));
        const glm::vec3 n{0.0f, 1.0f, 0.0f};
        const glm::vec3 right = math::inverseTranspose(model_) * n, wrong = glm::mat3(model_) * n;
        gizmos().line(from, to, kColorP);  // the face's edge: a tangent, M·t
        if (glm::length(right) > 1e-6f) {
            gizmos().arrow(centre, centre + glm::normalize(right), kColorQ);
            gizmos().label(centre + 1.15f * glm::normalize(right), "M^-T·n", kColorQ);
        }
        if (glm::length(wrong) > 1e-6f) {
            gizmos().arrow(centre, centre + glm::normalize(wrong), kColorWrong);
            gizmos().label(centre + 1.15f * glm::normalize(wrong), "M·n", kColorWrong);
        }
    }

    // The top face's normal n = (0, 1, 0) mapped both ways, and the angle each makes with the
    // face's tangent M·t, t = (1, 0, 0) (90° is right).
    struct NormalsReadout {
        glm::vec3 right{0.0f}, wrong{0.0f};  // M^-T·n, M·n
        float rightAngleDeg = 0.0f, wrongAngleDeg = 0.0f;
    };
    NormalsReadout normalsReadout() const {
        const glm::vec3 n{0.0f, 1.0f, 0.0f}, t{1.0f, 0.0f, 0.0f};
        const glm::vec3 tangent = glm::mat3(model_) * t;
        auto angleDeg = [&](const glm::vec3& v) {
            const float l = glm::length(v) * glm::length(tangent);
            return l > 1e-6f ? glm::degrees(std::acos(std::clamp(glm::dot(v, tangent) / l, -1.0f, 1.0f))) : 0.0f;
        };
        NormalsReadout r;
        r.right = math::inverseTranspose(model_) * n;
        r.wrong = glm::mat3(model_) * n;
        r.rightAngleDeg = angleDeg(r.right);
        r.wrongAngleDeg = angleDeg(r.wrong);
        return r;
    }
    void drawNormalsUi() {
        const NormalsReadout r = normalsReadout();
        ui::heading(_("Normals: n = (0, 1, 0), tangent t = (1, 0, 0)"));
        ui::formula("M^-T·n = " + ui::tuple(r.right) + i18n::format(_(", angle to M·t {1}°"), {num(r.rightAngleDeg, 1)}));
        ui::formula("M·n = " + ui::tuple(r.wrong) + i18n::format(_(", angle to M·t {1}°"), {num(r.wrongAngleDeg, 1)}));
    }

    // Parameters
    std::array<int, kMaxSteps> slots_{};
    glm::vec3 t_{0.0f}, h_{1.0f}, probeP_{0.0f};
    float alphaDeg_ = 0.0f, betaDeg_ = 0.0f, gammaDeg_ = 0.0f;
    bool uniform_ = true, ghost_ = false, original_ = true, normals_ = false;
    int highlightWhich_ = 0;
    // Derived in sync()
    std::array<bool, kSlotCount> used_{};
    bool showHyz_ = false;
    std::vector<Step> steps_;
    glm::mat4 model_{1.0f}, ghostModel_{1.0f};
    std::vector<glm::vec4> trace_;  // p, after each step (Sn first), q
    json::Value mesh_;              // the F's tessellation
    // GL
    gl::Program* object_ = nullptr;
    gl::Mesh letterF_;
    struct Sliders {  // the handles of the sliders whose entries "highlight" marks
        Param *t_x, *t_y, *t_z, *alpha, *beta, *gamma, *h_x, *h_y, *h_z;
    } sliders_{};
};

MATHSYNTH_DEMO(Transforms, "transforms", N_("Transformations"), "1.2", "02_transforms",
               N_("Translation, elementary rotations, homothety and dilation; their composition and its order"))
