/*******************************************************************************************
 *  mathsynth — 2 Rotations                                                course chapter 2
 *  (slides "Les manières de représenter une rotation", "Les angles d'Euler ou de Cardan",
 *   "Le format axe-angle", "Les quaternions", "Les matrices de rotation",
 *   "Les rotations : synthèse"; the elementary rotations of "Les rotations", chapter 1.2)
 *
 *  Euler / Cardan  R = R_a1(θ1)·R_a2(θ2)·R_a3(θ3) intrinsic, R_a3(θ3)·R_a2(θ2)·R_a1(θ1) extrinsic
 *                  (Z-Y-X yaw-pitch-roll, X-Y-Z Cardan α β γ, Z-X-Z proper Euler)
 *  axis-angle      R = I + sin θ·[u]x + (1 − cos θ)·[u]x²
 *  quaternion      Q = w + x.i + y.j + z.k = cos(θ/2) + sin(θ/2)·u,  v' = Q·v·Q*,  Q ≡ −Q
 *  matrix          R = [r11 r12 r13; r21 r22 r23; r31 r32 r33],  RᵀR = I,  det R = 1
 *  gimbal lock     ω = J·(θ1', θ2', θ3'),  J = [u1 u2 u3]: rank 3, or 2 when u1 ∥ u3
 *  interpolation   Euler lerp (1 − t)·e0 + t·e1;  slerp [sin((1 − t)Ω)·Q0 + sin(tΩ)·Q1] / sin Ω;
 *                  nlerp normalize((1 − t)·Q0 + t·Q1);  matrix lerp (1 − t)·A + t·B
 *
 *  Views: "orientation" (aircraft, gimbal, axis u), "interpolate" (the four methods side by
 *  side with the nose's trail), "path" (a smooth turn and each representation read back).
 *  Controls: edit any representation in the panel, the other three follow; t, play, method,
 *  shortest path; the synthesis table's cells open their presets; drag to orbit, wheel to zoom.
 *  Presets: yaw_pitch_roll, cardan_xyz, euler_zxz, extrinsic_zyx, gimbal_lock, gimbal_away,
 *           gimbal_quaternion, interpolate_all, slerp_vs_euler, shortest_path, long_path, and
 *           one per table cell: two_euler_triplets, axis_angle_half_turn, q_and_minus_q,
 *           matrix_one_rotation, euler_one_axis, axis_angle_composition, quaternion_chord,
 *           matrix_linear, path_euler_jump, path_axis_flip, path_quaternion_smooth,
 *           matrix_lerp, compactness
 ********************************************************************************************/
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "geometry/gizmos.hpp"
#include "geometry/mesh_data.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "math/rotations.hpp"
#include "math/transforms.hpp"
#include "math/rows.hpp"
#include "ui/language.hpp"
#include "ui/widgets.hpp"

namespace {

using namespace ms::math;
using ms::ui::num;

enum View { kOrientation, kInterpolate, kPath };
enum Source { kEuler, kAxisAngle, kQuaternion, kMatrix };
enum Method { kAll, kEulerLerp, kSlerp, kNlerp, kMatrixLerp };

// The course frame (O, i, j, k) is drawn with k up: GL = (x, z, −y).
const glm::mat4 kCourseToGl = mat4FromRows(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);
glm::vec3 toGl(const glm::vec3& c) { return {c.x, c.z, -c.y}; }

const std::array<glm::vec3, 3> kAngleColor = {glm::vec3(0.95f, 0.45f, 0.35f), glm::vec3(0.45f, 0.85f, 0.45f),
                                              glm::vec3(0.45f, 0.62f, 1.0f)};
const std::array<glm::vec3, 5> kMethodColor = {glm::vec3(1.0f), glm::vec3(1.0f, 0.6f, 0.2f), glm::vec3(0.3f, 0.85f, 1.0f),
                                               glm::vec3(0.75f, 0.5f, 1.0f), glm::vec3(1.0f, 0.35f, 0.45f)};
const char* kMethodName[] = {N_("all"), N_("Euler lerp"), N_("slerp"), N_("nlerp"), N_("matrix lerp")};
const glm::vec3 kLockColor(1.0f, 0.85f, 0.2f), kAxisColor(0.95f, 0.4f, 0.9f);
constexpr float kBodyScale = 1.5f;  // the aircraft in the orientation and path views

// The synthesis table: rows, columns, the seed's answers, and the preset behind each cell.
const char* kTableRow[] = {"Non-ambigüité", "Linéarité", "Continuité", "Compacité"};
const char* kTableCol[] = {"Euler", "Axe-angle", "Quaternions", "Matrice"};
const char* kTableCell[4][4] = {{"Non", "Non", "Non", "Oui"}, {"Oui", "Non", "Non", "Oui"},
                                {"Non", "Non", "Oui", "Non"}, {"3", "3 (4)", "4", "9"}};
const char* kCellPreset[4][4] = {
    {"two_euler_triplets", "axis_angle_half_turn", "q_and_minus_q", "matrix_one_rotation"},
    {"euler_one_axis", "axis_angle_composition", "quaternion_chord", "matrix_linear"},
    {"path_euler_jump", "path_axis_flip", "path_quaternion_smooth", "matrix_lerp"},
    {"compactness", "compactness", "compactness", "compactness"}};
const char* kCellNote[4][4] = {
    {N_("Two Euler triplets, one matrix: (θ1, θ2, θ3) and (θ1 + π, π − θ2, θ3 + π); at the lock, infinitely many."),
     N_("(u, θ) and (−u, −θ) are one rotation; at θ = π, (u, π) and (−u, π); at θ = 0 any axis."),
     N_("Q and −Q give the same matrix: every rotation has two quaternions."),
     N_("One rotation, one matrix: both Euler triplets above give these nine entries.")},
    {N_("One angle varying on its own is a rotation about one axis at constant speed: Euler lerp is exact there."),
     N_("Composing is not adding: R(u1, θ1)·R(u2, θ2) ≠ R(θ1·u1 + θ2·u2)."),
     N_("(1 − t)·Q0 + t·Q1 leaves the unit sphere (‖·‖ < 1): it must be renormalised, and its speed is not constant."),
     N_("v' = R·v is linear: R·(a + b) = R·a + R·b, and composing is a product.")},
    {N_("A smooth motion through the lock: the angles read back jump (θ1, θ3 by 180°)."),
     N_("A smooth turn through θ = π: the axis read back flips to −u and θ comes back down."),
     N_("The same turn: choosing Q or −Q continuously, the quaternion varies smoothly."),
     N_("Interpolating the nine entries: halfway between rotations 90° apart, det = 0.5: not a rotation.")},
    {N_("3 numbers: θ1, θ2, θ3."), N_("3 numbers θ·u (4 with u and θ apart)."), N_("4 numbers w, x, y, z with ‖Q‖ = 1."),
     N_("9 numbers for 3 degrees of freedom.")}};
const std::vector<std::string> kFocusChoices = {
    "none", "ambiguity_euler", "ambiguity_axis_angle", "ambiguity_quaternion", "ambiguity_matrix",
    "linearity_euler", "linearity_axis_angle", "linearity_quaternion", "linearity_matrix",
    "continuity_euler", "continuity_axis_angle", "continuity_quaternion", "continuity_matrix", "compactness"};

// Symbols of the three angles, per sequence (ZYX: yaw, pitch, roll; XYZ: the slide's α, β, γ).
const char* angleSymbol(EulerSequence s, int n) {
    static const char* zyx[] = {"ψ", "θ", "φ"};
    static const char* xyz[] = {"α", "β", "γ"};
    static const char* zxz[] = {"ψ", "θ", "φ"};
    return s == EulerSequence::ZYX ? zyx[n] : s == EulerSequence::XYZ ? xyz[n] : zxz[n];
}
const char* axisName(Axis a) { return a == Axis::I ? "i" : a == Axis::J ? "j" : "k"; }

// "w + x.i − y.j + z.k", as the slide writes Q.
std::string quatText(const glm::quat& q) {
    auto term = [](float v, const char* unit) { return std::string(v < 0.0f ? " − " : " + ") + num(std::fabs(v), 3) + unit; };
    return num(q.w, 3) + term(q.x, ".i") + term(q.y, ".j") + term(q.z, ".k");
}

float deg(float rad) { return rad * 180.0f / 3.14159265f; }
float rad(float degrees) { return degrees * 3.14159265f / 180.0f; }
glm::vec3 rad(const glm::vec3& degrees) { return degrees * (3.14159265f / 180.0f); }


// An asymmetric aircraft in the course frame: nose along i (yellow tip), left wing +j (red),
// right wing −j (green), fin along +k (blue).
ms::geometry::MeshData makeAircraft() {
    ms::geometry::MeshData mesh;
    auto box = [&](glm::vec3 centre, glm::vec3 size, glm::vec3 color) {
        ms::geometry::MeshData b = ms::geometry::makeCube(color);
        for (auto& v : b.vertices) v.position = centre + v.position * size;
        mesh.append(b);
    };
    box({0.0f, 0.0f, 0.0f}, {1.6f, 0.22f, 0.22f}, {0.85f, 0.85f, 0.88f});     // fuselage
    box({0.88f, 0.0f, 0.0f}, {0.2f, 0.15f, 0.15f}, {1.0f, 0.8f, 0.2f});       // nose
    box({0.1f, 0.55f, 0.0f}, {0.45f, 0.9f, 0.05f}, {0.9f, 0.25f, 0.25f});     // left wing
    box({0.1f, -0.55f, 0.0f}, {0.45f, 0.9f, 0.05f}, {0.25f, 0.8f, 0.35f});    // right wing
    box({-0.68f, 0.0f, 0.26f}, {0.28f, 0.04f, 0.34f}, {0.35f, 0.55f, 1.0f});  // fin
    box({-0.7f, 0.0f, 0.0f}, {0.22f, 0.62f, 0.04f}, {0.7f, 0.7f, 0.72f});     // tailplane
    return mesh;
}

// A gimbal ring: a torus in the local xz plane, with knobs at +x (its own pivot) and +z (the next
// ring's pivot) that show how far it has turned: without them a ring turned by 180° looks the
// same (the second Euler triplet). One mesh, one draw call.
ms::geometry::MeshData makeRing() {
    ms::geometry::MeshData mesh = ms::geometry::makeTorus(1.0f, 0.03f, 72, 10);
    for (const glm::vec3 at : {glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f)}) {
        ms::geometry::MeshData knob = ms::geometry::makeCube(glm::vec3(1.0f));
        for (auto& v : knob.vertices) v.position = at + v.position * 0.09f;
        mesh.append(knob);
    }
    return mesh;
}

// A multi-series plot over t in [0, 1] with a marker at `t`, drawn with ImGui.
void plot(const char* title, const std::vector<std::vector<float>>& series, const std::vector<glm::vec3>& colors,
          float yMin, float yMax, float t) {
    ImGui::TextUnformatted(title);
    const ImVec2 size(ImGui::GetContentRegionAvail().x, ImGui::GetTextLineHeight() * 4.0f);
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(o, ImVec2(o.x + size.x, o.y + size.y), IM_COL32(30, 32, 38, 255));
    auto y = [&](float v) { return o.y + size.y * (1.0f - (std::clamp(v, yMin, yMax) - yMin) / (yMax - yMin)); };
    if (yMin < 0.0f && yMax > 0.0f) draw->AddLine(ImVec2(o.x, y(0.0f)), ImVec2(o.x + size.x, y(0.0f)), IM_COL32(80, 80, 90, 255));
    for (size_t s = 0; s < series.size(); ++s) {
        std::vector<ImVec2> pts;
        for (size_t i = 0; i < series[s].size(); ++i)
            pts.emplace_back(o.x + size.x * float(i) / float(series[s].size() - 1), y(series[s][i]));
        const glm::vec3 c = colors[s % colors.size()];
        draw->AddPolyline(pts.data(), int(pts.size()), IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), 255), 0, 1.5f);
    }
    draw->AddLine(ImVec2(o.x + size.x * t, o.y), ImVec2(o.x + size.x * t, o.y + size.y), IM_COL32(255, 255, 255, 120));
    ImGui::Dummy(size);
}

class Rotations : public ms::Demo {
public:
    Rotations() {
        camera.yawDeg = 40.0f;
        camera.pitchDeg = 20.0f;
        camera.distance = 9.5f;
    }

    void declareParams(ms::Params& p) override {
        params_ = &p;
        // Every widget is drawn by drawUi() next to the mathematics it changes, hence hidden().
        p.addEnum("view", &view_, {N_("orientation"), N_("interpolate"), N_("path")}, kOrientation).hidden().help("what the scene shows");
        p.addEnum("convention", &sequence_, {N_("zyx"), N_("xyz"), N_("zxz")}, 0).hidden()
            .help("Z-Y-X yaw-pitch-roll (aeronautical), X-Y-Z Cardan, Z-X-Z proper Euler");
        p.addEnum("frame", &frame_, {N_("intrinsic"), N_("extrinsic")}, 0).hidden().help("about the moving body axes, or the fixed world axes");
        p.addEnum("edit", &edit_, {N_("euler"), N_("axis_angle"), N_("quaternion"), N_("matrix")}, kEuler).hidden()
            .help("the representation being edited; the other three follow");
        p.addVec3("euler_deg", &eulerDeg_, {30.0f, 20.0f, 10.0f}, -360.0f, 360.0f).unit("°").hidden().label("θ1 θ2 θ3");
        p.addVec3("axis", &axis_, {0.0f, 0.0f, 1.0f}, -1.0f, 1.0f).hidden().label("u").help("rotation axis (normalised)");
        p.addFloat("angle_deg", &angleDeg_, 0.0f, -360.0f, 360.0f).unit("°").hidden().label("θ");
        p.addVec4("quat", &quatWxyz_, {1.0f, 0.0f, 0.0f, 0.0f}, -1.0f, 1.0f).hidden().label("w x y z");
        p.addVec3("matrix_row1", &rows_[0], {1.0f, 0.0f, 0.0f}, -2.0f, 2.0f).hidden().label("r1•");
        p.addVec3("matrix_row2", &rows_[1], {0.0f, 1.0f, 0.0f}, -2.0f, 2.0f).hidden().label("r2•");
        p.addVec3("matrix_row3", &rows_[2], {0.0f, 0.0f, 1.0f}, -2.0f, 2.0f).hidden().label("r3•");
        p.addBool("show_gimbal", &showGimbal_, true).hidden().label("gimbal");
        p.addBool("show_axis", &showAxis_, true).hidden().label("axis u");
        p.addBool("show_alternative", &showAlternative_, false).hidden().label("second Euler triplet");
        p.addBool("manoeuvre", &manoeuvre_, false).hidden().label("ghosts θ1 + δ, θ3 ± δ");
        p.addFloat("manoeuvre_deg", &manoeuvreDeg_, 25.0f, 0.0f, 90.0f).unit("°").hidden().label("δ");
        p.addBool("quat_ghost", &quatGhost_, false).hidden().label("turn by δ about the lost axis n (quaternion)");
        p.addVec3("key0_deg", &key0Deg_, {-60.0f, 10.0f, 0.0f}, -360.0f, 360.0f).unit("°").hidden().label("key 0");
        p.addVec3("key1_deg", &key1Deg_, {80.0f, 50.0f, 70.0f}, -360.0f, 360.0f).unit("°").hidden().label("key 1");
        p.addFloat("t", &t_, 0.5f, 0.0f, 1.0f).hidden().label("t");
        p.addBool("play", &play_, false).hidden().label("play");
        p.addEnum("method", &method_, {N_("all"), N_("euler"), N_("slerp"), N_("nlerp"), N_("matrix")}, kAll).hidden().label("method");
        p.addBool("shortest_path", &shortest_, true).hidden().label("shortest path (−Q1 when Q0·Q1 < 0)");
        p.addVec3("path_axis", &pathAxis_, {0.0f, 0.0f, 1.0f}, -1.0f, 1.0f).hidden().label("path axis");
        p.addFloat("path_turn_deg", &pathTurnDeg_, 360.0f, -720.0f, 720.0f).unit("°").turn().hidden().label("path turn");
        p.addEnum("focus", &focus_, kFocusChoices, 0).hidden().help("the synthesis-table cell being demonstrated");

        const std::vector<std::pair<std::string, std::string>> interp = {
            {N_("view"), N_("interpolate")}, {"camera_distance", "10.5"}, {"camera_yaw", "8"}, {"camera_pitch", "12"}};
        auto with = [](std::vector<std::pair<std::string, std::string>> base, std::vector<std::pair<std::string, std::string>> more) {
            base.insert(base.end(), more.begin(), more.end());
            return base;
        };
        p.addPreset("yaw_pitch_roll", "Aeronautical yaw, pitch, roll (Z-Y-X intrinsic)", {});
        p.addPreset("cardan_xyz", "Cardan angles α, β, γ (X-Y-Z intrinsic)", {{"convention", "xyz"}});
        p.addPreset("euler_zxz", "Proper Euler angles: precession, nutation, spin (Z-X-Z)", {{"convention", "zxz"}, {"euler_deg", "30,50,20"}});
        p.addPreset("extrinsic_zyx", "The same numbers about the fixed axes (Z-Y-X extrinsic)", {{"frame", "extrinsic"}});
        p.addPreset("gimbal_lock", "Gimbal lock: pitch 90°, u1 ∥ u3, rank J = 2",
                    {{"euler_deg", "30,90,10"}, {"manoeuvre", "true"}, {"show_axis", "false"}, {"camera_yaw", "65"}, {"camera_pitch", "25"}});
        p.addPreset("gimbal_away", "The same manoeuvre away from the lock: two different motions",
                    {{"euler_deg", "30,30,10"}, {"manoeuvre", "true"}, {"show_axis", "false"}, {"camera_yaw", "65"}, {"camera_pitch", "25"}});
        p.addPreset("gimbal_quaternion", "At the lock a quaternion still turns about the lost axis n",
                    {{"euler_deg", "30,90,10"}, {"manoeuvre", "true"}, {"quat_ghost", "true"}, {"show_axis", "false"}, {"camera_yaw", "65"},
                     {"camera_pitch", "25"}});
        p.addPreset("interpolate_all", "Euler lerp, slerp, nlerp, matrix lerp side by side", interp);
        p.addPreset("slerp_vs_euler", "Slerp turns at constant speed, Euler lerp does not",
                    with(interp, {{"key0_deg", "0,0,0"}, {"key1_deg", "90,80,90"}, {"t", "0.3"}}));
        p.addPreset("shortest_path", "Shortest path: Q0·Q1 < 0, slerp to −Q1 (160°)",
                    with(interp, {{"key0_deg", "-100,0,0"}, {"key1_deg", "100,0,0"}, {"method", "slerp"}, {"camera_distance", "7"}}));
        p.addPreset("long_path", "Long path: slerp to Q1 itself (200°)",
                    with(interp, {{"key0_deg", "-100,0,0"}, {"key1_deg", "100,0,0"}, {"method", "slerp"},
                                  {"shortest_path", "false"}, {"camera_distance", "7"}}));
        // One preset per cell of the synthesis table.
        p.addPreset("two_euler_triplets", "Table · Euler ambiguous: two triplets, one matrix",
                    {{"show_alternative", "true"}, {"show_axis", "false"}, {"focus", "ambiguity_euler"}, {"camera_yaw", "70"},
                     {"camera_pitch", "35"}});
        p.addPreset("axis_angle_half_turn", "Table · axis-angle ambiguous: (u, 180°) = (−u, 180°)",
                    {{"edit", "axis_angle"}, {"axis", "0.6,0,0.8"}, {"angle_deg", "180"}, {"show_gimbal", "false"},
                     {"focus", "ambiguity_axis_angle"}});
        p.addPreset("q_and_minus_q", "Table · quaternion ambiguous: Q and −Q",
                    {{"edit", "quaternion"}, {"quat", "-0.8,0.2,-0.4,-0.4"}, {"show_gimbal", "false"}, {"focus", "ambiguity_quaternion"}});
        p.addPreset("matrix_one_rotation", "Table · matrix not ambiguous: one rotation, one matrix",
                    {{"edit", "matrix"}, {"matrix_row1", "0.813,-0.441,0.380"}, {"matrix_row2", "0.470,0.882,0.018"},
                     {"matrix_row3", "-0.342,0.163,0.925"}, {"show_alternative", "true"}, {"focus", "ambiguity_matrix"}});
        p.addPreset("euler_one_axis", "Table · Euler linear: one angle varying alone",
                    with(interp, {{"key0_deg", "-60,20,0"}, {"key1_deg", "90,20,0"}, {"focus", "linearity_euler"}}));
        p.addPreset("axis_angle_composition", "Table · axis-angle not linear: composing is not adding",
                    {{"edit", "axis_angle"}, {"axis", "1,0,0"}, {"angle_deg", "90"}, {"focus", "linearity_axis_angle"}});
        p.addPreset("quaternion_chord", "Table · quaternion not linear: the chord leaves ‖Q‖ = 1",
                    with(interp, {{"method", "nlerp"}, {"key0_deg", "0,0,0"}, {"key1_deg", "170,0,0"}, {"camera_distance", "7"},
                                  {"focus", "linearity_quaternion"}}));
        p.addPreset("matrix_linear", "Table · matrix linear: R·(a + b) = R·a + R·b",
                    {{"edit", "matrix"}, {"matrix_row1", "0,-1,0"}, {"matrix_row2", "1,0,0"}, {"matrix_row3", "0,0,1"},
                     {"show_gimbal", "false"}, {"focus", "linearity_matrix"}});
        p.addPreset("path_euler_jump", "Table · Euler not continuous: a smooth pitch through the lock",
                    {{"view", "path"}, {"key0_deg", "30,40,0"}, {"path_axis", "-0.5,0.866,0"}, {"path_turn_deg", "100"},
                     {"t", "0.6"}, {"show_axis", "false"}, {"focus", "continuity_euler"}});
        p.addPreset("path_axis_flip", "Table · axis-angle not continuous: the axis flips at θ = π",
                    {{"view", "path"}, {"key0_deg", "0,15,0"}, {"t", "0.55"}, {"show_gimbal", "false"}, {"focus", "continuity_axis_angle"}});
        p.addPreset("path_quaternion_smooth", "Table · quaternion continuous: Q(t) chosen without jumps",
                    {{"view", "path"}, {"key0_deg", "0,15,0"}, {"t", "0.55"}, {"show_gimbal", "false"}, {"focus", "continuity_quaternion"}});
        p.addPreset("matrix_lerp", "Table · matrix not continuous: element-wise lerp, det = 0.5",
                    with(interp, {{"method", "matrix"}, {"key0_deg", "0,0,0"}, {"key1_deg", "90,0,0"}, {"camera_distance", "7"},
                                  {"focus", "continuity_matrix"}}));
        p.addPreset("compactness", "Table · compactness: 3, 3 (4), 4 and 9 numbers", {{"focus", "compactness"}});
        // What the class should notice at each step (lecture mode L, --list-presets).
        p.caption("yaw_pitch_roll", "Euler angles as aeronautics uses them: a triplet of rotations about the elementary axes, yaw, pitch and roll. Only 3 parameters.");
        p.caption("cardan_xyz", "Cardan angles: the same idea in another order of axes (X-Y-Z), so the same three numbers give another rotation.");
        p.caption("euler_zxz", "Proper Euler angles turn about the first axis again (Z-X-Z): one more of the different conventions the slide warns about.");
        p.caption("extrinsic_zyx", "The same numbers about the fixed axes instead of the moving ones: the extrinsic order is the intrinsic product reversed.");
        p.caption("gimbal_lock", "At a pitch of 90° the first and last axes line up: two angles do the same thing and one rotation is lost, rank J = 2.");
        p.caption("gimbal_away", "The same manoeuvre away from the lock: changing the yaw and changing the roll are two different motions again.");
        p.caption("gimbal_quaternion", "At the lock a quaternion still turns the object about the lost axis n: the trouble lies in the representation, not in the rotation.");
        p.caption("interpolate_all", "Four ways from one orientation to another: the quaternions' slerp is the one that animates smoothly, as the slide says.");
        p.caption("slerp_vs_euler", "Slerp turns at a constant angular speed along the shortest arc; interpolating the Euler angles wobbles and changes speed.");
        p.caption("shortest_path", "Q and −Q are the same rotation: when Q0·Q1 < 0, slerp towards −Q1 takes the short way (160°).");
        p.caption("long_path", "Slerp towards Q1 itself goes the long way round (200°): the same final orientation after a longer turn.");
        p.caption("two_euler_triplets", "Euler angles are ambiguous: two different triplets give one and the same matrix.");
        p.caption("axis_angle_half_turn", "Axis-angle is ambiguous: a half turn about u is the same rotation as a half turn about −u.");
        p.caption("q_and_minus_q", "Quaternions are ambiguous: Q and −Q give the same rotation.");
        p.caption("matrix_one_rotation", "The matrix is not ambiguous: one rotation, exactly one matrix.");
        p.caption("euler_one_axis", "Euler angles are linear in the table's sense: one angle varying alone turns the object steadily about one axis.");
        p.caption("axis_angle_composition", "Axis-angle is not linear: composing two rotations is not adding their axis-angle vectors.");
        p.caption("quaternion_chord", "Quaternions are not linear: the straight chord from Q0 to Q1 leaves the unit sphere, ‖Q‖ < 1 in between.");
        p.caption("matrix_linear", "The matrix is linear: R·(a + b) = R·a + R·b, rotating a sum is summing the rotated vectors.");
        p.caption("path_euler_jump", "Euler angles break continuity: a smooth pitch through the lock makes the yaw and the roll jump.");
        p.caption("path_axis_flip", "Axis-angle breaks continuity: as θ passes π the axis flips over to −u.");
        p.caption("path_quaternion_smooth", "Quaternions preserve continuity: Q(t) can always be chosen without a jump, the one « yes » of that row of the table.");
        p.caption("matrix_lerp", "Matrices break continuity: interpolating element by element leaves the rotations, det = 0.5 halfway.");
        p.caption("compactness", "Compactness: Euler angles take 3 numbers, axis-angle 3 (4), a quaternion 4 and a matrix 9.");
        last_ = snapshot();  // the defaults: a later change of one representation alone means "edit that one"
    }

    void init() override {
        body_ = &loadProgram("body.vert", "body.frag");
        aircraft_.upload(makeAircraft());
        ring_.upload(makeRing());
    }

    void update(float dt) override {
        if (play_) t_ = std::fmod(t_ + 0.25f * dt, 1.0f);
    }
    bool animating() const override { return play_; }

    void render(const ms::Frame& f) override {
        sync();
        body_->use();
        body_->set("u_view", f.view);
        body_->set("u_proj", f.proj);
        auto& g = gizmos();
        if (view_ == kOrientation) renderOrientation(g);
        else if (view_ == kInterpolate) renderInterpolation(g);
        else renderPath(g);
    }

    void drawUi() override;

private:
    EulerConvention convention() const { return {EulerSequence(sequence_), EulerFrame(frame_)}; }

    // The one being edited gives the rotation; the other three are recomputed from it. A
    // representation changed on its own (a widget, --set) becomes the one being edited.
    void sync() {
        const Snapshot now = snapshot();
        int changed = -1, count = 0;
        if (now.euler != last_.euler) changed = kEuler, ++count;
        if (now.axis != last_.axis || now.angle != last_.angle) changed = kAxisAngle, ++count;
        if (now.quat != last_.quat) changed = kQuaternion, ++count;
        if (now.rows != last_.rows) changed = kMatrix, ++count;
        if (count == 1) edit_ = changed;
        const EulerConvention c = convention();
        if (edit_ == kEuler) {
            q_ = eulerToQuat(rad(eulerDeg_), c);
            r_ = eulerToMatrix(rad(eulerDeg_), c);
        } else if (edit_ == kAxisAngle) {
            q_ = axisAngleToQuat({axis_, rad(angleDeg_)});
            r_ = axisAngleToMatrix({axis_, rad(angleDeg_)});
        } else if (edit_ == kQuaternion) {
            q_ = quatNormalize(glm::quat(quatWxyz_.x, quatWxyz_.y, quatWxyz_.z, quatWxyz_.w));
            r_ = quatToMatrix(q_);
        } else {
            r_ = mat3FromRows(rows_[0].x, rows_[0].y, rows_[0].z, rows_[1].x, rows_[1].y, rows_[1].z, rows_[2].x, rows_[2].y, rows_[2].z);
            q_ = matrixToQuat(r_);
        }
        euler_ = edit_ == kEuler ? EulerResult{rad(eulerDeg_), atGimbalLock(rad(eulerDeg_), c), alternativeEuler(rad(eulerDeg_), c.sequence)}
                                 : matrixToEuler(r_, c);
        axisAngle_ = edit_ == kMatrix ? matrixToAxisAngle(r_) : quatToAxisAngle(q_);
        if (edit_ != kEuler) eulerDeg_ = glm::degrees(euler_.anglesRad);
        if (edit_ != kAxisAngle) axis_ = axisAngle_.axisAngle.axis, angleDeg_ = deg(axisAngle_.axisAngle.angleRad);
        if (edit_ != kQuaternion) quatWxyz_ = {q_.w, q_.x, q_.y, q_.z};
        if (edit_ != kMatrix)
            for (int row = 0; row < 3; ++row) rows_[row] = {at(r_, row, 0), at(r_, row, 1), at(r_, row, 2)};
        last_ = snapshot();
    }

    void drawBody(const glm::mat3& r, const glm::vec3& centre, float scale, const glm::vec3& tint, float tintMix, float alpha) {
        const glm::mat4 model = glm::translate(glm::mat4(1.0f), toGl(centre)) * kCourseToGl * glm::mat4(r) *
                                glm::scale(glm::mat4(1.0f), glm::vec3(scale));
        body_->set("u_model", model);
        body_->set("u_normalMatrix", ms::math::cofactor(glm::mat3(model)));
        body_->set("u_tint", tint);
        body_->set("u_tintMix", tintMix);
        body_->set("u_alpha", alpha);
        if (alpha < 1.0f) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }
        aircraft_.draw();
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }

    // The gimbal of the convention: ring n turns about u_n and carries ring n + 1's pivots.
    // Extrinsic X-Y-Z is intrinsic Z-Y-X with the angles reversed: the outer ring is then θ3's.
    void drawGimbal(const glm::vec3& anglesRad, float alpha, bool labels) {
        auto& g = gizmos();
        const EulerConvention c = convention();
        const bool ex = c.frame == EulerFrame::Extrinsic;
        const EulerSequence seq = ex ? reversedSequence(c.sequence) : c.sequence;
        const auto axes = eulerAxes(seq);
        const glm::vec3 angles = ex ? glm::vec3(anglesRad.z, anglesRad.y, anglesRad.x) : anglesRad;
        const auto u = gimbalAxes(anglesRad, c);
        const bool lock = atGimbalLock(anglesRad, c);
        glm::mat3 frame(1.0f);
        for (int n = 0; n < 3; ++n) {
            frame = frame * elementaryRotation(axes[n], angles[n]);
            const int angleIndex = ex ? 2 - n : n;
            // The ring's plane holds its pivot axis and the next ring's pivots.
            const Axis next = n < 2 ? axes[n + 1] : Axis(3 - int(axes[1]) - int(axes[2]));
            const glm::vec3 p = axisVector(axes[n]), q = axisVector(next);
            const glm::mat3 basis(p, glm::cross(q, p), q);  // torus plane xz -> span(p, q), right-handed
            const float radius = 2.3f - 0.3f * float(n);
            const glm::mat4 model = kCourseToGl * glm::mat4(frame * basis) * glm::scale(glm::mat4(1.0f), glm::vec3(radius));
            body_->set("u_model", model);
            body_->set("u_normalMatrix", ms::math::cofactor(glm::mat3(model)));
            body_->set("u_tint", kAngleColor[size_t(angleIndex)]);
            body_->set("u_tintMix", 1.0f);
            body_->set("u_alpha", alpha);
            if (alpha < 1.0f) {
                glEnable(GL_BLEND);
                glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
                glDepthMask(GL_FALSE);
            }
            ring_.draw();
            glDisable(GL_BLEND);
            glDepthMask(GL_TRUE);
            if (!labels) continue;
            const glm::vec3 axis = u[size_t(angleIndex)];
            const bool aligned = lock && angleIndex != 1;
            const glm::vec3 color = aligned ? kLockColor : kAngleColor[size_t(angleIndex)];
            if (aligned) g.arrow(toGl(-axis * (radius + 0.5f)), toGl(axis * (radius + 0.5f)), color, 0.02f);
            else g.line(toGl(-axis * (radius + 0.3f)), toGl(axis * (radius + 0.3f)), color);
            g.label(toGl(axis * (radius + 0.45f + 0.25f * float(angleIndex == 2))),
                    std::string("u") + char('1' + angleIndex) + " " + angleSymbol(c.sequence, angleIndex), color);
        }
        if (labels && lock) g.label(toGl(glm::vec3(0.0f, 0.0f, -2.9f)), _("u1 ∥ u3: one degree of freedom lost"), kLockColor);
    }

    // A sphere drawn as three great circles (lines are one draw call; a blended sphere costs
    // llvmpipe several milliseconds of fill).
    void sphereCircles(ms::geometry::Gizmos& g, const glm::vec3& centre, float radius, const glm::vec3& color) {
        for (int plane = 0; plane < 3; ++plane) {
            const glm::vec3 a = axisVector(Axis(plane)), b = axisVector(Axis((plane + 1) % 3));
            for (int i = 0; i < 64; ++i) {
                const float s0 = 6.2831853f * float(i) / 64.0f, s1 = 6.2831853f * float(i + 1) / 64.0f;
                g.line(toGl(centre + radius * (std::cos(s0) * a + std::sin(s0) * b)),
                       toGl(centre + radius * (std::cos(s1) * a + std::sin(s1) * b)), color);
            }
        }
    }

    void drawCourseAxes(float length) {
        auto& g = gizmos();
        const char* names[] = {"i", "j", "k"};
        for (int a = 0; a < 3; ++a) {
            const glm::vec3 e = axisVector(Axis(a));
            const glm::vec3 color = a == 0 ? glm::vec3(0.9f, 0.3f, 0.3f) : a == 1 ? glm::vec3(0.3f, 0.8f, 0.35f) : glm::vec3(0.35f, 0.5f, 1.0f);
            g.arrow(glm::vec3(0.0f), toGl(e * length), color, 0.015f);
            g.label(toGl(e * (length + 0.2f)), names[a], color);
        }
    }

    void renderOrientation(ms::geometry::Gizmos& g) {
        drawCourseAxes(3.0f);
        drawBody(r_, glm::vec3(0.0f), kBodyScale, glm::vec3(1.0f), 0.0f, 1.0f);
        const EulerConvention c = convention();
        if (showGimbal_) drawGimbal(euler_.anglesRad, 1.0f, true);
        if (showAxis_ && !axisAngle_.axisUndefined) {
            const glm::vec3 u = axisAngle_.axisAngle.axis;
            g.dashedLine(toGl(-u * 2.9f), glm::vec3(0.0f), kAxisColor);
            g.arrow(glm::vec3(0.0f), toGl(u * 2.9f), kAxisColor, 0.02f);
            g.point(toGl(u * 2.9f), kAxisColor, 0.07f);
            g.label(toGl(u * 3.15f), "u, θ = " + num(deg(axisAngle_.axisAngle.angleRad), 1) + "°", kAxisColor);
            sphereCircles(g, glm::vec3(0.0f), 2.9f, kAxisColor * 0.45f);
        }
        if (showAlternative_ && !euler_.gimbalLock) drawGimbal(euler_.alternativeRad, 0.35f, false);
        if (manoeuvre_) {
            const float d = rad(manoeuvreDeg_);
            drawBody(eulerToMatrix(euler_.anglesRad + glm::vec3(d, 0, 0), c), glm::vec3(0.0f), kBodyScale, kAngleColor[0], 0.8f, 0.45f);
            drawBody(eulerToMatrix(euler_.anglesRad + glm::vec3(0, 0, thirdSign() * d), c), glm::vec3(0.0f), kBodyScale, kAngleColor[2],
                     0.8f, 0.45f);
            if (euler_.gimbalLock && quatGhost_) {
                drawBody(quatToMatrix(quatMultiply(axisAngleToQuat({lostAxis(), d}), q_)), glm::vec3(0.0f), kBodyScale, kAxisColor, 0.8f, 0.45f);
                g.arrow(glm::vec3(0.0f), toGl(lostAxis() * 2.6f), kAxisColor, 0.02f);
                g.label(toGl(lostAxis() * 2.85f), "n = u1 × u2", kAxisColor);
            }
        }
    }

    // θ3 is moved by ±δ so that both ghosts turn the same way about u1 when u1 ∥ u3 (u1·u3 = ±1).
    float thirdSign() const {
        const auto u = gimbalAxes(euler_.anglesRad, convention());
        return glm::dot(u[0], u[2]) < 0.0f ? -1.0f : 1.0f;
    }

    // At the lock, the direction no combination of angle rates reaches.
    glm::vec3 lostAxis() const {
        const auto u = gimbalAxes(euler_.anglesRad, convention());
        return glm::normalize(glm::cross(u[0], u[1]));
    }

    // The rotation each method gives at t, as a matrix (matrix lerp: not a rotation).
    glm::mat3 interpolated(int method, float t) const {
        const EulerConvention c = convention();
        const glm::quat q0 = eulerToQuat(rad(key0Deg_), c), q1 = eulerToQuat(rad(key1Deg_), c);
        switch (method) {
            case kEulerLerp: return eulerToMatrix(eulerLerp(rad(key0Deg_), rad(key1Deg_), t), c);
            case kSlerp: return quatToMatrix(slerp(q0, q1, t, shortest_).q);
            case kNlerp: return quatToMatrix(nlerp(q0, q1, t, shortest_).q);
            default: return matrixLerp(eulerToMatrix(rad(key0Deg_), c), eulerToMatrix(rad(key1Deg_), c), t);
        }
    }

    std::vector<int> shownMethods() const {
        if (method_ != kAll) return {method_};
        return {kEulerLerp, kSlerp, kNlerp, kMatrixLerp};
    }

    // The trail of the nose (a point of the body) on a sphere of radius 1.3, for t in [0, 1].
    void trail(ms::geometry::Gizmos& g, int method, const glm::vec3& centre, const glm::vec3& color) {
        glm::vec3 prev = centre + 1.3f * (interpolated(method, 0.0f) * glm::vec3(1, 0, 0));
        for (int i = 1; i <= 64; ++i) {
            const glm::vec3 p = centre + 1.3f * (interpolated(method, float(i) / 64.0f) * glm::vec3(1, 0, 0));
            g.line(toGl(prev), toGl(p), color);
            prev = p;
        }
    }

    void renderInterpolation(ms::geometry::Gizmos& g) {
        const std::vector<int> methods = shownMethods();
        for (size_t k = 0; k < methods.size(); ++k) {
            const int m = methods[k];
            // Four stations on a 2x2 grid (in the i-k plane, facing the default camera), or one in the middle.
            const glm::vec3 centre = methods.size() == 1 ? glm::vec3(0.0f)
                                                         : glm::vec3(k % 2 ? 1.6f : -1.6f, 0.0f, k < 2 ? 1.55f : -1.55f);
            const glm::vec3 color = kMethodColor[size_t(m)];
            if (methods.size() == 1 && m != kSlerp) trail(g, kSlerp, centre, glm::vec3(0.45f));  // slerp's arc, for reference
            trail(g, m, centre, color);
            g.point(toGl(centre + 1.3f * (interpolated(m, 0.0f) * glm::vec3(1, 0, 0))), glm::vec3(0.85f), 0.05f);
            g.point(toGl(centre + 1.3f * (interpolated(m, 1.0f) * glm::vec3(1, 0, 0))), glm::vec3(0.85f), 0.05f);
            g.point(toGl(centre + 1.3f * (interpolated(m, t_) * glm::vec3(1, 0, 0))), color, 0.07f);
            drawBody(interpolated(m, t_), centre, 0.85f, color, 0.3f, 1.0f);
            g.label(toGl(centre + glm::vec3(-1.0f, 0.0f, 1.15f)), _(kMethodName[m]), color);
            sphereCircles(g, centre, 1.3f, color * 0.4f);
        }
    }

    glm::mat3 pathRotation(float t) const {
        return axisAngleToMatrix({pathAxis_, t * rad(pathTurnDeg_)}) * eulerToMatrix(rad(key0Deg_), convention());
    }

    void renderPath(ms::geometry::Gizmos& g) {
        drawCourseAxes(2.6f);
        const glm::vec3 u = glm::length(pathAxis_) > 0.0f ? glm::normalize(pathAxis_) : glm::vec3(0, 0, 1);
        g.arrow(toGl(-u * 2.4f), toGl(u * 2.4f), kLockColor, 0.02f);
        g.label(toGl(u * 2.6f), _("path axis"), kLockColor);
        glm::vec3 prev = 1.8f * (pathRotation(0.0f) * glm::vec3(1, 0, 0));
        for (int i = 1; i <= 96; ++i) {
            const glm::vec3 p = 1.8f * (pathRotation(float(i) / 96.0f) * glm::vec3(1, 0, 0));
            const glm::vec3 color = float(i) / 96.0f <= t_ ? kMethodColor[kSlerp] : glm::vec3(0.55f);
            g.line(toGl(prev), toGl(p), color);
            prev = p;
        }
        drawBody(pathRotation(t_), glm::vec3(0.0f), kBodyScale, glm::vec3(1.0f), 0.0f, 1.0f);
        if (showGimbal_) drawGimbal(matrixToEuler(pathRotation(t_), convention()).anglesRad, 1.0f, true);
        const AxisAngleResult aa = matrixToAxisAngle(pathRotation(t_));
        if (showAxis_ && !aa.axisUndefined) {  // the axis read back from R(t): it flips when θ crosses π
            g.arrow(glm::vec3(0.0f), toGl(aa.axisAngle.axis * 2.9f), kAxisColor, 0.02f);
            g.label(toGl(aa.axisAngle.axis * 3.15f), "u(t), θ = " + num(deg(aa.axisAngle.angleRad), 1) + "°", kAxisColor);
        }
    }

    void drawTable();
    void drawConvention();
    void drawGimbalUi();
    void drawOrientationUi();
    void drawInterpolationUi();
    void drawPathUi();
    void widget(const char* name) { params_->get(name).drawWidget(); }

    struct Snapshot {
        glm::vec3 euler{0.0f}, axis{0.0f};
        float angle = 0.0f;
        glm::vec4 quat{0.0f};
        std::array<glm::vec3, 3> rows{};
    };
    Snapshot snapshot() const { return {eulerDeg_, axis_, angleDeg_, quatWxyz_, {rows_[0], rows_[1], rows_[2]}}; }

    ms::Params* params_ = nullptr;
    ms::gl::Program* body_ = nullptr;
    ms::gl::Mesh aircraft_, ring_;
    int view_ = kOrientation, sequence_ = 0, frame_ = 0, edit_ = kEuler, method_ = kAll, focus_ = 0;
    glm::vec3 eulerDeg_{0.0f}, axis_{0.0f, 0.0f, 1.0f}, key0Deg_{0.0f}, key1Deg_{0.0f}, pathAxis_{0.0f, 0.0f, 1.0f};
    float angleDeg_ = 0.0f, manoeuvreDeg_ = 25.0f, t_ = 0.5f, pathTurnDeg_ = 360.0f;
    glm::vec4 quatWxyz_{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 rows_[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    bool showGimbal_ = true, showAxis_ = true, showAlternative_ = false, manoeuvre_ = false, quatGhost_ = false, play_ = false,
         shortest_ = true;
    // Derived each frame by sync().
    Snapshot last_;
    glm::quat q_{1.0f, 0.0f, 0.0f, 0.0f};
    glm::mat3 r_{1.0f};
    EulerResult euler_;
    AxisAngleResult axisAngle_;
};

void Rotations::drawUi() {
    sync();
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 5.5f);
    widget("view");
    if (focus_ > 0) drawTable();
    if (view_ == kOrientation) drawOrientationUi();
    else if (view_ == kInterpolate) drawInterpolationUi();
    else drawPathUi();
    if (focus_ == 0) drawTable();
    ImGui::PopItemWidth();
}

void Rotations::drawConvention() {
    const EulerConvention c = convention();
    const auto axes = eulerAxes(c.sequence);
    widget("convention");
    widget("frame");
    std::string product = "R = ";
    for (int k = 0; k < 3; ++k) {
        const int n = c.frame == EulerFrame::Intrinsic ? k : 2 - k;
        product += std::string(k ? "·" : "") + "R_" + axisName(axes[size_t(n)]) + "(" + angleSymbol(c.sequence, n) + ")";
    }
    ms::ui::formula(product + "   " + (c.frame == EulerFrame::Intrinsic ? _("about the moving axes") : _("about the fixed axes")));
}

void Rotations::drawGimbalUi() {
    const EulerConvention c = convention();
    ms::ui::heading(_("Gimbal: ω = J·(θ1', θ2', θ3'), J = [u1 u2 u3]"));
    widget("show_gimbal");
    ImGui::SameLine();
    widget("show_axis");
    ImGui::SameLine();
    widget("manoeuvre");
    if (manoeuvre_) widget("manoeuvre_deg");
    const glm::mat3 jac = eulerRateJacobian(euler_.anglesRad, c);
    const SingularValues sv = singularValues(jac);
    if (manoeuvre_) ms::ui::matrix("J", jac, 0, 3);
    ms::ui::formula(ms::i18n::format(_("σ(J) = {1}   rank {2}   det J = {3}"),
                                     {ms::ui::list({num(sv.sigma.x, 3), num(sv.sigma.y, 3), num(sv.sigma.z, 4)}), std::to_string(sv.rank),
                                      num(determinant3(jac), 4)}));
    if (sv.rank < 3) {
        ms::ui::warning(_("Rank 2: moving θ1 or θ3 makes the same motion (red and blue ghosts coincide); no angle rate turns "
                          "about n = u1 × u2."));
        widget("quat_ghost");
        if (quatGhost_) {
            const float d = rad(manoeuvreDeg_);
            const EulerResult e = quatToEuler(quatMultiply(axisAngleToQuat({lostAxis(), d}), q_), c);
            ms::ui::formula(ms::i18n::format(_("Q' = (cos δ/2 + sin δ/2·n)·Q turns by δ about n: no lock for the quaternion. Its Euler angles "
                                               "change by {1}: a jump, not a small step."),
                                             {ms::ui::list({num(deg(wrapAngleRad(e.anglesRad.x - euler_.anglesRad.x)), 1) + "°",
                                                            num(deg(e.anglesRad.y - euler_.anglesRad.y), 1) + "°",
                                                            num(deg(wrapAngleRad(e.anglesRad.z - euler_.anglesRad.z)), 1) + "°"})}));
        }
    } else if (manoeuvre_) {
        ms::ui::note(_("Ghosts: θ1 + δ (red) and θ3 ± δ (blue): two different motions away from the lock."));
    }
}

void Rotations::drawOrientationUi() {
    const EulerConvention c = convention();
    widget("edit");
    if (manoeuvre_) drawGimbalUi();
    // Euler / Cardan
    ms::ui::heading(edit_ == kEuler ? _("Euler / Cardan angles  ← edited") : _("Euler / Cardan angles"));
    drawConvention();
    widget("euler_deg");
    const glm::vec3 a = glm::degrees(euler_.anglesRad), b = glm::degrees(euler_.alternativeRad);
    if (euler_.gimbalLock) {
        ms::ui::warning(ms::i18n::format(_("Gimbal lock: {1}, u1 ∥ u3. Only θ1 + θ3 or θ1 − θ3 is fixed: infinitely many triplets."),
                                         {isProperEuler(c.sequence) ? _("θ2 = 0° or 180°") : "θ2 = ±90°"}));
    } else {
        ms::ui::formula(ms::i18n::format(_("second triplet, same matrix: {1}"), {ms::ui::list({num(b.x, 1) + "°", num(b.y, 1) + "°", num(b.z, 1) + "°"})}));
        widget("show_alternative");
    }
    // Axis-angle
    ms::ui::heading(edit_ == kAxisAngle ? _("Axis-angle  ← edited") : _("Axis-angle"));
    ms::ui::formula(_("R = I + sin θ·[u]× + (1 − cos θ)·[u]×²"));
    widget("axis");
    widget("angle_deg");
    const glm::vec3 u = axisAngle_.axisAngle.axis;
    if (axisAngle_.axisUndefined) ms::ui::warning(_("θ = 0 (mod 360°): the identity, every axis fits"));
    else if (axisAngle_.halfTurn) ms::ui::warning(_("θ = 180°: (u, 180°) and (−u, 180°) are the same rotation"));
    else ms::ui::note(ms::i18n::format(_("the same rotation: (−u, −θ) = {1}"),
                                       {ms::ui::list({ms::ui::list({num(-u.x), num(-u.y), num(-u.z)}), num(-deg(axisAngle_.axisAngle.angleRad), 1) + "°"})}));
    // Quaternion
    ms::ui::heading(edit_ == kQuaternion ? _("Quaternion  ← edited") : _("Quaternion"));
    widget("quat");
    const glm::quat mq(-q_.w, -q_.x, -q_.y, -q_.z);
    ms::ui::formula("Q = " + quatText(q_));
    float qDiff = 0.0f;
    const glm::mat3 rq = quatToMatrix(q_), rmq = quatToMatrix(mq);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) qDiff = std::fmax(qDiff, std::fabs(rq[i][j] - rmq[i][j]));
    ms::ui::formula("−Q = " + quatText(mq) + ",  max |R(Q) − R(−Q)| = " + num(qDiff, 6));
    if (edit_ == kQuaternion && std::fabs(glm::length(quatWxyz_) - 1.0f) > 1e-3f)
        ms::ui::warning(ms::i18n::format(_("‖Q‖ = {1}: divided by its norm before use"), {num(glm::length(quatWxyz_), 3)}));
    // Matrix
    ms::ui::heading(edit_ == kMatrix ? _("Rotation matrix  ← edited") : _("Rotation matrix"));
    widget("matrix_row1");
    widget("matrix_row2");
    widget("matrix_row3");
    const float err = orthonormalityError(r_), det = determinant3(r_);
    ms::ui::formula("‖RᵀR − I‖ = " + num(err, 4) + "    det R = " + num(det, 4));
    if (err > 1e-3f || std::fabs(det - 1.0f) > 1e-3f)
        ms::ui::warning(_("Not a rotation: 9 numbers but only 3 degrees of freedom. The other three read its entries as if it were one."));
    if (focus_ == 8) {
        const glm::vec3 va(1, 0, 0), vb(0, 1, 1);
        ms::ui::vector("a = (1, 0, 0), b = (0, 1, 1):  R·(a + b)", r_ * (va + vb));
        ms::ui::vector("R·a + R·b", r_ * va + r_ * vb);
    }
    if (focus_ == 6) {
        const AxisAngle a1{{1, 0, 0}, rad(90.0f)}, a2{{0, 1, 0}, rad(90.0f)};
        const AxisAngleResult composed = matrixToAxisAngle(axisAngleToMatrix(a1) * axisAngleToMatrix(a2));
        const glm::vec3 sum = a1.axis * a1.angleRad + a2.axis * a2.angleRad, su = glm::normalize(sum);
        ms::ui::heading(_("Composing is not adding"));
        ms::ui::formula("R(i, 90°)·R(j, 90°) = R(u, θ), u = " + ms::ui::tuple(composed.axisAngle.axis) + ", θ = " +
                        num(deg(composed.axisAngle.angleRad), 1) + "°");
        ms::ui::formula("θ1·u1 + θ2·u2: u = " + ms::ui::tuple(su) + ", θ = " + num(deg(glm::length(sum)), 1) + "°");
    }
    if (focus_ == 13) {
        static const char* const kSlideMatrix[] = {"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"};
        ms::ui::heading(_("Compactness"));
        ms::ui::formula("Euler: 3   " + ms::ui::list({num(a.x, 1) + "°", num(a.y, 1) + "°", num(a.z, 1) + "°"}));
        const glm::vec3 rv = u * axisAngle_.axisAngle.angleRad;
        ms::ui::formula(std::string(_("axis-angle: 3 (4)")) + "   θ·u = " + ms::ui::tuple(rv, 3));
        ms::ui::formula(std::string(_("quaternion: 4")) + "   " + ms::ui::list({num(q_.w, 3), num(q_.x, 3), num(q_.y, 3), num(q_.z, 3)}));
        ms::ui::matrixSymbolic(_("matrix: 9"), kSlideMatrix, 3, 3);
        ms::ui::note(_("tied by RᵀR = I (6 equations) and det R = 1: 3 degrees of freedom"));
    }
    if (!manoeuvre_) drawGimbalUi();
}

void Rotations::drawInterpolationUi() {
    const EulerConvention c = convention();
    drawConvention();
    widget("key0_deg");
    widget("key1_deg");
    widget("t");
    widget("play");
    widget("method");
    widget("shortest_path");
    const glm::quat q0 = eulerToQuat(rad(key0Deg_), c), q1 = eulerToQuat(rad(key1Deg_), c);
    const QuatInterpolation s = slerp(q0, q1, t_, shortest_);
    ms::ui::heading(_("Quaternion interpolation"));
    ms::ui::formula("Q0·Q1 = " + num(quatDot(q0, q1), 3) + (s.flipped ? _("  < 0: Q1 replaced by −Q1 (shortest path)") : ""));
    if (s.ambiguous) ms::ui::warning(_("Q1 = −Q0 the long way: a full turn about no particular axis"));
    const float omega = std::acos(std::clamp(s.flipped ? -quatDot(q0, q1) : quatDot(q0, q1), -1.0f, 1.0f));
    ms::ui::formula(ms::i18n::format(_("slerp = [sin((1 − t)Ω)·Q0 + sin(tΩ)·Q1] / sin Ω,  Ω = {1}°: the body turns 2Ω = {2}°"),
                                     {num(deg(omega), 1), num(2.0f * deg(omega), 1)}));
    glm::quat q1s = s.flipped ? glm::quat(-q1.w, -q1.x, -q1.y, -q1.z) : q1;
    const glm::quat chord((1 - t_) * q0.w + t_ * q1s.w, (1 - t_) * q0.x + t_ * q1s.x, (1 - t_) * q0.y + t_ * q1s.y, (1 - t_) * q0.z + t_ * q1s.z);
    ms::ui::formula(ms::i18n::format(_("nlerp: ‖(1 − t)·Q0 + t·Q1‖ = {1} before normalising"), {num(quatNorm(chord), 4)}));
    ms::ui::heading(_("Element-wise matrix lerp"));
    const glm::mat3 m = interpolated(kMatrixLerp, t_);
    ms::ui::matrix("(1 − t)·A + t·B", m, 0, 3);
    ms::ui::formula("det = " + num(determinant3(m), 4) + "    ‖MᵀM − I‖ = " + num(orthonormalityError(m), 4));
    if (orthonormalityError(m) > 1e-3f) ms::ui::warning(_("not a rotation: the body shrinks and shears in between"));
    // Angular speed over t: the angle between successive orientations.
    const int n = 64;
    std::vector<std::vector<float>> speed(3);
    float top = 1.0f;
    for (int k = 0; k < n; ++k) {
        const float ta = float(k) / n, tb = float(k + 1) / n;
        const int methods[] = {kEulerLerp, kSlerp, kNlerp};
        for (int i = 0; i < 3; ++i) {
            const float w = deg(angleBetweenRad(matrixToQuat(interpolated(methods[i], ta)), matrixToQuat(interpolated(methods[i], tb)))) * n;
            speed[size_t(i)].push_back(w);
            top = std::fmax(top, w);
        }
    }
    plot(ms::i18n::format(_("angular speed (°/unit t), max {1}: Euler lerp, slerp, nlerp"), {num(top, 0)}).c_str(), speed,
         {kMethodColor[kEulerLerp], kMethodColor[kSlerp], kMethodColor[kNlerp]}, 0.0f, top * 1.1f, t_);
}

void Rotations::drawPathUi() {
    widget("t");
    widget("play");
    ms::ui::formula(ms::i18n::format(_("R(t) = R(u, t·{1}°)·R0: a smooth turn. Each representation read back from R(t):"), {num(pathTurnDeg_, 0)}));
    const EulerConvention c = convention();
    const int n = 64;
    std::vector<std::vector<float>> euler(3), axisAngle(4), quat(4), quatSmooth(4), matrix(9);
    glm::quat prev(1.0f, 0.0f, 0.0f, 0.0f);
    for (int k = 0; k <= n; ++k) {
        const glm::mat3 r = pathRotation(float(k) / n);
        const EulerResult e = matrixToEuler(r, c);
        for (int i = 0; i < 3; ++i) euler[size_t(i)].push_back(deg(e.anglesRad[i]));
        const AxisAngleResult aa = matrixToAxisAngle(r);
        axisAngle[0].push_back(deg(aa.axisAngle.angleRad) / 180.0f);
        for (int i = 0; i < 3; ++i) axisAngle[size_t(i + 1)].push_back(aa.axisAngle.axis[i]);
        glm::quat q = matrixToQuat(r);
        const glm::vec4 qv(q.w, q.x, q.y, q.z);
        for (int i = 0; i < 4; ++i) quat[size_t(i)].push_back(qv[i]);
        if (k > 0 && quatDot(q, prev) < 0.0f) q = glm::quat(-q.w, -q.x, -q.y, -q.z);  // keep Q or −Q, whichever is closer
        prev = q;
        const glm::vec4 qs(q.w, q.x, q.y, q.z);
        for (int i = 0; i < 4; ++i) quatSmooth[size_t(i)].push_back(qs[i]);
        for (int i = 0; i < 9; ++i) matrix[size_t(i)].push_back(at(r, i / 3, i % 3));
    }
    const std::vector<glm::vec3> wxyz = {glm::vec3(0.9f), glm::vec3(0.9f, 0.3f, 0.3f), glm::vec3(0.3f, 0.8f, 0.35f), glm::vec3(0.35f, 0.5f, 1.0f)};
    plot(_("Euler angles (θ1, θ2, θ3), −180°..180°: jumps"), euler, {kAngleColor[0], kAngleColor[1], kAngleColor[2]}, -180.0f, 180.0f, t_);
    plot(_("axis-angle: θ/180° (white), u_x, u_y, u_z: flips at θ = π"), axisAngle, {glm::vec3(0.9f), wxyz[1], wxyz[2], wxyz[3]}, -1.05f, 1.05f, t_);
    plot(_("quaternion read with w ≥ 0 (w, x, y, z): jumps"), quat, wxyz, -1.05f, 1.05f, t_);
    plot(_("quaternion, Q or −Q chosen continuously: smooth"), quatSmooth, wxyz, -1.05f, 1.05f, t_);
    plot(_("matrix entries r11 ... r33: smooth along a path"), matrix, {glm::vec3(0.8f, 0.8f, 0.5f)}, -1.05f, 1.05f, t_);
    const EulerResult now = matrixToEuler(pathRotation(t_), c);
    if (now.gimbalLock) ms::ui::warning(_("at the lock now: θ1 and θ3 are not separable"));
    ms::ui::heading(_("The path"));
    drawConvention();
    widget("key0_deg");
    widget("path_axis");
    widget("path_turn_deg");
    widget("show_gimbal");
    ImGui::SameLine();
    widget("show_axis");
}

void Rotations::drawTable() {
    ms::ui::heading(_("Les rotations : synthèse (click a cell)"));
    if (!ImGui::BeginTable("synthese", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp)) return;
    ImGui::TableSetupColumn("");
    for (const char* col : kTableCol) ImGui::TableSetupColumn(col);
    ImGui::TableHeadersRow();
    for (int row = 0; row < 4; ++row) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(kTableRow[row]);
        for (int col = 0; col < 4; ++col) {
            ImGui::TableSetColumnIndex(col + 1);
            const bool active = row < 3 ? focus_ == 1 + row * 4 + col : focus_ == 13;
            if (active) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(200, 140, 30, 140));
            const std::string id = std::string(kTableCell[row][col]) + "##" + std::to_string(row * 4 + col);
            if (ImGui::SmallButton(id.c_str())) goToPreset(kCellPreset[row][col]);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", _(kCellNote[row][col]));
        }
    }
    ImGui::EndTable();
    if (focus_ > 0) {
        const int cell = focus_ - 1;
        ms::ui::note(_(kCellNote[cell < 12 ? cell / 4 : 3][cell < 12 ? cell % 4 : 0]));
    }
}

}  // namespace

MATHSYNTH_DEMO(Rotations, "rotations", N_("Rotations"), "2", "04_rotations",
               N_("One rotation in four representations, gimbal lock, interpolation"))
