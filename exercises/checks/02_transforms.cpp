// Checks of chapter 1.2's exercises: translation, the elementary rotations, the homothety, and
// a composition in the right order. Each matrix is compared through what it does to points,
// after the division by w: k·M (k ≠ 0) is the same transformation (slide "l'égalité": A ≡ k·A),
// so diag(1, 1, 1, 1/k) passes for the homothety of factor k.
#include <cmath>

#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/transforms.hpp"

namespace ms::exercise {
namespace {

using VecToMat = glm::mat4(const glm::vec3&);
using AngleToMat = glm::mat4(float);
using Compose = glm::mat4(const std::vector<math::Step>&);
constexpr float kPi = 3.14159265358979f;

glm::mat4 refTranslation(const glm::vec3& t) { return math::translation(t); }
glm::mat4 refRotationI(float a) { return math::rotationI(a); }
glm::mat4 refRotationJ(float a) { return math::rotationJ(a); }
glm::mat4 refRotationK(float a) { return math::rotationK(a); }
glm::mat4 refHomothety(const glm::vec3& h) { return math::homothety(h); }
glm::mat4 refCompose(const std::vector<math::Step>& s) { return math::compose(s); }

// ---- the known mistakes, once each
glm::mat4 translationTransposed(const glm::vec3& t) { return glm::transpose(math::translation(t)); }
glm::mat4 translationNegated(const glm::vec3& t) { return math::translation(-t); }
glm::mat4 rotationITransposed(float a) { return glm::transpose(math::rotationI(a)); }
glm::mat4 rotationJTransposed(float a) { return glm::transpose(math::rotationJ(a)); }
glm::mat4 rotationKTransposed(float a) { return glm::transpose(math::rotationK(a)); }
glm::mat4 rotationIDegrees(float a) { return math::rotationI(a * kPi / 180.0f); }  // the angle taken for degrees
glm::mat4 rotationJDegrees(float a) { return math::rotationJ(a * kPi / 180.0f); }
glm::mat4 rotationKDegrees(float a) { return math::rotationK(a * kPi / 180.0f); }
glm::mat4 homothetyNoOne(const glm::vec3& h) {  // w scaled to 0: diag(h_x, h_y, h_z, 0)
    glm::mat4 m = math::homothety(h);
    m[3][3] = 0.0f;
    return m;
}
glm::mat4 homothetyIsotropic(const glm::vec3& h) { return math::homothety(glm::vec3(h.x)); }
glm::mat4 composeReversed(const std::vector<math::Step>& s) { return math::compose(math::reversed(s)); }
glm::mat4 composeElementWise(const std::vector<math::Step>& s) {
    glm::mat4 m(1.0f);
    for (const math::Step& step : s) m = glm::matrixCompMult(m, math::stepMatrix(step));
    return m;
}

std::vector<Case> vecCases(const char* fn, const char* var, std::uint32_t seed, std::vector<glm::vec3> edges) {
    Rng rng(seed);
    for (int i = 0; i < 5; ++i) edges.push_back(rng.vec3(-3, 3));
    std::vector<Case> cases;
    for (const glm::vec3& v : edges)
        cases.push_back({std::string(fn) + "(" + var + " = " + fmt(v) + ")", std::string(var) + " = " + fmt(v),
                         [v](const Impl& impl) { return matrixActing(fnOf<VecToMat>(impl)(v), true); }});
    return cases;
}

std::vector<Case> angleCases(const char* fn, const char* var, std::uint32_t seed) {
    Rng rng(seed);
    std::vector<float> angles = {0.0f, kPi / 2, kPi, -kPi / 3};
    for (int i = 0; i < 5; ++i) angles.push_back(rng.nice(-3.1f, 3.1f));
    std::vector<Case> cases;
    for (float a : angles)
        cases.push_back({std::string(fn) + "(" + var + " = " + fmt(a) + " rad)",
                         std::string(var) + " = " + fmt(a) + " rad",
                         [a](const Impl& impl) { return matrixActing(fnOf<AngleToMat>(impl)(a), true); }});
    return cases;
}

std::string describe(const std::vector<math::Step>& steps) {
    std::string s = math::productLabel(steps) + ":";
    for (const math::Step& st : steps) {
        switch (st.kind) {
            case math::StepKind::Translation: s += " T" + fmt(st.t); break;
            case math::StepKind::Scale: s += " H" + fmt(st.h); break;
            default: s += " " + math::stepSymbol(st) + " = " + fmt(st.angleDeg) + "°"; break;
        }
    }
    return s;
}

std::vector<Case> composeCases(std::uint32_t seed) {
    Rng rng(seed);
    using math::Axis;
    std::vector<std::vector<math::Step>> lists = {
        {},
        {math::translationStep({1, 2, 3})},
        {math::translationStep({2, 0, 0}), math::rotationStep(Axis::K, 90.0f)},
        {math::rotationStep(Axis::K, 90.0f), math::translationStep({2, 0, 0})},
        {math::translationStep({0, 1, 0}), math::rotationStep(Axis::I, 30.0f), math::scaleStep({2, 0.5f, 1})},
    };
    for (int i = 0; i < 3; ++i)
        lists.push_back({math::scaleStep(rng.vec3(0.5f, 2.0f)), math::rotationStep(Axis::J, rng.nice(-180, 180, 0)),
                         math::translationStep(rng.vec3(-3, 3))});
    std::vector<Case> cases;
    for (const auto& steps : lists)
        cases.push_back({"compose(" + math::productLabel(steps) + ")", describe(steps),
                         [steps](const Impl& impl) { return matrixActing(fnOf<Compose>(impl)(steps), true); }});
    return cases;
}

}  // namespace

const Exercise& translationExercise() {
    static const Exercise ex{
        "translation",
        "02_transforms",
        Kind::Cpp,
        "translation",
        N_("The translation matrix"),
        N_("a translation as a 4x4 matrix: t goes in the last column, which only w = 1 picks up"),
        "transforms",
        {N_("q = T·p: the translation must add t to the point, which only the column multiplied by w = 1 can do."),
         N_("In the transforms demo, move t_x: only one cell of the matrix changes."),
         N_("mat4FromRows(1, 0, 0, t.x,  0, 1, 0, t.y,  0, 0, 1, t.z,  0, 0, 0, 1).")},
        cpp<VecToMat>(&refTranslation),
        {{"transposed", N_("t in the last row instead of the last column (transposed, or rows typed as GLM columns)"),
          N_("GLM's m[c][r] is column c: t_x belongs in m[3][0]. mat4FromRows takes rows."),
          cpp<VecToMat>(&translationTransposed)},
         {"minus-t", N_("the translation goes the other way (−t)"),
          N_("The slide's last column is (t_x, t_y, t_z), without a minus."), cpp<VecToMat>(&translationNegated)}},
        [](std::uint32_t seed) {
            return vecCases("translation", "t", seed, {{0, 0, 0}, {1, 2, 3}});
        }};
    return ex;
}

namespace {
Exercise rotationExercise(const char* id, const char* symbol, const char* title, const char* var, Impl ref,
                          Impl transposed, Impl degrees, std::array<const char*, 3> hints) {
    return Exercise{
        id, "02_transforms", Kind::Cpp, symbol, title,
        N_("an elementary rotation of the frame (O, i, j, k), and where its minus sign goes"), "transforms", hints, ref,
        {{"transposed", N_("the matrix is transposed: the minus sign on the wrong sin (the rotation by −angle)"),
          N_("Check with a quarter turn: the slide's matrix must take the next axis to the one after it."), transposed},
         {"degrees", N_("the angle, already in radians, converted as if it were degrees"),
          N_("The argument is in radians: give it to std::cos and std::sin as it is."), degrees}},
        [symbol, var](std::uint32_t seed) { return angleCases(symbol, var, seed); }};
}
}  // namespace

const Exercise& rotationIExercise() {
    static const Exercise ex = rotationExercise(
        "rotation_i", "rotationI", N_("Rotation R_i(α) about i"), "alpha", cpp<AngleToMat>(&refRotationI),
        cpp<AngleToMat>(&rotationITransposed), cpp<AngleToMat>(&rotationIDegrees),
        {N_("A rotation about i keeps x and turns (y, z): a quarter turn takes j to k."),
         N_("In the transforms demo, add a rotation about i and watch the j axis go towards k."),
         N_("Rows [1 0 0 0] [0 cos α −sin α 0] [0 sin α cos α 0] [0 0 0 1].")});
    return ex;
}
const Exercise& rotationJExercise() {
    static const Exercise ex = rotationExercise(
        "rotation_j", "rotationJ", N_("Rotation R_j(β) about j"), "beta", cpp<AngleToMat>(&refRotationJ),
        cpp<AngleToMat>(&rotationJTransposed), cpp<AngleToMat>(&rotationJDegrees),
        {N_("A rotation about j keeps y and turns (z, x): a quarter turn takes k to i, which puts the minus sign low."),
         N_("In the transforms demo, add a rotation about j and watch the k axis go towards i."),
         N_("Rows [cos β 0 sin β 0] [0 1 0 0] [−sin β 0 cos β 0] [0 0 0 1].")});
    return ex;
}
const Exercise& rotationKExercise() {
    static const Exercise ex = rotationExercise(
        "rotation_k", "rotationK", N_("Rotation R_k(γ) about k"), "gamma", cpp<AngleToMat>(&refRotationK),
        cpp<AngleToMat>(&rotationKTransposed), cpp<AngleToMat>(&rotationKDegrees),
        {N_("A rotation about k keeps z and turns (x, y): a quarter turn takes i to j."),
         N_("In the transforms demo, add a rotation about k and watch the i axis go towards j."),
         N_("Rows [cos γ −sin γ 0 0] [sin γ cos γ 0 0] [0 0 1 0] [0 0 0 1].")});
    return ex;
}

const Exercise& homothetyExercise() {
    static const Exercise ex{
        "homothety",
        "02_transforms",
        Kind::Cpp,
        "homothety",
        N_("Homothety and anisotropic dilation"),
        N_("scaling by (h_x, h_y, h_z) on the diagonal, w left alone"),
        "transforms",
        {N_("Each coordinate is multiplied by its own factor; w must stay 1 for a point to stay a point."),
         N_("In the transforms demo, set h_x = h_y = h_z (homothety), then make one differ (dilation)."),
         N_("mat4FromRows(h.x, 0, 0, 0,  0, h.y, 0, 0,  0, 0, h.z, 0,  0, 0, 0, 1).")},
        cpp<VecToMat>(&refHomothety),
        {{"no-one", N_("the last diagonal entry is 0 instead of 1 (w scaled to 0)"),
          N_("The fourth diagonal entry multiplies w: keep it 1."), cpp<VecToMat>(&homothetyNoOne)},
         {"isotropic", N_("h_x used for every axis (only a homothety, never a dilation)"),
          N_("Each axis has its own factor: h_x, h_y, h_z."), cpp<VecToMat>(&homothetyIsotropic)}},
        [](std::uint32_t seed) {
            return vecCases("homothety", "h", seed, {{1, 1, 1}, {2, 2, 2}, {2, 0.5f, 1}, {-1, 1, 1}});
        }};
    return ex;
}

const Exercise& composeExercise() {
    static const Exercise ex{
        "compose",
        "02_transforms",
        Kind::Cpp,
        "compose",
        N_("A composition in the right order"),
        N_("M = S1·S2·...·Sn: the last step written is the first to act on the point"),
        "transforms",
        {N_("Matrix products do not commute: T·R and R·T move a point to different places."),
         N_("In the transforms demo, swap two steps of the list and watch the object jump."),
         N_("Start from glm::mat4(1.0f) and multiply on the right: m = m * stepMatrix(steps[i]) for i = 0..n−1.")},
        cpp<Compose>(&refCompose),
        {{"reversed", N_("the product in the reverse order (Sn·...·S1)"),
          N_("The steps are written as the product is: S1 on the left. Multiply each new step on the right."),
          cpp<Compose>(&composeReversed)},
         {"element-wise", N_("entries multiplied one by one (matrixCompMult) instead of the matrix product"),
          N_("Use the matrix product a * b (rows times columns), not glm::matrixCompMult."),
          cpp<Compose>(&composeElementWise)}},
        composeCases};
    return ex;
}

}  // namespace ms::exercise
