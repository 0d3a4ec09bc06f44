// Checks of the C++ exercises of chapter 3 beyond r: the light's direction d for each type of
// source, Blinn's half vector, the spot's cone, the ambient term (which needs neither n nor d),
// the barycentric coordinates of a pixel, their perspective correction, and Phong's normal.
#include <cmath>

#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/course.hpp"
#include "math/interpolation.hpp"
#include "math/lighting.hpp"

namespace ms::exercise {
namespace {

using math::Light;
using math::LightType;
using LightDir = glm::vec3(const Light&, const glm::vec3&);
using Half = glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&);
using Spot = float(const Light&, const glm::vec3&);
using Ambient = glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&, const glm::vec3&);
using Bary = glm::vec3(const glm::vec2&, const glm::vec2&, const glm::vec2&, const glm::vec2&);
using PerspCorrect = glm::vec3(const glm::vec3&, const glm::vec3&);
using PhongNormal = glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&, const glm::vec3&);

glm::vec3 refLightDir(const Light& l, const glm::vec3& p) { return math::lightDirOf(l, p); }
glm::vec3 refHalf(const glm::vec3& d, const glm::vec3& v, const glm::vec3& n) { return math::halfDirOf(d, v, n); }
float refSpot(const Light& l, const glm::vec3& d) { return math::spotFactorAt(l, d); }
glm::vec3 refAmbient(const glm::vec3& ca, const glm::vec3& ia, const glm::vec3& n, const glm::vec3& d) {
    return math::ambientOf(ca, ia, n, d);
}
glm::vec3 refBary(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    return math::barycentricLambda(p, a, b, c);
}
glm::vec3 refPersp(const glm::vec3& l, const glm::vec3& w) { return math::perspectiveCorrectLambda(l, w); }
glm::vec3 refPhong(const glm::vec3& l, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3) {
    return math::phongNormalOf(l, n1, n2, n3);
}

// ---- the known mistakes, once each
glm::vec3 lightDirAway(const Light& l, const glm::vec3& p) {  // from the light to the point
    return -math::lightDirAt(l, p);
}
glm::vec3 lightDirPlusDirection(const Light& l, const glm::vec3& p) {  // directional: +direction
    if (l.type == LightType::Directional) return glm::normalize(l.direction);
    return math::lightDirAt(l, p);
}
glm::vec3 lightDirNotUnit(const Light& l, const glm::vec3& p) {
    if (l.type == LightType::Directional) return -l.direction;
    return l.position - p;
}
glm::vec3 lightDirSpotAsDirectional(const Light& l, const glm::vec3& p) {  // a spot's axis taken for d
    if (l.type == LightType::Spot) return glm::normalize(-l.direction);
    return math::lightDirAt(l, p);
}
glm::vec3 halfNotUnit(const glm::vec3& d, const glm::vec3& v, const glm::vec3&) { return d + v; }
glm::vec3 halfMinus(const glm::vec3& d, const glm::vec3& v, const glm::vec3& n) { return math::halfDirOf(d, -v, n); }
glm::vec3 halfNoFallback(const glm::vec3& d, const glm::vec3& v, const glm::vec3&) { return glm::normalize(d + v); }
float spotDegrees(const Light& l, const glm::vec3& d) {  // cos of the cutoff taken in radians while it is in degrees
    if (l.type != LightType::Spot) return 1.0f;
    float c = glm::dot(-d, glm::normalize(l.direction));
    return c < std::cos(l.spotCutoffDeg) ? 0.0f : std::pow(c, l.spotExponent);
}
float spotPlusD(const Light& l, const glm::vec3& d) {  // θ measured from d instead of −d
    return math::spotFactorOf(l, -d);
}
float spotNoExponent(const Light& l, const glm::vec3& d) {
    Light hard = l;
    hard.spotExponent = 0.0f;
    return math::spotFactorOf(hard, d);
}
glm::vec3 ambientLambert(const glm::vec3& ca, const glm::vec3& ia, const glm::vec3& n, const glm::vec3& d) {
    return ca * ia * std::max(glm::dot(n, d), 0.0f);
}
glm::vec3 ambientRaw(const glm::vec3& ca, const glm::vec3& ia, const glm::vec3& n, const glm::vec3& d) {
    return ca * ia * glm::dot(n, d);
}
glm::vec3 ambientSum(const glm::vec3& ca, const glm::vec3& ia, const glm::vec3&, const glm::vec3&) { return ca + ia; }
glm::vec3 baryWrongVertex(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {  // λ1 ↔ λ3
    glm::vec3 l = math::barycentric(p, a, b, c).lambda;
    return {l.z, l.y, l.x};
}
glm::vec3 baryUnsigned(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    float abc = std::fabs(math::signedArea2(a, b, c));
    return glm::vec3(std::fabs(math::signedArea2(p, b, c)), std::fabs(math::signedArea2(a, p, c)),
                     std::fabs(math::signedArea2(a, b, p))) /
           abc;
}
glm::vec3 baryNotDivided(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b,
                         const glm::vec2& c) {  // the areas themselves
    return 0.5f * glm::vec3(math::signedArea2(p, b, c), math::signedArea2(a, p, c), math::signedArea2(a, b, p));
}
glm::vec3 perspTimesW(const glm::vec3& l, const glm::vec3& w) { return l * w / glm::dot(l, w); }
glm::vec3 perspNotRenormalised(const glm::vec3& l, const glm::vec3& w) { return l / w; }
glm::vec3 perspScreen(const glm::vec3& l, const glm::vec3&) { return l; }
glm::vec3 phongNotUnit(const glm::vec3& l, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3) {
    return math::interpolate(l, n1, n2, n3);
}
glm::vec3 phongWrongVertex(const glm::vec3& l, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3) {
    return math::interpolateNormal(l, n3, n2, n1, n3).normal;
}
glm::vec3 phongMean(const glm::vec3&, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3) {
    return glm::normalize(n1 + n2 + n3);
}

const char* typeName(LightType t) {
    return t == LightType::Point ? "point" : t == LightType::Directional ? "directional" : "spot";
}
std::string describe(const Light& l) {
    std::string s = std::string(typeName(l.type)) + " light";
    if (l.type != LightType::Directional) s += " at " + fmt(l.position);
    if (l.type != LightType::Point) s += ", direction " + fmt(l.direction);
    if (l.type == LightType::Spot) s += ", cutoff " + fmt(l.spotCutoffDeg) + "°, exponent " + fmt(l.spotExponent);
    return s;
}
Light makeLight(LightType type, glm::vec3 position, glm::vec3 direction, float cutoffDeg = 30.0f,
                float exponent = 0.0f) {
    Light l;
    l.type = type;
    l.position = position;
    l.direction = direction;
    l.spotCutoffDeg = cutoffDeg;
    l.spotExponent = exponent;
    return l;
}

std::vector<Case> lightDirCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<std::pair<Light, glm::vec3>> in = {
        {makeLight(LightType::Point, {0, 0, 5}, {0, 0, -1}), {0, 0, 0}},
        {makeLight(LightType::Point, {1, 2, 3}, {0, 0, -1}), {0.5f, -1, 0}},
        {makeLight(LightType::Directional, {0, 0, 5}, {0, -2, 0}), {1, 1, 1}},
        {makeLight(LightType::Directional, {9, 9, 9}, {1, -1, -1}), {0, 0, 0}},
        {makeLight(LightType::Spot, {0, 4, 0}, {0, -1, 0}), {1, 0, 0}},
    };
    for (int i = 0; i < 4; ++i)
        in.push_back(
            {makeLight(static_cast<LightType>(i % 3), rng.vec3(-4, 4), rng.vec3(-1, 1) + glm::vec3(0, 0, 1.5f)),
             rng.vec3(-1, 1)});
    std::vector<Case> cases;
    for (const auto& [l, p] : in)
        cases.push_back({"lightDirAt(" + describe(l) + ", P = " + fmt(p) + ")", describe(l) + "; P = " + fmt(p),
                         [l, p](const Impl& impl) { return vecBehaviour(fnOf<LightDir>(impl)(l, p)); }});
    return cases;
}

std::vector<Case> halfCases(std::uint32_t seed) {
    Rng rng(seed);
    glm::vec3 n{0, 0, 1};
    std::vector<std::array<glm::vec3, 3>> in = {
        {{glm::normalize(glm::vec3(1, 0, 1)), glm::normalize(glm::vec3(-1, 0, 1)), n}},
        {{n, n, n}},
        {{glm::normalize(glm::vec3(0.3f, 0.4f, 0.8f)), glm::normalize(glm::vec3(0, -0.2f, 1)), n}}};
    for (int i = 0; i < 4; ++i) in.push_back({{rng.unit(), rng.unit(), n}});
    in.push_back({{glm::normalize(glm::vec3(1, 0, 1)), -glm::normalize(glm::vec3(1, 0, 1)), n}} /* d + v = 0 */);
    std::vector<Case> cases;
    for (const auto& x : in)
        cases.push_back(
            {"halfDirOf(d = " + fmt(x[0]) + ", v = " + fmt(x[1]) + ", n = " + fmt(x[2]) + ")",
             "d = " + fmt(x[0]) + ", v = " + fmt(x[1]) + ", n = " + fmt(x[2]) + " (d + v = " + fmt(x[0] + x[1]) + ")",
             [x](const Impl& impl) { return vecBehaviour(fnOf<Half>(impl)(x[0], x[1], x[2])); }});
    return cases;
}

std::vector<Case> spotCases(std::uint32_t seed) {
    Rng rng(seed);
    // d at a point seen from the light at angle θ off the axis (the axis is -k, the light above).
    auto dAt = [](float thetaDeg) {
        float t = glm::radians(thetaDeg);
        return -glm::vec3(std::sin(t), 0.0f, -std::cos(t));  // the ray light -> point is (sin θ, 0, −cos θ)
    };
    struct In { Light l; glm::vec3 d; std::string where; };
    std::vector<In> in = {
        {makeLight(LightType::Spot, {0, 0, 5}, {0, 0, -1}, 30, 2), dAt(10), "10° off the axis"},
        {makeLight(LightType::Spot, {0, 0, 5}, {0, 0, -1}, 30, 0), dAt(20), "20° off the axis"},
        {makeLight(LightType::Spot, {0, 0, 5}, {0, 0, -1}, 30, 0), dAt(40), "40° off the axis (outside)"},
        {makeLight(LightType::Spot, {0, 0, 5}, {0, 0, -3}, 45, 8), dAt(0), "on the axis (axis not unit)"},
        {makeLight(LightType::Spot, {0, 0, 5}, {0, 0, -1}, 60, 4), dAt(50), "50° off the axis"},
        {makeLight(LightType::Point, {0, 0, 5}, {0, 0, -1}, 10, 4), dAt(50), "50° off (a point light)"},
        {makeLight(LightType::Directional, {0, 0, 5}, {0, 0, -1}, 10, 4), dAt(50), "50° off (a directional light)"},
    };
    for (int i = 0; i < 3; ++i) {
        float cutoff = rng.nice(15, 80, 0), theta = rng.nice(0, 85, 0);
        if (std::fabs(theta - cutoff) < 1) theta += 3;
        in.push_back({makeLight(LightType::Spot, {0, 0, 5}, {0, 0, -1}, cutoff, rng.nice(0, 10, 0)), dAt(theta),
                      fmt(theta) + "° off the axis"});
    }
    std::vector<Case> cases;
    for (const In& x : in)
        cases.push_back({"spotFactorOf(" + describe(x.l) + ", d = " + fmt(x.d) + ")",
                         describe(x.l) + "; d = " + fmt(x.d) + ", " + x.where, [x](const Impl& impl) {
                             float f = fnOf<Spot>(impl)(x.l, x.d);
                             return values({f}, fmt(f));
                         }});
    return cases;
}

std::vector<Case> ambientCases(std::uint32_t seed) {
    Rng rng(seed);
    glm::vec3 n{0, 0, 1};
    struct In { glm::vec3 ca, ia, d; };
    std::vector<In> in = {
        {{0.2f, 0.3f, 0.4f}, {1, 1, 1}, glm::normalize(glm::vec3(0.5f, 0, -0.8f))} /* light behind: n•d < 0 */,
        {{0.2f, 0.3f, 0.4f}, {1, 1, 1}, glm::normalize(glm::vec3(1, 0, 1))},
        {{0.5f, 0.5f, 0.5f}, {0.2f, 0.4f, 0.8f}, {1, 0, 0}} /* grazing */};
    for (int i = 0; i < 4; ++i) in.push_back({rng.vec3(0, 1), rng.vec3(0, 1), rng.unit()});
    std::vector<Case> cases;
    for (const In& x : in)
        cases.push_back(
            {"ambientOf(C_a = " + fmt(x.ca) + ", I_a = " + fmt(x.ia) + ", n = " + fmt(n) + ", d = " + fmt(x.d) + ")",
             "C_a = " + fmt(x.ca) + ", I_a = " + fmt(x.ia) + ", n = " + fmt(n) + ", d = " + fmt(x.d) +
                 " (n•d = " + fmt(glm::dot(n, x.d)) + ")",
             [x, n](const Impl& impl) { return vecBehaviour(fnOf<Ambient>(impl)(x.ca, x.ia, n, x.d)); }});
    return cases;
}

std::vector<Case> baryCases(std::uint32_t seed) {
    Rng rng(seed);
    glm::vec2 a{0, 0}, b{4, 0}, c{0, 2};
    struct In { glm::vec2 p, a, b, c; };
    std::vector<In> in = {
        {{1, 0.5f}, a, b, c},          {{5, 1}, a, b, c} /* outside */,      {{0, 0}, a, b, c} /* at A */,
        {{2, 1}, a, b, c} /* on BC */, {{1, 0.5f}, a, c, b} /* clockwise */, {{-1, -1}, {1, 1}, {3, 1.5f}, {2, 4}}};
    for (int i = 0; i < 4; ++i) {
        glm::vec2 ra{rng.nice(-3, 0), rng.nice(-3, 0)}, rb{rng.nice(1, 4), rng.nice(-2, 1)},
            rc{rng.nice(-1, 2), rng.nice(2, 4)};
        in.push_back({{rng.nice(-2, 3), rng.nice(-2, 3)}, ra, rb, rc});
    }
    auto f2 = [](const glm::vec2& v) { return "(" + fmt(v.x) + ", " + fmt(v.y) + ")"; };
    std::vector<Case> cases;
    for (const In& x : in)
        cases.push_back(
            {"barycentric(p = " + f2(x.p) + ", A = " + f2(x.a) + ", B = " + f2(x.b) + ", C = " + f2(x.c) + ")",
             "p = " + f2(x.p) + " in the triangle A = " + f2(x.a) + ", B = " + f2(x.b) + ", C = " + f2(x.c),
             [x](const Impl& impl) { return vecBehaviour(fnOf<Bary>(impl)(x.p, x.a, x.b, x.c)); }});
    return cases;
}

std::vector<Case> perspCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<std::pair<glm::vec3, glm::vec3>> in = {{{0.5f, 0.5f, 0}, {1, 3, 1}},
                                                       {{0.2f, 0.3f, 0.5f}, {2, 2, 2}} /* equal w: no change */,
                                                       {{1, 0, 0}, {1, 5, 2}} /* at a vertex */,
                                                       {{0.25f, 0.25f, 0.5f}, {0.5f, 4, 10}}};
    for (int i = 0; i < 4; ++i) {
        float l1 = rng.nice(0, 1), l2 = rng.nice(0, 1 - l1);
        in.push_back({{l1, l2, 1 - l1 - l2}, rng.vec3(0.5f, 8)});
    }
    std::vector<Case> cases;
    for (const auto& [l, w] : in)
        cases.push_back({"perspectiveCorrect(λ = " + fmt(l) + ", w = " + fmt(w) + ")",
                         "λ on the screen = " + fmt(l) + ", the vertices' w = " + fmt(w),
                         [l, w](const Impl& impl) { return vecBehaviour(fnOf<PerspCorrect>(impl)(l, w)); }});
    return cases;
}

std::vector<Case> phongCases(std::uint32_t seed) {
    Rng rng(seed);
    glm::vec3 n1 = glm::normalize(glm::vec3(1, 0, 1)), n2 = glm::normalize(glm::vec3(0, 1, 1)),
              n3 = glm::normalize(glm::vec3(-1, -1, 1));
    std::vector<std::array<glm::vec3, 4>> in = {{{{0.6f, 0.3f, 0.1f}, n1, n2, n3}},
                                                {{{1, 0, 0}, n1, n2, n3}} /* at A */,
                                                {{{0.5f, 0.5f, 0}, n1, n2, n3}} /* on AB */,
                                                {{{0.2f, 0.2f, 0.6f}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}} /* flat */};
    for (int i = 0; i < 4; ++i) {
        float l1 = rng.nice(0, 1), l2 = rng.nice(0, 1 - l1);
        glm::vec3 m = rng.unit();
        auto near = [&] { return glm::normalize(m + 0.6f * rng.unit()); };
        in.push_back({{{l1, l2, 1 - l1 - l2}, near(), near(), near()}});
    }
    std::vector<Case> cases;
    for (const auto& x : in)
        cases.push_back(
            {"phongNormal(λ = " + fmt(x[0]) + ")",
             "λ = " + fmt(x[0]) + ", n1 = " + fmt(x[1]) + ", n2 = " + fmt(x[2]) + ", n3 = " + fmt(x[3]),
             [x](const Impl& impl) { return vecBehaviour(fnOf<PhongNormal>(impl)(x[0], x[1], x[2], x[3])); }});
    return cases;
}

}  // namespace

const Exercise& lightDirExercise() {
    static const Exercise ex{
        "light_dir",
        "05_lighting",
        Kind::Cpp,
        "lightDirAt",
        N_("The light's direction d: a point against a directional light"),
        N_("d for each type of source of the slide: towards a position, or against a direction of travel"),
        "lighting",
        {N_("d goes from the surface towards the light, unit: for a point or a spot towards its position, for a "
            "directional light against the way it travels."),
         N_("In the lighting demo, compare the point and directional presets: the directions d converge on the light, "
            "then become parallel."),
         N_("point, spot: normalize(light.position − P); directional: normalize(−light.direction).")},
        cpp<LightDir>(&refLightDir),
        {{"away", N_("d from the light to the point (P − position): every term sees the light from behind"),
          N_("The course's d points to the light: position − P, not P − position."), cpp<LightDir>(&lightDirAway)},
         {"plus-direction", N_("+direction for a directional light: the direction it travels, not where it comes from"),
          N_("A directional light's direction is where its rays go; d goes back towards the source: −direction."),
          cpp<LightDir>(&lightDirPlusDirection)},
         {"not-unit", N_("d not normalised (‖d‖ = 1 is one of the slide's conventions)"),
          N_("Divide by the length: the diffuse term n • d is a cosine only for unit vectors."),
          cpp<LightDir>(&lightDirNotUnit)},
         {"spot-as-directional", N_("a spot treated as a directional light (its axis taken for d)"),
          N_("A spot has a position: d goes towards it, as for a point light; its axis only shapes the cone."),
          cpp<LightDir>(&lightDirSpotAsDirectional)}},
        lightDirCases};
    return ex;
}

const Exercise& halfVectorExercise() {
    static const Exercise ex{
        "half_vector",
        "05_lighting",
        Kind::Cpp,
        "halfDirOf",
        N_("Blinn's half vector h = (d + v) / ‖d + v‖"),
        N_("the vector halfway between the light and the viewer, which Blinn-Phong's (n • h)^α uses instead of (v • "
           "r)^α"),
        "lighting",
        {N_("d and v are unit: their sum points halfway between them, but is not unit. When it is 0, there is no "
            "halfway: use n."),
         N_("In the lighting demo, open the half-vector preset: h is drawn at the probed point, halfway between d and "
            "v."),
         N_("glm::vec3 s = d + v; float l = glm::length(s); return l > 1e-6f ? s / l : n;")},
        cpp<Half>(&refHalf),
        {{"not-unit", N_("h not normalised: d + v"), N_("‖d + v‖ = 2 cos(angle/2), not 1: divide by it."),
          cpp<Half>(&halfNotUnit)},
         {"minus", N_("the difference d − v instead of the sum"), N_("Halfway between two unit vectors is their sum."),
          cpp<Half>(&halfMinus)},
         {"no-fallback", N_("no case for d + v = 0: NaN when the light faces the viewer"),
          N_("normalize(0) is 0/0: when ‖d + v‖ is about 0, return n."), cpp<Half>(&halfNoFallback)}},
        halfCases};
    return ex;
}

const Exercise& spotConeExercise() {
    static const Exercise ex{
        "spot_cone",
        "05_lighting",
        Kind::Cpp,
        "spotFactorOf",
        N_("The spot's cone"),
        N_("the slide's « autres caractéristiques pour le spot »: inside the cone or not, and the falloff (cos "
           "θ)^exponent"),
        "lighting",
        {N_("θ is the angle between the spot's axis and the ray from the light to the point, which is −d. Compare "
            "cosines: cos θ >= cos(cutoff), with the cutoff turned into radians."),
         N_("In the lighting demo, open the spot preset and widen the cutoff: the lit disc grows; raise the exponent: "
            "it fades towards its edge."),
         N_("if (light.type != LightType::Spot) return 1; c = dot(−d, normalize(axis)); return c < "
            "cos(radians(cutoff)) ? 0 : pow(c, exponent);")},
        cpp<Spot>(&refSpot),
        {{"degrees", N_("the cutoff given to cos in degrees (cos(30) is cos of 30 radians)"),
          N_("std::cos takes radians: glm::radians(light.spotCutoffDeg)."), cpp<Spot>(&spotDegrees)},
         {"plus-d", N_("θ measured from d instead of −d (the ray goes from the light to the point)"),
          N_("d points from the point to the light; the spot's axis points away from the light: compare the axis with "
             "−d."),
          cpp<Spot>(&spotPlusD)},
         {"no-exponent", N_("the exponent ignored: a hard-edged disc"),
          N_("Inside the cone the factor is (cos θ)^exponent, not 1."), cpp<Spot>(&spotNoExponent)}},
        spotCases};
    return ex;
}

const Exercise& ambientTermExercise() {
    static const Exercise ex{
        "ambient_term",
        "05_lighting",
        Kind::Cpp,
        "ambientOf",
        N_("The ambient term C_af = C_a · I_a"),
        N_("the term that needs no direction: light that comes from everywhere, even behind the surface"),
        "lighting",
        {N_("The ambient light has no direction: neither n nor d appears in C_af = C_a · I_a."),
         N_("In the lighting demo, open ambient-only: the whole object, lit side and dark side, gets the same colour."),
         N_("return C_a * I_a;")},
        cpp<Ambient>(&refAmbient),
        {{"lambert",
          N_("the ambient term multiplied by max(n • d, 0), like the diffuse term: the dark side goes black"),
          N_("Only the diffuse and specular terms depend on the light's direction; C_af = C_a · I_a."),
          cpp<Ambient>(&ambientLambert)},
         {"n-dot-d", N_("the ambient term multiplied by n • d: negative on the dark side"),
          N_("C_af has no n • d at all: the slide's formula is C_a · I_a."), cpp<Ambient>(&ambientRaw)},
         {"sum", N_("C_a + I_a instead of the product"), N_("The colours combine per channel by a product: C_a · I_a."),
          cpp<Ambient>(&ambientSum)}},
        ambientCases};
    return ex;
}

const Exercise& barycentricExercise() {
    static const Exercise ex{
        "barycentric",
        "06_shading",
        Kind::Cpp,
        "barycentric",
        N_("Barycentric coordinates of a pixel"),
        N_("λ1, λ2, λ3 as ratios of signed areas: what every interpolation of the chapter weighs with"),
        "shading",
        {N_("λ1 is the share of the triangle opposite A: area(P, B, C) / area(A, B, C). Signed areas make λ negative "
            "outside."),
         N_("In the shading demo, open the triangle preset and probe a pixel: λ1 is 1 at A, 0 on the edge BC, negative "
            "beyond it."),
         N_("s(X, Y, Z) = (Y − X).x·(Z − X).y − (Z − X).x·(Y − X).y; return vec3(s(p, b, c), s(a, p, c), s(a, b, p)) / "
            "s(a, b, c);")},
        cpp<Bary>(&refBary),
        {{"wrong-vertex", N_("each λ paired with the wrong sub-triangle (λ1 and λ3 swapped)"),
          N_("λ1 belongs to A: its sub-triangle is the one without A, (P, B, C)."), cpp<Bary>(&baryWrongVertex)},
         {"unsigned", N_("unsigned areas: points outside the triangle get only positive λ"),
          N_("Keep the areas' signs (no fabs): outside the triangle one λ must be negative, and the three still sum to "
             "1."),
          cpp<Bary>(&baryUnsigned)},
         {"not-divided", N_("the sub-triangles' areas not divided by the whole triangle's"),
          N_("λ1 + λ2 + λ3 = 1: divide each area by area(A, B, C)."), cpp<Bary>(&baryNotDivided)}},
        baryCases};
    return ex;
}

const Exercise& perspectiveCorrectExercise() {
    static const Exercise ex{
        "perspective_correct",
        "06_shading",
        Kind::Cpp,
        "perspectiveCorrect",
        N_("Perspective-correct interpolation: λ/w"),
        N_("why λ measured on the screen are not the 3D point's, and the division by w that corrects them"),
        "shading",
        {N_("After the division by w, what is linear on the screen is C/w and 1/w: interpolate λ_i/w_i, then divide by "
            "the sum of the λ_i/w_i."),
         N_("In the shading demo, compare the triangle and triangle-linear presets: the same colours, interpolated "
            "with λ' and with the screen's λ."),
         N_("glm::vec3 q = lambdaScreen / wClip; return q / (q.x + q.y + q.z);")},
        cpp<PerspCorrect>(&refPersp),
        {{"times-w", N_("λ multiplied by w instead of divided"),
          N_("Far vertices (large w) must weigh less on the screen: λ_i / w_i."), cpp<PerspCorrect>(&perspTimesW)},
         {"not-renormalised", N_("λ/w not divided by their sum (λ' no longer sum to 1)"),
          N_("Divide by λ1/w1 + λ2/w2 + λ3/w3, so that λ1' + λ2' + λ3' = 1."),
          cpp<PerspCorrect>(&perspNotRenormalised)},
         {"screen-linear", N_("the screen's λ returned as they are (what a 2D rasterizer does)"),
          N_("The screen's λ are right only when the three w are equal: divide each by its w."),
          cpp<PerspCorrect>(&perspScreen)}},
        perspCases};
    return ex;
}

const Exercise& phongNormalExercise() {
    static const Exercise ex{
        "phong_normal",
        "06_shading",
        Kind::Cpp,
        "phongNormal",
        N_("Phong shading: the interpolated normal"),
        N_("interpolating normals, and renormalising them as the convention ‖n‖ = 1 requires"),
        "shading",
        {N_("Inside the triangle λ1·n1 + λ2·n2 + λ3·n3 is shorter than 1: normalise it, or the highlight dims between "
            "the vertices."),
         N_("In the shading demo, open coarse-highlight: with Phong the highlight stays bright between the vertices."),
         N_("return glm::normalize(lambda.x * n1 + lambda.y * n2 + lambda.z * n3);")},
        cpp<PhongNormal>(&refPhong),
        {{"not-unit", N_("the interpolated normal not renormalised (the highlight dims inside the triangle)"),
          N_("A weighted mean of unit vectors is shorter than 1: divide by its length."),
          cpp<PhongNormal>(&phongNotUnit)},
         {"wrong-vertex", N_("the weights on the wrong vertices (λ1 with n3)"),
          N_("λ1 belongs to A, whose normal is n1."), cpp<PhongNormal>(&phongWrongVertex)},
         {"mean", N_("the mean of the three normals everywhere (one normal per triangle)"),
          N_("That is a face normal: weigh each vertex's normal by its λ."), cpp<PhongNormal>(&phongMean)}},
        phongCases};
    return ex;
}

}  // namespace ms::exercise
