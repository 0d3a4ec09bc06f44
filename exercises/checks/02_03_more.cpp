// Checks of two exercises that use the matrices of chapter 1: the normal matrix (inverse
// transpose) under an anisotropic dilation, and the vanishing point of a direction under the
// slide's perspective. Normals are compared by what they become (the image of each normal,
// normalised: any positive multiple of N^-T passes); a vanishing point by where it is.
#include <cmath>

#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/course.hpp"
#include "math/projections.hpp"
#include "math/rows.hpp"
#include "math/transforms.hpp"

namespace ms::exercise {
namespace {

using NormalMat = glm::mat3(const glm::mat4&);
using Vanishing = bool(const glm::mat4&, const glm::vec3&, glm::vec3&);

glm::mat3 refNormal(const glm::mat4& m) { return math::inverseTranspose(m); }
bool refVanishing(const glm::mat4& m, const glm::vec3& d, glm::vec3& point) {
    return math::vanishingPointOf(m, d, point);
}

// ---- the known mistakes, once each
glm::mat3 normalItself(const glm::mat4& m) { return glm::mat3(m); }
glm::mat3 normalInverseOnly(const glm::mat4& m) { return glm::inverse(glm::mat3(m)); }
glm::mat3 normalTransposeOnly(const glm::mat4& m) { return glm::transpose(glm::mat3(m)); }
bool vanishingAsPoint(const glm::mat4& m, const glm::vec3& d, glm::vec3& point) {  // (d, 1): a point, not a direction
    math::Projected p = math::projectPoint(m, d);
    if (!p.divided) return false;
    point = p.posProjected;
    return true;
}
bool vanishingAlwaysDivide(const glm::mat4& m, const glm::vec3& d, glm::vec3& point) {  // no test of w = 0
    glm::vec4 q = m * glm::vec4(d, 0.0f);
    point = glm::vec3(q) / q.w;
    return true;
}
bool vanishingNoDivision(const glm::mat4& m, const glm::vec3& d, glm::vec3& point) {
    glm::vec4 q = m * glm::vec4(d, 0.0f);
    if (q.w == 0.0f) return false;
    point = glm::vec3(q);
    return true;
}

Behaviour normalsActing(const glm::mat3& n) {
    static const glm::vec3 kNormals[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6f, 0.8f, 0.0f}, {0.48f, -0.6f, 0.64f}};
    Behaviour b;
    b.text = fmtRows(n);
    for (const glm::vec3& v : kNormals) {
        glm::vec3 w = n * v;
        float len = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
        w = len > 0 ? w / len : glm::vec3(NAN);
        b.values.insert(b.values.end(), {w.x, w.y, w.z});
    }
    return b;
}

std::vector<Case> normalCases(std::uint32_t seed) {
    Rng rng(seed);
    struct In { std::string what; glm::mat4 m; };
    const float kPi = 3.14159265358979f;
    std::vector<In> in = {
        {"R_k(30°)·H(2, 0.5, 1)", math::rotationK(kPi / 6) * math::homothety({2, 0.5f, 1})},
        {"H(2, 0.5, 1)", math::homothety({2, 0.5f, 1})},
        {"H(3, 3, 3)", math::homothety({3, 3, 3})},
        {"R_i(45°)", math::rotationI(kPi / 4)},
        {"T(1, 2, 3)·R_j(60°)·H(1, 2, 0.5)",
         math::translation({1, 2, 3}) * math::rotationJ(kPi / 3) * math::homothety({1, 2, 0.5f})},
        {"H(0.5, 1, 4)·R_k(90°)", math::homothety({0.5f, 1, 4}) * math::rotationK(kPi / 2)},
    };
    for (int i = 0; i < 3; ++i) {
        glm::vec3 h = rng.vec3(0.3f, 3.0f);
        float a = rng.nice(-3, 3);
        in.push_back({"R_j(" + fmt(a) + " rad)·H" + fmt(h) + "·R_i(" + fmt(-a) + " rad)",
                      math::rotationJ(a) * math::homothety(h) * math::rotationI(-a)});
    }
    std::vector<Case> cases;
    for (const In& x : in)
        cases.push_back({"inverseTranspose(M = " + x.what + ")", "M = " + x.what + " =\n" + fmtRows(x.m),
                         [m = x.m](const Impl& impl) { return normalsActing(fnOf<NormalMat>(impl)(m)); }});
    return cases;
}

std::vector<Case> vanishingCases(std::uint32_t seed) {
    Rng rng(seed);
    struct In { std::string what; glm::mat4 m; glm::vec3 d; };
    auto persp = [](float f) { return math::seedPerspective(f).matrix; };
    std::vector<In> in = {
        {"M = P(f = 2)·T(0, 0, 3)", persp(2) * math::translation({0, 0, 3}), {1, 0, 1}},
        {"M = P(f = 1)", persp(1), {0, 0, 1}},
        {"M = P(f = 2)", persp(2), {1, 2, 4}},
        {"M = P(f = 1)·T(1, -1, 2)", persp(1) * math::translation({1, -1, 2}), {0.5f, 0.5f, 1}},
        {"M = P(f = 2), d parallel to the image plane", persp(2), {1, 1, 0}},
        {"M = the orthographic O(f = 2)", math::seedOrthographic(2).matrix, {0.3f, 0.4f, 1}},
        {"M = P(f = 1.5)",
         persp(1.5f),
         {-2, 1, -1} /* pointing back: the vanishing point is still where the lines meet */},
    };
    for (int i = 0; i < 3; ++i) {
        float f = rng.nice(0.5f, 3);
        glm::vec3 t = rng.vec3(-2, 2);
        glm::vec3 d = rng.vec3(-1, 1);
        d.z = rng.nice(0.3f, 2);
        in.push_back({"M = P(f = " + fmt(f) + ")·T" + fmt(t), persp(f) * math::translation(t), d});
    }
    std::vector<Case> cases;
    for (const In& x : in)
        cases.push_back({"vanishingPoint(" + x.what + ", d = " + fmt(x.d) + ")",
                         x.what + ", d = " + fmt(x.d) + "; M =\n" + fmtRows(x.m), [x](const Impl& impl) {
                             glm::vec3 p(0.0f);
                             if (!fnOf<Vanishing>(impl)(x.m, x.d, p))
                                 return values({0.0f}, "false (no vanishing point)");
                             return values({1.0f, p.x, p.y, p.z}, "true, point = " + fmt(p));
                         }});
    return cases;
}

}  // namespace

const Exercise& normalMatrixExercise() {
    static const Exercise ex{
        "normal_matrix",
        "02_transforms",
        Kind::Cpp,
        "inverseTranspose",
        N_("The normal matrix: the inverse transpose"),
        N_("why normals do not map like points under an anisotropic dilation, and the matrix they map by"),
        "transforms",
        {N_("A normal must stay perpendicular to the surface's tangents t, which map as N·t: (A·n) • (N·t) = n • t "
            "needs A = N^-T."),
         N_("In the transforms demo, open the normals preset: under H(2, 0.5, 1), N·n leaves the perpendicular and "
            "N^-T·n stays on it."),
         N_("return glm::transpose(glm::inverse(glm::mat3(m)));  (or the cofactor matrix of the 3x3 block)")},
        cpp<NormalMat>(&refNormal),
        {{"matrix-itself",
          N_("M's own 3x3 block: right for rotations and homotheties, tilts the normals under a dilation"),
          N_("Try H(2, 0.5, 1) on the normal of the plane x + y = 0: N·n is no longer perpendicular to the plane's "
             "image."),
          cpp<NormalMat>(&normalItself)},
         {"inverse-only", N_("the inverse without the transpose"),
          N_("N^-1 and N^-T agree only when N is symmetric: transpose the inverse (or invert the transpose)."),
          cpp<NormalMat>(&normalInverseOnly)},
         {"transpose-only", N_("the transpose without the inverse"),
          N_("For a rotation N^T = N^-1, so N^-T = N; a dilation needs the inverse: 1/h on the diagonal."),
          cpp<NormalMat>(&normalTransposeOnly)}},
        normalCases};
    return ex;
}

const Exercise& vanishingPointExercise() {
    static const Exercise ex{
        "vanishing_point",
        "03_projections",
        Kind::Cpp,
        "vanishingPoint",
        N_("The vanishing point of a direction"),
        N_("where parallel lines meet: the image of the point at infinity (d, 0), and why an orthographic view has "
           "none"),
        "projections",
        {N_("A direction is the point at infinity (d, 0): its image M·(d, 0), divided by its w, is where every line of "
            "direction d meets."),
         N_("In the projections demo, open the vanishing-point preset: the rails meet at the image of their "
            "direction."),
         N_("glm::vec4 q = m * glm::vec4(dir, 0.0f); if (std::fabs(q.w) <= 1e-6f) return false; point = glm::vec3(q) / "
            "q.w; return true;")},
        cpp<Vanishing>(&refVanishing),
        {{"as-point", N_("the direction taken as a point (d, 1): a point's image, not the lines' meeting point"),
          N_("A direction's w is 0: (d, 0), so that the translation of M does not move it."),
          cpp<Vanishing>(&vanishingAsPoint)},
         {"divide-at-zero", N_("divided by w when w = 0 (an infinite point instead of none)"),
          N_("Test w first: when it is 0 the lines stay parallel on the image and there is no vanishing point."),
          cpp<Vanishing>(&vanishingAlwaysDivide)},
         {"no-division", N_("M·(d, 0) without the division by w"),
          N_("The slide's « normaliser »: divide x, y and z by w, then drop w."),
          cpp<Vanishing>(&vanishingNoDivision)}},
        vanishingCases};
    return ex;
}

}  // namespace ms::exercise
