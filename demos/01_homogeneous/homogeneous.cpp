/*******************************************************************************************
 *  mathsynth — 1.1 Homogeneous coordinates                         course chapter 1.1
 *  (slides "Les coordonnées homogènes", "Formalisation", "Des coordonnées homogènes aux
 *   coordonnées 3D", "Appliquer une transformation")
 *
 *  A = (x_A, y_A, z_A, w_A)
 *  A ≡ B  ⇔  ∃ k ∈ ℝ, x_A = k·x_B, y_A = k·y_B, z_A = k·z_B, w_A = k·w_B
 *  (x, y, z)₃ ≡ (x, y, z, 1)₄        (x, y, z, w)₄ ≡ (x/w, y/w, z/w)₃,  w ≠ 0
 *  (1, 2, 3)₃ ≡ (1, 2, 3, 1)₄        (2, 4, 6, 2)₄ ≡ (1, 2, 3, 1)₄        (2, 4, 6, 2)₄ ≡ (1, 2, 3)₃
 *  A + B = (x_A + x_B, y_A + y_B, z_A + z_B, w_A + w_B)        k·A = (k·x_A, k·y_A, k·z_A, k·w_A)
 *  q = T·p,  T 4 × 4
 *
 *  A point of 3D space is a 4-vector; every k·A (k ≠ 0) is the same point. 3D -> homogeneous:
 *  add w = 1; homogeneous -> 3D: divide by w (w ≠ 0), drop w. w = 0: a point at infinity, i.e.
 *  a direction. A + B coordinate by coordinate: the result depends on the representatives
 *  (their w). q = T·p: a translation moves points (w = 1) and leaves directions (w = 0) alone.
 *
 *  Views: "space" draws the normalised points in 3D; "projective" draws the picture one
 *  dimension down: 2D points (x, y, w) in 3D, the plane w = 1, the ray of all k·(x, y, w)
 *  and where it meets w = 1 — that is the 2D point.
 *  Controls: sliders in the panel; PageUp/PageDown step through the lecture's presets.
 *  Presets: seed-example, add-w, w-shrinks, infinity, projective, projective-infinity,
 *           sum, weighted-sum, translate-point, translate-direction
 ********************************************************************************************/
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "app/demo.hpp"
#include "core/language.hpp"
#include "math/course.hpp"
#include "gl/gizmos.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "math/homogeneous.hpp"
#include "math/rows.hpp"
#include "ui/widgets.hpp"

namespace ms::homogeneous {

using math::Cartesian;
using ui::num;
using ui::tuple;
using i18n::format;

namespace {
constexpr glm::vec3 kColorA{1.0f, 0.55f, 0.1f};        // A, normalised on the CPU
constexpr glm::vec3 kColorGpu{1.0f, 1.0f, 0.2f};       // k·A, divided by w on the GPU
constexpr glm::vec3 kColorB{0.2f, 0.8f, 1.0f};
constexpr glm::vec3 kColorSum{0.95f, 0.95f, 0.95f};    // A + B
constexpr glm::vec3 kColorKSum{1.0f, 0.35f, 0.9f};     // k·A + B
constexpr glm::vec3 kColorQ{0.35f, 1.0f, 0.4f};        // q = T·p
constexpr float kFarAway = 40.0f;                      // beyond this a point is drawn as "→ ∞"
}  // namespace

class Homogeneous final : public Demo {
public:
    Homogeneous() { camera = {.yawDeg = 35.0f, .pitchDeg = 22.0f, .distance = 11.0f, .target = {0.5f, 1.0f, 0.5f}}; }

    void declareParams(Params& p) override {
        p.addEnum("view", &view_, {N_("space"), N_("projective")}, 0)
            .help("3D space, or the projective picture one dimension down");
        p.addFloat("x_A", &a_.x, 1.0f, -8.0f, 8.0f).group("A");
        p.addFloat("y_A", &a_.y, 2.0f, -8.0f, 8.0f).group("A");
        p.addFloat("z_A", &a_.z, 3.0f, -8.0f, 8.0f).group("A");
        p.addFloat("w_A", &a_.w, 1.0f, -2.0f, 2.0f).group("A").help("0 makes A a point at infinity: a direction");
        p.addFloat("k", &k_, 2.0f, -3.0f, 3.0f).help("the representative k·A of the same point");
        p.addBool("show_B", &showB_, false).help("a second point, for the sum");
        p.addFloat("x_B", &b_.x, 3.0f, -4.0f, 4.0f).group("B").visibleWhen(&showB_);
        p.addFloat("y_B", &b_.y, 0.0f, -4.0f, 4.0f).group("B").visibleWhen(&showB_);
        p.addFloat("z_B", &b_.z, -1.0f, -4.0f, 4.0f).group("B").visibleWhen(&showB_);
        p.addFloat("w_B", &b_.w, 1.0f, -2.0f, 2.0f).group("B").visibleWhen(&showB_);
        p.addBool("show_T", &showT_, false).help("apply the translation q = T·p to p = A");
        p.addFloat("t_x", &t_.x, 2.0f, -4.0f, 4.0f).group("T").visibleWhen(&showT_);
        p.addFloat("t_y", &t_.y, -1.0f, -4.0f, 4.0f).group("T").visibleWhen(&showT_);
        p.addFloat("t_z", &t_.z, 0.0f, -4.0f, 4.0f).group("T").visibleWhen(&showT_);
    }

    void init() override {
        gpuPoint_ = &loadProgram("homogeneous.vert", "homogeneous.frag");
        gpuPointMesh_.upload(
            {{geometry::Vertex{}}, {0}, geometry::Primitive::Points});  // one vertex: the shader places it at `point`
    }

    // Everything the scene and the panel show, derived once per change from the parameters.
    void paramsChanged() override {
        State& d = d_;
        d.kA = math::scale(k_, a_);
        math::homogeneousEqual(d.kA, a_, 1e-5f, &d.ratio);  // k, for the panel
        d.equivalent = math::course().homogeneousEqual(d.kA, a_, 1e-5f);
        d.cartesianA = math::course().toCartesian(a_, math::kInfinityEps);
        d.normalizedA = d.cartesianA.atInfinity ? glm::vec4(0.0f) : math::normalize(a_);
        d.meetsPlane = std::fabs(a_.w) > math::kInfinityEps;
        d.point2d = d.meetsPlane ? glm::vec2(a_.x / a_.w, a_.y / a_.w) : glm::vec2(0.0f);
        d.cartesianB = math::course().toCartesian(b_, math::kInfinityEps);
        d.sum = math::add(a_, b_);
        d.kSum = math::add(d.kA, b_);
        d.cartesianSum = math::course().toCartesian(d.sum, math::kInfinityEps);
        d.cartesianKSum = math::course().toCartesian(d.kSum, math::kInfinityEps);
        d.kSumIsSum = math::course().homogeneousEqual(d.kSum, d.sum, 1e-5f);
        d.T = math::mat4FromRows(1, 0, 0, t_.x,  // the slide's translation, row by row
                                 0, 1, 0, t_.y,  //
                                 0, 0, 1, t_.z,  //
                                 0, 0, 0, 1);
        d.q = math::apply(d.T, a_);
        d.cartesianQ = math::course().toCartesian(d.q, math::kInfinityEps);
        d.qIsA = math::course().homogeneousEqual(d.q, a_, 1e-5f);
        // The slide's three examples, each computed by the functions above (integers, as on the slide).
        const glm::vec4 e2{2, 4, 6, 2};
        d.example1 = math::toHomogeneous({1, 2, 3});
        d.example2 = math::normalize(e2);
        d.example2Equal = math::course().homogeneousEqual(e2, d.example1, 1e-5f);
        d.example3 = math::course().toCartesian(e2, math::kInfinityEps).point;
    }

    void render(const Frame& f) override {
        if (view_ == 0) renderSpace();
        else renderProjective();
        gizmos().flush(f.view, f.proj, f.viewport, f.framebuffer);
        if (view_ == 0) drawGpuPoint(f, d_.kA, kColorGpu);
    }

    // The panel and --report (keys in docs/01_homogeneous.md): one record, from the derived state.
    void describe(panel::Record& r) const override {
        const State& d = d_;
        const Cartesian& ca = d.cartesianA;
        r.heading("class", _("The point A and its class"));
        r.formula("A", "A = (x_A, y_A, z_A, w_A) = " + tuple(a_), a_);
        r.value("k", k_);
        r.formula("kA", "k·A = " + num(k_) + " · " + tuple(a_) + " = " + tuple(d.kA), d.kA);
        r.value("equivalent", d.equivalent);
        if (d.equivalent)
            r.formula("ratio", format(_("A ≡ k·A: every coordinate of k·A is {1} × A's"), {num(d.ratio)}), d.ratio);
        else r.warning("k_zero", _("k = 0 gives (0, 0, 0, 0): it represents no point, so A ≢ 0·A"));
        r.value("A_cartesian", cartesianJson(ca));
        if (a_ == glm::vec4(0.0f)) r.warning("A_zero", _("A = (0, 0, 0, 0) is not a point: nothing to normalise"));

        r.heading("normalise", _("Homogeneous → 3D: normalise, then drop w"));
        if (!ca.atInfinity) {
            r.formula("A_normalised", "A / w_A = " + tuple(d.normalizedA) + "  →  " + tuple(ca.point) + "₃");
            if (glm::length(ca.point) > kFarAway)
                r.warning("far",
                          format(_("|w_A| is tiny: the point is {1} units away"), {num(glm::length(ca.point), 0)}));
        } else {
            r.warning("infinity", format(_("w_A = 0: point at infinity, a direction d = {1}"), {tuple(ca.direction)}));
            r.note("infinity_limit", _("Dividing by w is not defined; the vector (x, y, z) gives the direction towards "
                                       "which A/w runs as w → 0."));
        }
        r.note("add_w", _("3D → homogeneous: add w = 1."));

        r.heading("examples", _("The slide's examples, computed"));
        r.formula("example_3d", "(1, 2, 3)₃ ≡ " + tuple(d.example1, 0) + "₄");
        r.formula("example_normalised",
                  "(2, 4, 6, 2)₄ ≡ " + tuple(d.example2, 0) + "₄" + (d.example2Equal ? "   ✓" : "   ✗"));
        r.formula("example_drop_w", "(2, 4, 6, 2)₄ ≡ " + tuple(d.example3, 0) + "₃");

        if (view_ == 1) {
            r.heading("projective_view", _("The projective picture, one dimension down"));
            r.note("projective_slide", _("Beyond the slide: its « espace projectif », drawn one dimension down."));
            r.formula("projective_a", format(_("a = (x, y, w) = {1}   (z_A is not used here)"),
                                             {ui::list({num(a_.x), num(a_.y), num(a_.w)})}));
            r.value("projective.meets_plane", d.meetsPlane);
            if (d.meetsPlane)
                r.formula("projective.point_2d",
                          format(_("the ray k·a meets w = 1 at (x/w, y/w, 1) = {1}: the 2D point {2}"),
                                 {ui::list({num(d.point2d.x), num(d.point2d.y), "1"}),
                                  ui::list({num(d.point2d.x), num(d.point2d.y)})}),
                          d.point2d);
            else
                r.warning("projective_parallel",
                          _("w = 0: the ray is parallel to the plane w = 1, it never meets it — a point at infinity"));
        }
        if (showB_) {
            r.heading("sum_heading", _("Sum and scalar multiple"));
            r.formula("B", "B = " + tuple(b_), b_);
            r.formula("sum", "A + B = " + tuple(d.sum) + cartesianText(d.cartesianSum), d.sum);
            r.value("sum_cartesian", cartesianJson(d.cartesianSum));
            r.formula("k_sum", "k·A + B = " + tuple(d.kSum) + cartesianText(d.cartesianKSum), d.kSum);
            r.value("k_sum_cartesian", cartesianJson(d.cartesianKSum));
            r.note("weighted", _("k·A is the same point as A, but k·A + B is not A + B: with w's w₁ = k·w_A and w₂ = "
                                 "w_B the normalised "
                                 "sum is (w₁·A/w_A + w₂·B/w_B) / (w₁ + w₂), an average weighted by the w's."));
        }
        if (showT_) {
            r.heading("transform", _("Applying a transformation: q = T·p"));
            r.matrix("T", "T", d.T);
            r.formula("p", "p = A = " + tuple(a_));
            r.formula("q", "q = T·p = " + tuple(d.q) + cartesianText(d.cartesianQ), d.q);
            r.value("q_cartesian", cartesianJson(d.cartesianQ));
            if (!d.meetsPlane)
                r.warning("q_direction",
                          _("w = 0: the last column of T is multiplied by 0, so q = p: directions do not move"));
            else r.note("q_point", _("The last column (t_x, t_y, t_z) is multiplied by w: q = p + w·t."));
        }
        if (view_ == 0 && std::fabs(d.kA.w) > math::kInfinityEps)
            r.note("gpu",
                   std::string(_("Yellow disc: k·A handed to the GPU as it is; the rasteriser divides by w itself and "
                                 "lands on the orange A.")) +
                       (d.kA.w < 0.0f
                            ? std::string(" ") + _("(Its w < 0 would be clipped by OpenGL, so the GPU gets −k·A ≡ A.)")
                            : ""));
    }

private:
    // The state derived from the parameters (paramsChanged): render and describe read it.
    struct State {
        glm::vec4 kA{0.0f}, normalizedA{0.0f};
        bool equivalent = false;  // A ≡ k·A
        float ratio = 0.0f;       // the k with k·A = ratio · A, when equivalent
        Cartesian cartesianA, cartesianB;
        bool meetsPlane = false;  // projective view: the ray k·(x, y, w) meets w = 1 (w_A ≠ 0)
        glm::vec2 point2d{0.0f};  // ...at (x/w, y/w)
        glm::vec4 sum{0.0f}, kSum{0.0f};  // A + B, k·A + B
        Cartesian cartesianSum, cartesianKSum;
        bool kSumIsSum = false;   // k = 1: one point, drawn once
        glm::mat4 T{1.0f};
        glm::vec4 q{0.0f};        // T·A
        Cartesian cartesianQ;
        bool qIsA = false;
        glm::vec4 example1{0.0f}, example2{0.0f};
        bool example2Equal = false;
        glm::vec3 example3{0.0f};
    };
    static json::Value cartesianJson(const Cartesian& c) {
        json::Value v = json::Value::object();
        v["at_infinity"] = c.atInfinity;
        if (c.atInfinity) v["direction"] = c.direction;
        else v["point"] = c.point;
        return v;
    }

    // A normalised point, or, at infinity, an arrow along its direction; returns where its label went.
    glm::vec3 drawPoint(const Cartesian& c, const glm::vec3& color, const std::string& name) {
        if (c.atInfinity) {
            if (c.direction == glm::vec3(0.0f)) return glm::vec3(0.0f);
            gizmos().arrow({0, 0, 0}, 2.5f * c.direction, color, 0.05f);
            gizmos().label(2.8f * c.direction, format(_("{1} at infinity: direction {2}"), {name, tuple(c.direction)}),
                           color);
            return 2.8f * c.direction;
        }
        if (glm::length(c.point) > kFarAway) {
            const glm::vec3 d = glm::normalize(c.point);
            gizmos().dashedLine({0, 0, 0}, 6.0f * d, color);
            gizmos().label(6.3f * d, format(_("{1} → ∞ along {2}"), {name, tuple(d)}), color);
            return 6.3f * d;
        }
        gizmos().point(c.point, color, 0.12f);
        gizmos().dashedLine(c.point, {c.point.x, 0.0f, c.point.z}, color * 0.6f,
                            0.1f);  // depth cue: drop to the ground
        gizmos().label(c.point + glm::vec3(0, 0.35f, 0), name + " " + tuple(c.point), color);
        return c.point + glm::vec3(0, 0.35f, 0);
    }

    void renderSpace() {
        gizmos().grid(6, 1.0f);
        gizmos().axes({0, 0, 0}, 1.5f);
        // Every A/w, for every w, lies on the line through the origin along (x, y, z):
        // this is the path the normalised point runs along as w → 0.
        const glm::vec3 xyz(a_);
        if (glm::length(xyz) > 0.0f)
            gizmos().dashedLine({0, 0, 0}, 30.0f * glm::normalize(xyz), kColorA * 0.45f, 0.25f);
        const glm::vec3 labelA = drawPoint(d_.cartesianA, kColorA, "A");
        if (showB_) {
            drawPoint(d_.cartesianB, kColorB, "B");
            if (!d_.cartesianA.atInfinity && !d_.cartesianB.atInfinity)
                gizmos().dashedLine(d_.cartesianA.point, d_.cartesianB.point, glm::vec3(0.6f));
            drawPoint(d_.cartesianSum, kColorSum, "A+B");
            if (!d_.kSumIsSum) drawPoint(d_.cartesianKSum, kColorKSum, "k·A+B");  // k = 1: one point, drawn once
        }
        if (showT_) {
            if (!d_.cartesianA.atInfinity && !d_.cartesianQ.atInfinity)
                gizmos().arrow(d_.cartesianA.point, d_.cartesianQ.point, kColorQ * 0.7f, 0.02f);
            if (d_.qIsA) gizmos().label(labelA - glm::vec3(0, 0.5f, 0), _("q = T·p ≡ A: unchanged"), kColorQ);
            else drawPoint(d_.cartesianQ, kColorQ, "q = T·p");
        }
    }

    // (x, y, w) drawn with x along the world's x, w up (the world's y), y along the world's z.
    static glm::vec3 projective(float x, float y, float w) { return {x, w, y}; }

    void renderProjective() {
        const char* names[3] = {"x", "w", "y"};
        gizmos().axes({0, 0, 0}, 1.5f, names);
        gizmos().grid(4, 1.0f, 0.6875f);  // fainter: 0.22 of the dark theme's 0.32
        gizmos().quad(glm::scale(glm::translate(glm::mat4(1), projective(0, 0, 1)), glm::vec3(3.5f, 1, 3.5f)),
                      glm::vec4(0.3f, 0.5f, 0.9f, 0.25f));
        gizmos().label(projective(-2.6f, 3.2f, 1), _("plane w = 1"), glm::vec3(0.5f, 0.7f, 1.0f));
        const glm::vec3 a = projective(a_.x, a_.y, a_.w);
        if (a == glm::vec3(0.0f)) return;
        // the class: every k·a, a line through the origin (k = 0 itself excluded)
        const glm::vec3 dir = a / glm::length(a);
        gizmos().dashedLine(-6.0f * dir, 6.0f * dir, kColorA * 0.8f);
        gizmos().point({0, 0, 0}, glm::vec3(0.5f), 0.06f);
        gizmos().point(a, kColorA, 0.1f);
        gizmos().label(a + glm::vec3(0, 0.3f, 0), "a " + ui::list({num(a_.x), num(a_.y), num(a_.w)}), kColorA);
        if (k_ != 0.0f && k_ != 1.0f) {
            gizmos().point(k_ * a, kColorGpu, 0.08f);
            gizmos().label(k_ * a + glm::vec3(0, 0.3f, 0), "k·a", kColorGpu);
        }
        if (d_.meetsPlane) {
            const glm::vec3 hit = projective(d_.point2d.x, d_.point2d.y, 1.0f);
            if (glm::length(hit) < kFarAway) {
                gizmos().point(hit, glm::vec3(1.0f, 0.25f, 0.25f), 0.12f);
                gizmos().label(hit + glm::vec3(0, -0.35f, 0),
                               "(x/w, y/w) = " + ui::list({num(d_.point2d.x), num(d_.point2d.y)}),
                               glm::vec3(1.0f, 0.4f, 0.4f));
            }
        } else {
            gizmos().label(6.2f * dir, _("∥ plane w = 1: never meets it"), kColorA);
        }
    }

    // The GPU divides by w: draw the raw representative as a point sprite.
    void drawGpuPoint(const Frame& f, glm::vec4 h, const glm::vec3& color) {
        if (std::fabs(h.w) <= math::kInfinityEps) return;
        if (h.w < 0.0f) h = -h;  // GL clips clip-space w < 0; −h ≡ h
        if (glm::length(glm::vec3(h) / h.w) > kFarAway) return;
        glViewport(f.viewport.x, f.viewport.y, f.viewport.z, f.viewport.w);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_PROGRAM_POINT_SIZE);
        gpuPoint_->use();
        gpuPoint_->set("viewProj", f.proj * f.view);
        gpuPoint_->set("point", h);
        gpuPoint_->set("sizePx", 10.0f * float(f.viewport.w) / 720.0f + 4.0f);
        gpuPoint_->set("color", color);
        gpuPointMesh_.draw();
        glEnable(GL_DEPTH_TEST);
    }

    static std::string cartesianText(const Cartesian& c) {
        return c.atInfinity ? "  →  " + format(_("direction {1}"), {tuple(c.direction)})
                            : "  →  " + tuple(c.point) + "₃";
    }

    glm::vec4 a_{1, 2, 3, 1}, b_{3, 0, -1, 1};
    glm::vec3 t_{2, -1, 0};
    float k_ = 2.0f;
    int view_ = 0;
    bool showB_ = false, showT_ = false;
    State d_;
    gl::Program* gpuPoint_ = nullptr;
    gl::Mesh gpuPointMesh_;
};

}  // namespace ms::homogeneous

using ms::homogeneous::Homogeneous;
MATHSYNTH_DEMO(Homogeneous, "homogeneous", N_("Homogeneous coordinates"), "1.1", "01_homogeneous",
               N_("Points as classes k·A, normalisation by w, points at infinity, q = T·p"))
