/*******************************************************************************************
 *  mathsynth — 2 Rotations                                                course chapter 2
 *  (slides "Les manières de représenter une rotation", "Les angles d'Euler ou de Cardan",
 *   "Le format axe-angle", "Les quaternions", "Les matrices de rotation",
 *   "Les rotations : synthèse"; the elementary rotations of "Les rotations", chapter 1.2)
 *
 *  R = R_k(γ)·R_j(β)·R_i(α),   R = R_i(α)·R_j(β)·R_k(γ),   R = R_k(γ)·R_i(α)·R_k(γ′)
 *  (u, θ):  R = I + sin θ·[u]x + (1 − cos θ)·[u]x²
 *  Q = w + x·i + y·j + z·k = cos(θ/2) + sin(θ/2)·u,   v' = Q·v·Q*,   Q ≡ −Q
 *  R = [r11 r12 r13; r21 r22 r23; r31 r32 r33],   RᵀR = I,   det R = 1
 *  ω = J·(γ', β', α'),   J = [u1 u2 u3],   rank J = 3,   rank J = 2  ⇔  u1 ∥ u3
 *  lerp (1 − t)·key0 + t·key1,   slerp [sin((1 − t)Ω)·Q0 + sin(tΩ)·Q1] / sin Ω,
 *  nlerp normalize((1 − t)·Q0 + t·Q1),   lerp (1 − t)·A + t·B
 *
 *  Euler / Cardan: the slide's letters of "Les rotations", α about i, β about j, γ about k;
 *  intrinsic R = R_a1·R_a2·R_a3 in the order applied, extrinsic the reverse: Z-Y-X yaw-pitch-roll
 *  (the slide's « aéronautiques ») R_k(γ)·R_j(β)·R_i(α), X-Y-Z Cardan R_i(α)·R_j(β)·R_k(γ), Z-X-Z
 *  proper Euler R_k(γ)·R_i(α)·R_k(γ′) (the slide also names « nautiques », not shown).
 *  Axis-angle (u, θ): the slide names no letter for the angle. The quaternion Q in the order
 *  w, x, y, z everywhere; the rotation matrix. Gimbal lock (Z-Y-X): ω = J·(γ', β', α'), the
 *  Jacobian J's rank drops to 2 when u1 ∥ u3. Interpolation: Euler lerp, slerp, nlerp, matrix lerp.
 *
 *  Views: "orientation" (aircraft, gimbal, axis u), "interpolate" (the four methods side by
 *  side with the nose's trail), "path" (a smooth turn and each representation read back).
 *  Controls: edit any representation in the panel, the other three follow; t, play, method,
 *  shortest path; the synthesis table's cells open their presets; drag to orbit, wheel to zoom.
 *  Presets: yaw-pitch-roll, cardan-xyz, euler-zxz, extrinsic-zyx, gimbal-lock, gimbal-away,
 *           gimbal-quaternion, interpolate-all, slerp-vs-euler, shortest-path, long-path, and
 *           one per table cell: two-euler-triplets, axis-angle-half-turn, q-and-minus-q,
 *           matrix-one-rotation, euler-one-axis, axis-angle-composition, quaternion-chord,
 *           matrix-linear, path-euler-jump, path-axis-flip, path-quaternion-smooth,
 *           matrix-lerp, compactness
 ********************************************************************************************/
#include <string>
#include <vector>

#include "core/language.hpp"
#include "geometry/bodies.hpp"
#include "gl/state.hpp"
#include "rotations.hpp"
#include "ui/widgets.hpp"

namespace ms::rotations {

namespace {
// The synthesis-table cell a preset demonstrates: none, then row by row (synthesis.cpp).
// clang-format off
const std::vector<std::string> kFocusChoices = {
    "none",
    "ambiguity_euler",  "ambiguity_axis_angle",  "ambiguity_quaternion",  "ambiguity_matrix",
    "linearity_euler",  "linearity_axis_angle",  "linearity_quaternion",  "linearity_matrix",
    "continuity_euler", "continuity_axis_angle", "continuity_quaternion", "continuity_matrix",
    "compactness"};
// clang-format on

const char* axisName(Axis a) { return a == Axis::I ? "i" : a == Axis::J ? "j" : "k"; }
}  // namespace

void Rotations::declareParams(ms::Params& p) {
    // Every widget is placed by describe() next to the mathematics it changes, hence hidden().
    w_.view = &p.addEnum("view", &view_, {N_("orientation"), N_("interpolate"), N_("path")}, kOrientation)
                   .hidden()
                   .help("what the scene shows");
    w_.convention = &p.addEnum("convention", &sequence_, {N_("zyx"), N_("xyz"), N_("zxz")}, 0)
                         .hidden()
                         .help(
                             "zyx: yaw-pitch-roll R_k(γ)·R_j(β)·R_i(α), the slide's aeronautical Euler angles; xyz: "
                             "Cardan angles R_i(α)·R_j(β)·R_k(γ); "
                             "zxz: proper Euler R_k(γ)·R_i(α)·R_k(γ′)");
    w_.frame = &p.addEnum("frame", &frame_, {N_("intrinsic"), N_("extrinsic")}, 0)
                    .hidden()
                    .help("about the moving body axes, or the fixed world axes");
    w_.edit = &p.addEnum("edit", &edit_, {N_("euler"), N_("axis_angle"), N_("quaternion"), N_("matrix")}, kEuler)
                   .hidden()
                   .help("the representation being edited; the other three follow");
    // The label follows the convention (paramsChanged): the slide's letters in the order applied.
    w_.euler_deg =
        &p.addVec3("euler_deg", &eulerDeg_, {30.0f, 20.0f, 10.0f}, -360.0f, 360.0f)
             .unit("°")
             .hidden()
             .label("γ β α")
             .components(N_("first,second,third"))
             .help("the convention's three angles in the order applied (zyx: γ about k, β about j, α about i)")
             .onChange(editing(kEuler))
             .follows(following(kEuler));
    w_.axis = &p.addVec3("axis", &axis_, {0.0f, 0.0f, 1.0f}, -1.0f, 1.0f)
                   .hidden()
                   .label("u")
                   .help("rotation axis (normalised)")
                   .onChange(editing(kAxisAngle))
                   .follows(following(kAxisAngle));
    w_.angle_deg = &p.addFloat("angle_deg", &angleDeg_, 0.0f, -360.0f, 360.0f)
                        .unit("°")
                        .hidden()
                        .label("θ")
                        .help("the angle about u (the slide names no letter)")
                        .onChange(editing(kAxisAngle))
                        .follows(following(kAxisAngle));
    w_.quat = &p.addVec4("quat", &quatWxyz_, {1.0f, 0.0f, 0.0f, 0.0f}, -1.0f, 1.0f)
                   .hidden()
                   .label("w x y z")
                   .components("w,x,y,z")
                   .help("Q = w + x·i + y·j + z·k, w first as the slide writes it")
                   .onChange(editing(kQuaternion))
                   .follows(following(kQuaternion));
    w_.matrix_row1 = &p.addVec3("matrix_row1", &rows_[0], {1.0f, 0.0f, 0.0f}, -2.0f, 2.0f)
                          .hidden()
                          .label("r1•")
                          .onChange(editing(kMatrix))
                          .follows(following(kMatrix));
    w_.matrix_row2 = &p.addVec3("matrix_row2", &rows_[1], {0.0f, 1.0f, 0.0f}, -2.0f, 2.0f)
                          .hidden()
                          .label("r2•")
                          .onChange(editing(kMatrix))
                          .follows(following(kMatrix));
    w_.matrix_row3 = &p.addVec3("matrix_row3", &rows_[2], {0.0f, 0.0f, 1.0f}, -2.0f, 2.0f)
                          .hidden()
                          .label("r3•")
                          .onChange(editing(kMatrix))
                          .follows(following(kMatrix));
    w_.show_gimbal = &p.addBool("show_gimbal", &showGimbal_, true).hidden().label("gimbal");
    w_.show_axis = &p.addBool("show_axis", &showAxis_, true).hidden().label("axis u");
    w_.show_alternative =
        &p.addBool("show_alternative", &showAlternative_, false).hidden().label("second Euler triplet");
    w_.manoeuvre = &p.addBool("manoeuvre", &manoeuvre_, false).hidden().label("ghosts γ + δ, α ± δ");
    w_.manoeuvre_deg = &p.addFloat("manoeuvre_deg", &manoeuvreDeg_, 25.0f, 0.0f, 90.0f).unit("°").hidden().label("δ");
    w_.quat_ghost =
        &p.addBool("quat_ghost", &quatGhost_, false).hidden().label("turn by δ about the lost axis n (quaternion)");
    // The keys are Euler triples as euler_deg is: the same angles, named alike.
    w_.key0_deg = &p.addVec3("key0_deg", &key0Deg_, {-60.0f, 10.0f, 0.0f}, -360.0f, 360.0f)
                       .unit("°")
                       .hidden()
                       .label("key 0")
                       .components(N_("first,second,third"))
                       .help("the first key's Euler triple, in euler_deg's order");
    w_.key1_deg = &p.addVec3("key1_deg", &key1Deg_, {80.0f, 50.0f, 70.0f}, -360.0f, 360.0f)
                       .unit("°")
                       .hidden()
                       .label("key 1")
                       .components(N_("first,second,third"))
                       .help("the second key's Euler triple, in euler_deg's order");
    w_.t = &p.addFloat("t", &t_, 0.5f, 0.0f, 1.0f).hidden().label("t");
    w_.play = &p.addBool("play", &play_, false).hidden().label("play");
    w_.method = &p.addEnum("method", &method_, {N_("all"), N_("euler"), N_("slerp"), N_("nlerp"), N_("matrix")}, kAll)
                     .hidden()
                     .label("method");
    w_.shortest_path =
        &p.addBool("shortest_path", &shortest_, true).hidden().label("shortest path (−Q1 when Q0·Q1 < 0)");
    w_.path_axis = &p.addVec3("path_axis", &pathAxis_, {0.0f, 0.0f, 1.0f}, -1.0f, 1.0f).hidden().label("path axis");
    w_.path_turn_deg = &p.addFloat("path_turn_deg", &pathTurnDeg_, 360.0f, -720.0f, 720.0f)
                            .unit("°")
                            .turn()
                            .hidden()
                            .label("path turn");
    w_.focus =
        &p.addEnum("focus", &focus_, kFocusChoices, 0).hidden().help("the synthesis-table cell being demonstrated");
}

void Rotations::init() {
    body_ = &loadProgram("rotations.vert", "rotations.frag");
    aircraft_.upload(ms::geometry::makeAircraft());
    ring_.upload(ms::geometry::makeGimbalRing());
}

void Rotations::update(float dt) {
    if (!play_) return;
    t_ = std::fmod(t_ + 0.25f * dt, 1.0f);
    deriveAtT();
}

void Rotations::render(const ms::Frame& f) {
    body_->use();
    body_->set("view", f.view);
    body_->set("proj", f.proj);
    auto& g = gizmos();
    if (view_ == kOrientation)
        renderOrientation(g);
    else if (view_ == kInterpolate)
        renderInterpolation(g);
    else
        renderPath(g);
}

// The one being edited gives the rotation; the other three are recomputed from it. A
// representation set by someone (a widget, --set, a preset) becomes the one being edited:
// its parameters' onChange (declareParams) says so. Once per change, before the frame; then
// the interpolation's keys, the path, and what they give at t.
void Rotations::paramsChanged() {
    const EulerConvention c = convention();
    Derived& d = d_;
    if (edit_ == kEuler) {
        d.q = eulerToQuat(eulerRad(), c);
        d.r = eulerToMatrixInCourse(eulerRad(), c);
    } else if (edit_ == kAxisAngle) {
        d.q = course().axisAngleToQuat({axis_, angleRad()});
        d.r = axisAngleToMatrix({axis_, angleRad()});
    } else if (edit_ == kQuaternion) {
        d.q = quatNormalize(glm::quat(quatWxyz_.x, quatWxyz_.y, quatWxyz_.z, quatWxyz_.w));
        d.r = course().quatToMatrix(d.q);
    } else {
        d.r = mat3FromRows(rows_[0].x, rows_[0].y, rows_[0].z, rows_[1].x, rows_[1].y, rows_[1].z, rows_[2].x,
                           rows_[2].y, rows_[2].z);
        d.q = course().matrixToQuat(d.r);
    }
    d.euler = edit_ == kEuler ? EulerResult{eulerRad(), course().atGimbalLock(eulerRad(), c),
                                            alternativeEuler(eulerRad(), c.sequence)}
                              : matrixToEuler(d.r, c);
    // u and θ (the arrow the scene draws) are read from Q, Q = cos(θ/2) + sin(θ/2)·u; an edited
    // matrix gives Q through the course's matrixToQuat (the exercise), so a wrong Q turns the arrow.
    d.axisAngle = quatToAxisAngle(d.q);
    d.quatParamNorm = glm::length(quatWxyz_);  // before the parameter follows the edited representation
    if (edit_ != kEuler) eulerDeg_ = glm::degrees(d.euler.anglesRad);
    // The slide's letters of the convention, in the order applied (R_k(γ)·R_j(β)·R_i(α) for Z-Y-X).
    const std::string eulerLabel = angleSymbols(c.sequence, " ");
    w_.euler_deg->label(eulerLabel);
    const char* ghosts[] = {N_("ghosts γ + δ, α ± δ"), N_("ghosts α + δ, γ ± δ"),
                            N_("ghosts γ + δ, γ′ ± δ")};  // msgids: tr() when drawn
    w_.manoeuvre->label(ghosts[sequence_]);
    if (edit_ != kAxisAngle)
        axis_ = d.axisAngle.axisAngle.axis, angleDeg_ = glm::degrees(d.axisAngle.axisAngle.angleRad);
    if (edit_ != kQuaternion) quatWxyz_ = {d.q.w, d.q.x, d.q.y, d.q.z};
    if (edit_ != kMatrix)
        for (int row = 0; row < 3; ++row) rows_[row] = {at(d.r, row, 0), at(d.r, row, 1), at(d.r, row, 2)};
    deriveOrientation();
    deriveInterpolation();
    derivePath();
    deriveAtT();
}

void Rotations::deriveAtT() {
    deriveInterpolationAtT();
    derivePathAtT();
}

// The panel (keys in docs/04_rotations.md): the view's representations with their widgets, the
// synthesis table (first when a preset demonstrates one of its cells), and --report's values.
void Rotations::describe(panel::Record& r) const {
    place(r, w_.view);
    if (focus_ > 0) describeTable(r);
    if (view_ == kOrientation)
        describeOrientation(r);
    else if (view_ == kInterpolate)
        describeInterpolation(r);
    else
        describePath(r);
    if (focus_ == 0) describeTable(r);
    describeValues(r);
}

// The slide's letters of the convention's three angles, in the order applied ("γ", "β", "α" for Z-Y-X).
std::array<const char*, 3> Rotations::letters() const {
    const EulerSequence s = convention().sequence;
    return {angleSymbol(s, 0), angleSymbol(s, 1), angleSymbol(s, 2)};
}

// "R = R_k(γ)·R_j(β)·R_i(α)": the convention's product in the slide's letters (α about i, β about j, γ about k).
std::string Rotations::eulerProduct() const {
    const EulerConvention c = convention();
    const auto axes = eulerAxes(c.sequence);
    std::string product = "R = ";
    for (int k = 0; k < 3; ++k) {
        const int n = c.frame == EulerFrame::Intrinsic ? k : 2 - k;
        product +=
            std::string(k ? "·" : "") + "R_" + axisName(axes[size_t(n)]) + "(" + angleSymbol(c.sequence, n) + ")";
    }
    return product;
}

void Rotations::describeConvention(panel::Record& r) const {
    const EulerConvention c = convention();
    place(r, w_.convention);
    place(r, w_.frame);
    r.formula("euler_product",
              eulerProduct() + "   " +
                  (c.frame == EulerFrame::Intrinsic ? _("about the moving axes") : _("about the fixed axes")));
    r.note(
        "conventions",
        _("The slide's conventions: « angle d'Euler nautiques, aéronautiques, angles de Cardan ». Here zyx is the "
          "aeronautical one (yaw, pitch, roll), xyz Cardan's; zxz, proper Euler, is beyond the slide; the nautical one "
          "is not shown."));
}

namespace {
json::Value quatJson(const glm::quat& q) { return glm::vec4(q.w, q.x, q.y, q.z); }  // w, x, y, z as the slide writes Q
json::Value readingJson(const Reading& reading) {
    json::Value v = json::Value::object();
    v["matrix"] = reading.matrix;
    v["quaternion"] = quatJson(reading.q);
    v["euler_deg"] = glm::degrees(reading.euler.anglesRad);
    v["gimbal_lock"] = reading.euler.gimbalLock;
    v["axis"] = reading.axisAngle.axisAngle.axis;
    v["angle_deg"] = glm::degrees(reading.axisAngle.axisAngle.angleRad);
    return v;
}
}  // namespace

// One rotation read back as --report's orientation records write it.
Reading readBack(const glm::mat3& r, EulerConvention c) {
    return {r, course().matrixToQuat(r), matrixToEuler(r, c), matrixToAxisAngle(r)};
}

// --report's values: the orientation paramsChanged() derived, the gimbal's J, the interpolation at t
// and each method's orientation, the path at t (keys in docs/04_rotations.md).
void Rotations::describeValues(panel::Record& r) const {
    const Derived& d = d_;
    json::Value o = json::Value::object();
    o["edited"] = std::vector<const char*>{"euler", "axis_angle", "quaternion", "matrix"}[size_t(edit_)];
    o["matrix"] = d.r;
    o["quaternion"] = quatJson(d.q);
    o["euler_deg"] = glm::degrees(d.euler.anglesRad);
    json::Value& symbols = o["euler_symbols"];  // the slide's letters of euler_deg's angles, and the product
    symbols = json::Value::array();
    for (const char* letter : letters()) symbols.push(letter);
    o["euler_product"] = eulerProduct();
    o["gimbal_lock"] = d.euler.gimbalLock;
    if (!d.euler.gimbalLock) o["euler_alternative_deg"] = glm::degrees(d.euler.alternativeRad);
    o["axis"] = d.axisAngle.axisAngle.axis;
    o["angle_deg"] = glm::degrees(d.axisAngle.axisAngle.angleRad);
    o["axis_undefined"] = d.axisAngle.axisUndefined;
    o["half_turn"] = d.axisAngle.halfTurn;
    o["orthonormality_error"] = d.orthonormalityError;
    o["det"] = d.det;
    r.value("orientation", std::move(o));
    json::Value j = json::Value::object();
    j["J"] = d.jacobian;
    j["singular_values"] = d.sv.sigma;
    j["rank"] = d.sv.rank;
    j["det"] = d.jacobianDet;
    r.value("jacobian", std::move(j));
    json::Value in = json::Value::object();
    in["t"] = t_;
    in["q0"] = quatJson(d.q0);
    in["q1"] = quatJson(d.q1);
    in["q0_dot_q1"] = d.dot;
    in["flipped"] = d.slerp.flipped;
    in["omega_deg"] = glm::degrees(d.omegaRad);
    in["nlerp_chord_norm"] = d.chordNorm;
    const char* names[] = {"", "euler_lerp", "slerp", "nlerp", "matrix_lerp"};
    for (int m = kEulerLerp; m <= kNlerp; ++m) in["methods"][names[m]] = readingJson(d.readingAtT[size_t(m)]);
    json::Value& ml = in["methods"]["matrix_lerp"];
    ml["matrix"] = d.atT[kMatrixLerp];
    ml["det"] = d.matrixLerpDet;
    ml["orthonormality_error"] = d.matrixLerpError;
    r.value("interpolation", std::move(in));
    r.value("path", readingJson(d.pathAtT));
}

}  // namespace ms::rotations

using ms::rotations::Rotations;
MATHSYNTH_DEMO(Rotations, "rotations", N_("Rotations"), "2", "04_rotations",
               N_("One rotation in four representations, gimbal lock, interpolation"))
