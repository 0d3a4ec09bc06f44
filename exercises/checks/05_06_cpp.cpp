// Checks of the C++ exercises of chapter 3: the reflected direction and the flat colour.
#include <cmath>

#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/interpolation.hpp"
#include "math/lighting.hpp"

namespace ms::exercise {
namespace {

using Reflect = glm::vec3(const glm::vec3&, const glm::vec3&);
using Flat = glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&);
glm::vec3 refReflect(const glm::vec3& n, const glm::vec3& d) { return math::reflectDirOf(n, d); }
glm::vec3 refFlat(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) { return math::flatMean(a, b, c); }

// ---- the known mistakes, once each
glm::vec3 reflectMinus(const glm::vec3& n, const glm::vec3& d) {
    return d - 2.0f * glm::dot(n, d) * n;
}  // GLSL's reflect(d, n)
glm::vec3 reflectNoTwo(const glm::vec3& n, const glm::vec3& d) { return glm::dot(n, d) * n - d; }
glm::vec3 flatProvoking(const glm::vec3&, const glm::vec3&, const glm::vec3& c) { return c; }
glm::vec3 flatFirst(const glm::vec3& a, const glm::vec3&, const glm::vec3&) { return a; }
glm::vec3 flatSum(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) { return a + b + c; }

std::vector<Case> reflectCases(std::uint32_t seed) {
    Rng rng(seed);
    glm::vec3 n{0, 0, 1};
    std::vector<std::pair<glm::vec3, glm::vec3>> in = {{n, n},
                                                       {n, glm::normalize(glm::vec3(1, 0, 1))},
                                                       {n, {1, 0, 0}} /* grazing */,
                                                       {n, glm::normalize(glm::vec3(0.5f, 0.2f, -0.8f))} /* n•d < 0 */};
    for (int i = 0; i < 6; ++i) in.push_back({rng.unit(), rng.unit()});
    std::vector<Case> cases;
    for (const auto& [nn, d] : in)
        cases.push_back({"reflectDirOf(n = " + fmt(nn) + ", d = " + fmt(d) + ")",
                         "n = " + fmt(nn) + ", d = " + fmt(d) + " (n•d = " + fmt(glm::dot(nn, d)) + ")",
                         [nn, d](const Impl& impl) { return vecBehaviour(fnOf<Reflect>(impl)(nn, d)); }});
    return cases;
}

std::vector<Case> flatCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<std::array<glm::vec3, 3>> in = {{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                                                {{{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}}}};
    for (int i = 0; i < 5; ++i) in.push_back({rng.vec3(0, 1), rng.vec3(0, 1), rng.vec3(0, 1)});
    std::vector<Case> cases;
    for (const auto& c : in)
        cases.push_back({"flatMean(" + fmt(c[0]) + ", " + fmt(c[1]) + ", " + fmt(c[2]) + ")",
                         "C1 = " + fmt(c[0]) + ", C2 = " + fmt(c[1]) + ", C3 = " + fmt(c[2]),
                         [c](const Impl& impl) { return vecBehaviour(fnOf<Flat>(impl)(c[0], c[1], c[2])); }});
    return cases;
}

}  // namespace

const Exercise& reflectExercise() {
    static const Exercise ex{
        "reflect_dir",
        "05_lighting",
        Kind::Cpp,
        "reflectDirOf",
        N_("The reflected direction r = 2 · (n • d) n − d"),
        N_("the mirror of the light direction about the normal, used by Phong's specular term"),
        "lighting",
        {N_("r is d mirrored about n: keep d's part along n, flip the part across it."),
         N_("In the lighting demo, show the vectors: r is where the highlight looks from."),
         N_("return 2.0f * glm::dot(n, d) * n - d;")},
        cpp<Reflect>(&refReflect),
        {{"minus",
          N_("r = d − 2 · (n • d) n: the opposite vector (GLSL's reflect(d, n) expects d towards the surface)"),
          N_("The course's d, « direction de la source de lumière », points from the surface to the light: r = 2 · (n "
             "• d) n − d."),
          cpp<Reflect>(&reflectMinus)},
         {"no-two", N_("the factor 2 forgotten: (n • d) n − d"),
          N_("The part along n is counted twice: 2 · (n • d) n."), cpp<Reflect>(&reflectNoTwo)}},
        reflectCases};
    return ex;
}

const Exercise& flatMeanExercise() {
    static const Exercise ex{
        "flat_mean",
        "06_shading",
        Kind::Cpp,
        "flatMean",
        N_("Flat shading: the mean of the three vertex colours"),
        N_("the course's flat shading, and how it differs from OpenGL's provoking vertex"),
        "shading",
        {N_("The slide says « la couleur moyenne des 3 sommets »: all three count, equally."),
         N_("In the shading demo, compare flat (mean) with flat (provoking vertex)."),
         N_("return (c1 + c2 + c3) / 3.0f;")},
        cpp<Flat>(&refFlat),
        {{"provoking", N_("the last vertex's colour (OpenGL's provoking vertex) instead of the mean"),
          N_("That is what `flat` does in GLSL; the course's flat colour is the mean."), cpp<Flat>(&flatProvoking)},
         {"first-vertex", N_("the first vertex's colour instead of the mean"), N_("Use all three colours."),
          cpp<Flat>(&flatFirst)},
         {"sum", N_("the sum of the three colours, not divided by 3"), N_("A mean divides the sum by the count."),
          cpp<Flat>(&flatSum)}},
        flatCases};
    return ex;
}

}  // namespace ms::exercise
