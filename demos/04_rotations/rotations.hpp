// mathsynth 2 — Rotations: the demo's class, shared by its views, one file each:
//   rotations.cpp      the parameters (presets.ini: the presets), the four representations kept in step
//                      (paramsChanged), the panel's frame and --report
//   orientation.cpp    the aircraft, its gimbal and its axis u; the four representations' panel
//   interpolation.cpp  Euler lerp, slerp, nlerp and matrix lerp side by side
//   path.cpp           a smooth turn, each representation read back along it
//   synthesis.cpp      the slide's synthesis table, each cell opening its preset
// Angles: the parameters are in degrees (what the slides and the sliders show); the *Rad()
// accessors below are the one place they become radians, everything after works in radians.
// Back to degrees only on the way out: the panel's text (ms::ui::degrees), the plots' axes,
// the --report keys named *_deg, and the parameters that follow the edited representation.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "gl/gizmos.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "math/course.hpp"
#include "math/rotations.hpp"
#include "math/rows.hpp"

namespace ms::rotations {

using namespace ms::math;

enum View { kOrientation, kInterpolate, kPath };
enum Source { kEuler, kAxisAngle, kQuaternion, kMatrix };
enum Method { kAll, kEulerLerp, kSlerp, kNlerp, kMatrixLerp };

// The course frame (O, i, j, k) is drawn with k up: GL = (x, z, −y).
inline const glm::mat4 kCourseToGl = mat4FromRows(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);
inline glm::vec3 toGl(const glm::vec3& c) { return {c.x, c.z, -c.y}; }

inline const std::array<glm::vec3, 3> kAngleColor = {glm::vec3(0.95f, 0.45f, 0.35f), glm::vec3(0.45f, 0.85f, 0.45f),
                                                     glm::vec3(0.45f, 0.62f, 1.0f)};
inline const std::array<glm::vec3, 5> kMethodColor = {glm::vec3(1.0f), glm::vec3(1.0f, 0.6f, 0.2f),
                                                      glm::vec3(0.3f, 0.85f, 1.0f), glm::vec3(0.75f, 0.5f, 1.0f),
                                                      glm::vec3(1.0f, 0.35f, 0.45f)};
inline const glm::vec3 kLockColor(1.0f, 0.85f, 0.2f), kAxisColor(0.95f, 0.4f, 0.9f);
constexpr float kBodyScale = 1.5f;  // the aircraft in the orientation and path views

// Symbols of the three angles of a sequence, the slide's α β γ about i j k (orientation.cpp),
// and the three joined ("γ, β, α" for Z-Y-X with ", ").
const char* angleSymbol(EulerSequence s, int n);
std::string angleSymbols(EulerSequence s, const char* separator);

// A triple's gimbal (orientation.cpp): the axes u1 u2 u3 its rings turn about, and whether u1 ∥ u3.
struct Gimbal {
    glm::vec3 anglesRad{0.0f};
    std::array<glm::vec3, 3> u{};
    bool lock = false;
};
Gimbal gimbalOf(const glm::vec3& anglesRad, EulerConvention c);

// One rotation read back in the other representations: --report's orientation records.
struct Reading {
    glm::mat3 matrix{1.0f};
    glm::quat q{1.0f, 0.0f, 0.0f, 0.0f};
    EulerResult euler;
    AxisAngleResult axisAngle;
};
Reading readBack(const glm::mat3& r, EulerConvention c);

// Everything the scene, the panel and --report show, derived from the parameters once per change
// (paramsChanged) and, for what depends on t, again when play moves t (update).
struct Derived {
    // The orientation view: the representation being edited, and the other three from it.
    glm::quat q{1.0f, 0.0f, 0.0f, 0.0f};
    glm::mat3 r{1.0f};
    EulerResult euler;
    AxisAngleResult axisAngle;
    Gimbal gimbal, alternative;  // of euler.anglesRad and euler.alternativeRad
    // The gimbal's J = [u1 u2 u3], ω = J·θ', its singular values and rank.
    glm::mat3 jacobian{1.0f};
    SingularValues sv;
    float jacobianDet = 0.0f;
    glm::vec3 lostAxis{0.0f};  // n = u1 × u2: at the lock, the direction no angle rate reaches
    float thirdSign = 1.0f;    // the third angle moves by ±δ so that both ghosts turn the same way when u1 ∥ u3
    glm::mat3 ghostFirst{1.0f}, ghostThird{1.0f};  // the first angle + δ, the third ± δ
    glm::mat3 ghostQuat{1.0f};                     // Q' = (cos δ/2 + sin δ/2·n)·Q
    glm::vec3 ghostQuatEulerStepRad{0.0f};         // Q''s Euler angles minus today's
    glm::quat minusQ{-1.0f, 0.0f, 0.0f, 0.0f};
    float minusQDiff = 0.0f;                         // max |R(Q) − R(−Q)|
    float quatParamNorm = 1.0f;                      // ‖Q‖ as typed
    float orthonormalityError = 0.0f, det = 1.0f;    // of R
    glm::vec3 rotatedSum{0.0f}, sumOfRotated{0.0f};  // R·(a + b), R·a + R·b (linearity)
    AxisAngleResult composed;                        // R(i, 90°)·R(j, 90°)
    glm::vec3 addedAxis{0.0f};                       // θ1·u1 + θ2·u2, normalised...
    float addedAngleRad = 0.0f;                      // ...and its length
    glm::vec3 rotationVector{0.0f};                  // θ·u
    // The interpolation view: the keys, each method's nose trail (64 steps of t) and speeds.
    glm::quat q0{1.0f, 0.0f, 0.0f, 0.0f}, q1{1.0f, 0.0f, 0.0f, 0.0f};
    std::array<std::vector<glm::vec3>, 5> trail;  // by Method: the nose at t = i / 64
    std::vector<std::vector<float>> speed;        // °/unit t: Euler lerp, slerp, nlerp
    float speedTop = 1.0f;
    // ...and at t.
    std::array<glm::mat3, 5> atT{};  // by Method
    std::array<glm::vec3, 5> noseAtT{};
    std::array<Reading, 4> readingAtT{};  // Euler lerp, slerp, nlerp read back
    QuatInterpolation slerp;
    float dot = 1.0f, omegaRad = 0.0f, chordNorm = 1.0f;  // Q0·Q1, Ω, ‖(1 − t)·Q0 + t·Q1‖
    float matrixLerpDet = 1.0f, matrixLerpError = 0.0f;
    // The path view: the turn's axis, the nose's trail (96 steps), each representation read along it.
    glm::vec3 pathAxis{0.0f, 0.0f, 1.0f};
    std::vector<glm::vec3> pathTrail;
    std::vector<std::vector<float>> pathEuler, pathAxisAngle, pathQuat, pathQuatSmooth, pathMatrix;
    Reading pathAtT;  // R(t)
    Gimbal pathGimbal;
};

class Rotations : public ms::Demo {
public:
    Rotations() { camera = {.yawDeg = 40.0f, .pitchDeg = 20.0f, .distance = 9.5f}; }

    void declareParams(ms::Params& p) override;
    void init() override;
    void paramsChanged() override;
    void update(float dt) override;
    bool animating() const override { return play_; }
    void render(const ms::Frame& f) override;
    void describe(ms::panel::Record& r) const override;

private:
    EulerConvention convention() const { return {EulerSequence(sequence_), EulerFrame(frame_)}; }
    // The one place where the parameters' degrees become radians.
    glm::vec3 eulerRad() const { return glm::radians(eulerDeg_); }
    float angleRad() const { return glm::radians(angleDeg_); }
    float manoeuvreRad() const { return glm::radians(manoeuvreDeg_); }
    glm::vec3 key0Rad() const { return glm::radians(key0Deg_); }
    glm::vec3 key1Rad() const { return glm::radians(key1Deg_); }
    float pathTurnRad() const { return glm::radians(pathTurnDeg_); }
    // onChange for a representation's parameters: the one set last is the one being edited.
    std::function<void()> editing(Source s) {
        return [this, s] { edit_ = s; };
    }
    // follows for the same: the others are rewritten from the one being edited (paramsChanged),
    // so a link or a saved preset holds only the edited one (Param::follows).
    std::function<bool()> following(Source s) const {
        return [this, s] { return edit_ != s; };
    }
    std::array<const char*, 3> letters() const;
    std::string eulerProduct() const;
    // A parameter's widget in the panel, where describe() places it: labels keep 5.5 font sizes.
    static void place(ms::panel::Record& r, ms::Param* p, bool sameLine = false) { r.param(*p, sameLine, 5.5f); }
    void describeConvention(ms::panel::Record& r) const;
    void describeValues(ms::panel::Record& r) const;
    void deriveAtT();  // what depends on t: paramsChanged, and update while playing

    // ---- orientation.cpp
    void deriveOrientation();
    void drawBody(const glm::mat3& r, const glm::vec3& centre, float scale, const glm::vec3& tint, float tintMix,
                  float opacity);
    void drawGimbal(const Gimbal& gimbal, float opacity, bool labels);
    void sphereCircles(ms::gl::Gizmos& g, const glm::vec3& centre, float radius, const glm::vec3& color);
    void drawCourseAxes(float length);
    void renderOrientation(ms::gl::Gizmos& g);
    void describeGimbal(ms::panel::Record& r) const;
    void describeOrientation(ms::panel::Record& r) const;

    // ---- interpolation.cpp
    glm::mat3 interpolated(int method, float t) const;
    glm::quat interpolatedQuat(int method, float t) const;  // slerp or nlerp
    glm::vec3 nose(int method, float t) const;              // the body's nose (i) turned: Q·i·Q* for slerp and nlerp
    void deriveInterpolation();
    void deriveInterpolationAtT();
    std::vector<int> shownMethods() const;
    void trail(ms::gl::Gizmos& g, int method, const glm::vec3& centre, const glm::vec3& color);
    void renderInterpolation(ms::gl::Gizmos& g);
    void describeInterpolation(ms::panel::Record& r) const;

    // ---- path.cpp
    glm::mat3 pathRotation(float t) const;
    void derivePath();
    void derivePathAtT();
    void renderPath(ms::gl::Gizmos& g);
    void describePath(ms::panel::Record& r) const;

    // ---- synthesis.cpp
    void describeTable(ms::panel::Record& r) const;

    // Parameters, and their handles for the widgets describe() places beside the mathematics.
    struct Widgets {
        ms::Param *view, *convention, *frame, *edit, *euler_deg, *axis, *angle_deg, *quat, *matrix_row1, *matrix_row2,
            *matrix_row3, *show_gimbal, *show_axis, *show_alternative, *manoeuvre, *manoeuvre_deg, *quat_ghost,
            *key0_deg, *key1_deg, *t, *play, *method, *shortest_path, *path_axis, *path_turn_deg, *focus;
    } w_{};
    int view_ = kOrientation, sequence_ = 0, frame_ = 0, edit_ = kEuler, method_ = kAll, focus_ = 0;
    glm::vec3 eulerDeg_{0.0f}, axis_{0.0f, 0.0f, 1.0f}, key0Deg_{0.0f}, key1Deg_{0.0f}, pathAxis_{0.0f, 0.0f, 1.0f};
    float angleDeg_ = 0.0f, manoeuvreDeg_ = 25.0f, t_ = 0.5f, pathTurnDeg_ = 360.0f;
    glm::vec4 quatWxyz_{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 rows_[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    bool showGimbal_ = true, showAxis_ = true, showAlternative_ = false, manoeuvre_ = false, quatGhost_ = false,
         play_ = false, shortest_ = true;
    Derived d_;  // paramsChanged(), deriveAtT()
    // GL
    ms::gl::Program* body_ = nullptr;
    ms::gl::Mesh aircraft_, ring_;
};

}  // namespace ms::rotations
