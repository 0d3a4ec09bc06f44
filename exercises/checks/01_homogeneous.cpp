// Checks of chapter 1.1's exercises: homogeneous -> 3D, and the equality up to k.
#include <cmath>

#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/homogeneous.hpp"

namespace ms::exercise {
namespace {

using ToCartesian = math::Cartesian(const glm::vec4&, float);
using Equal = bool(const glm::vec4&, const glm::vec4&, float);

math::Cartesian refToCartesian(const glm::vec4& a, float eps) { return math::toCartesian(a, eps); }
bool refEqual(const glm::vec4& a, const glm::vec4& b, float tol) { return math::homogeneousEqual(a, b, tol); }

// ---- the known mistakes, once each
math::Cartesian noDivision(const glm::vec4& a, float) {  // ôter w without dividing
    math::Cartesian c;
    c.point = glm::vec3(a);
    return c;
}
math::Cartesian divideEvenAtInfinity(const glm::vec4& a, float) {  // w = 0 divided like any w
    math::Cartesian c;
    c.point = glm::vec3(a) / a.w;
    return c;
}
math::Cartesian directionNotUnit(const glm::vec4& a, float eps) {  // the direction kept as it is
    math::Cartesian c = math::toCartesian(a, eps);
    if (c.atInfinity) c.direction = glm::vec3(a);
    return c;
}
bool sameCoordinates(const glm::vec4& a, const glm::vec4& b, float tol) {  // A = B coordinate by coordinate
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec4(tol)));
}
bool compareAfterDivision(const glm::vec4& a, const glm::vec4& b, float tol) {  // divides by w, even w = 0
    glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
    return glm::all(glm::lessThanEqual(glm::abs(pa - pb), glm::vec3(tol)));
}
bool zeroEqualsZero(const glm::vec4& a, const glm::vec4& b, float tol) {  // k = 0 allowed
    if (a == glm::vec4(0.0f) && b == glm::vec4(0.0f)) return true;
    return math::homogeneousEqual(a, b, tol);
}

Behaviour cartesian(const math::Cartesian& c) {
    Behaviour b;
    b.values = {c.atInfinity ? 1.0f : 0.0f};
    if (c.atInfinity) {
        b.values.insert(b.values.end(), {c.direction.x, c.direction.y, c.direction.z});
        b.text = i18n::format(_("at infinity, direction {1}"), {fmt(c.direction)});
    } else {
        b.values.insert(b.values.end(), {c.point.x, c.point.y, c.point.z});
        b.text = i18n::format(_("point {1}"), {fmt(c.point)});
    }
    return b;
}

std::vector<Case> toCartesianCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<glm::vec4> inputs = {{2, 4, 6, 2}, {1, 2, 3, 1}, {3, 0, -4, 0}, {0, 0, 0, 0}, {1, -2, 2, -0.5f}};
    for (int i = 0; i < 6; ++i) {
        glm::vec3 p = rng.vec3(-5, 5);
        float w = rng.nice(0.5f, 3.0f) * (i % 2 ? -1.0f : 1.0f);
        inputs.push_back({p, w});
    }
    std::vector<Case> cases;
    for (const glm::vec4& a : inputs)
        cases.push_back({"toCartesian(" + fmt(a) + ")", "a = " + fmt(a) + ", eps = 1e-06", [a](const Impl& impl) {
                             return cartesian(fnOf<ToCartesian>(impl)(a, 1e-6f));
                         }});
    return cases;
}

std::vector<Case> equalCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<std::pair<glm::vec4, glm::vec4>> inputs = {
        {{2, 4, 6, 2}, {1, 2, 3, 1}}, {{1, 2, 3, 1}, {1, 2, 3, 1}}, {{1, 2, 3, 1}, {1, 2, 4, 1}},
        {{1, 0, 0, 0}, {2, 0, 0, 0}}, {{1, 0, 0, 0}, {0, 1, 0, 0}}, {{0, 0, 0, 0}, {0, 0, 0, 0}},
        {{-1, -2, -3, -1}, {1, 2, 3, 1}}, {{1, 2, 3, 1}, {2, 4, 6, 1}}};
    for (int i = 0; i < 4; ++i) {
        glm::vec4 a{rng.vec3(-4, 4), rng.nice(0.5f, 2.0f)};
        float k = rng.nice(-3.0f, 3.0f);
        if (std::fabs(k) < 0.25f) k = 1.5f;
        inputs.push_back({a, k * a});
    }
    std::vector<Case> cases;
    for (const auto& [a, b] : inputs)
        cases.push_back({"homogeneousEqual(" + fmt(a) + ", " + fmt(b) + ")",
                         "A = " + fmt(a) + ", B = " + fmt(b) + ", tol = 1e-05", [a, b](const Impl& impl) {
                             bool r = fnOf<Equal>(impl)(a, b, 1e-5f);
                             return values({r ? 1.0f : 0.0f}, r ? "true" : "false");
                         }});
    return cases;
}

}  // namespace

const Exercise& toCartesianExercise() {
    static const Exercise ex{
        "to_cartesian",
        "01_homogeneous",
        Kind::Cpp,
        "toCartesian",
        N_("Homogeneous to 3D: divide by w, or a direction when w = 0"),
        N_("normalising a homogeneous point, and what w = 0 means (a point at infinity)"),
        "homogeneous",
        {N_("Dividing by w is what makes (2, 4, 6, 2) and (1, 2, 3, 1) the same point; w = 0 cannot be divided by."),
         N_("In the homogeneous demo, drag w towards 0: the point runs off along its direction."),
         N_("if (std::fabs(a.w) > eps) point = xyz / w; else { atInfinity = true; direction = normalize(xyz) (unless "
            "zero) }.")},
        cpp<ToCartesian>(&refToCartesian),
        {{"no-division", N_("w removed without dividing by it"),
          N_("Normaliser comes first: divide x, y and z by w, then drop w."), cpp<ToCartesian>(&noDivision)},
         {"divide-at-infinity", N_("w = 0 divided like any other w"),
          N_("When |w| <= eps there is no point: set atInfinity and give the direction (x, y, z)."),
          cpp<ToCartesian>(&divideEvenAtInfinity)},
         {"direction-not-unit", N_("the direction at infinity is not made unit"),
          N_("A direction has no length of its own: divide (x, y, z) by its norm."),
          cpp<ToCartesian>(&directionNotUnit)}},
        toCartesianCases};
    return ex;
}

const Exercise& homogeneousEqualExercise() {
    static const Exercise ex{
        "homogeneous_equal",
        "01_homogeneous",
        Kind::Cpp,
        "homogeneousEqual",
        N_("Equality up to k: A ≡ B when A = k·B"),
        N_("the course's equality of homogeneous coordinates, points at infinity included"),
        "homogeneous",
        {N_("Two homogeneous vectors are equal when one is a non-zero multiple of the other: compare ratios, not "
            "coordinates."),
         N_("In the homogeneous demo, scale a point by k: the 3D point does not move."),
         N_("Take k = a[i] / b[i] for the largest |b[i]|, then check |a[j] − k·b[j]| <= tol·max|a| for all j; k must "
            "not be 0.")},
        cpp<Equal>(&refEqual),
        {{"same-coordinates", N_("coordinates compared one by one (A = B instead of A = k·B)"),
          N_("(2, 4, 6, 2) and (1, 2, 3, 1) are the same point: look for k."), cpp<Equal>(&sameCoordinates)},
         {"divide-by-w", N_("both divided by w and compared, which fails at w = 0"),
          N_("(1, 0, 0, 0) and (2, 0, 0, 0) are the same direction: avoid dividing by w."),
          cpp<Equal>(&compareAfterDivision)},
         {"zero-vector", N_("(0, 0, 0, 0) treated as equal to itself (k = 0 allowed)"),
          N_("k must not be zero: the zero vector is no point at all."), cpp<Equal>(&zeroEqualsZero)}},
        equalCases};
    return ex;
}

}  // namespace ms::exercise
