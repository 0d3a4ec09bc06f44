// Checks of the GLSL exercises: the lighting terms (chapter 3.2) and Gouraud's interpolation
// (chapter 3.3). The student's functions and the reference are rendered in the same context on
// several presets, each term on its own; each pixel is one input (a normal over the whole sphere,
// a point of the plane around the triangle), so one image holds every n•d, grazing and behind.
#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "exercise/glsl_image.hpp"

namespace ms::exercise {
namespace {

std::string v3(const glm::vec3& v) {
    return "vec3(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

struct LightPreset {
    const char* name;
    glm::vec3 d, v;
    float alpha;
    glm::vec3 C, I;
};

std::vector<Case> lightingCases(std::uint32_t) {
    const LightPreset presets[] = {
        {N_("light above"),
         glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f)),
         {0, 0, 1},
         32.0f,
         {0.8f, 0.4f, 0.2f},
         {1, 1, 1}},
        {N_("grazing light"),
         {1, 0, 0},
         glm::normalize(glm::vec3(0.0f, 0.2f, 1.0f)),
         8.0f,
         {0.2f, 0.6f, 0.9f},
         {0.9f, 0.8f, 0.7f}},
        {N_("light behind the viewer"),
         glm::normalize(glm::vec3(0.0f, 0.0f, 1.0f)),
         {0, 0, 1},
         1.0f,
         {0.5f, 0.5f, 0.5f},
         {1, 0.5f, 0.25f}},
        {N_("sharp highlight"),
         glm::normalize(glm::vec3(-0.6f, 0.3f, 0.74f)),
         glm::normalize(glm::vec3(0.4f, 0.0f, 1.0f)),
         100.0f,
         {1, 1, 1},
         {1, 1, 1}},
    };
    // n over the whole sphere: longitude from uv.x, latitude from uv.y.
    const std::string normal = "    float lon = (uv.x * 2.0 - 1.0) * 3.14159265, lat = (uv.y - 0.5) * 3.14159265;\n"
                               "    vec3 n = vec3(cos(lat) * sin(lon), sin(lat), cos(lat) * cos(lon));\n";
    struct Term { const char* name; std::string call; };
    const Term terms[] = {{"ambientTerm", "result = ambientTerm(C, I);"},
                          {"diffuseTerm", "result = diffuseTerm(C, I, n, d);"},
                          {"specularTerm", "result = specularTerm(C, I, n, d, v, alpha);"}};
    std::vector<Case> cases;
    for (const Term& term : terms)
        for (const LightPreset& p : presets) {
            std::string body = normal + "    vec3 d = " + v3(p.d) + ", v = " + v3(p.v) +
                               ";\n    float alpha = " + std::to_string(p.alpha) + ";\n    vec3 C = " + v3(p.C) +
                               ", I = " + v3(p.I) + ";\n    " + term.call;
            std::string input = i18n::format(
                _("{1}: n over the sphere (pixel = longitude, latitude), d = {2}, v = {3}, α = {4}, C = {5}, I = {6}"),
                {_(p.name), fmt(p.d), fmt(p.v), fmt(p.alpha), fmt(p.C), fmt(p.I)});
            cases.push_back({std::string(term.name) + " (" + _(p.name) + ")", input,
                             [body](const Impl& impl) { return renderGlsl(impl.glsl, body); }});
        }
    return cases;
}

std::vector<Case> gouraudCases(std::uint32_t seed) {
    Rng rng(seed);
    std::vector<std::array<glm::vec3, 3>> colours = {{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                                                     {{{1, 1, 1}, {0, 0, 0}, {0.5f, 0.25f, 0}}}};
    for (int i = 0; i < 2; ++i) colours.push_back({rng.vec3(0, 1), rng.vec3(0, 1), rng.vec3(0, 1)});
    // λ of the pixel in the triangle A, B, C of the unit square, by signed areas (outside too: some λ < 0).
    const std::string bary = "    vec2 A = vec2(0.1, 0.1), B = vec2(0.9, 0.25), Cp = vec2(0.3, 0.9);\n"
                             "    float area = (B.x - A.x) * (Cp.y - A.y) - (Cp.x - A.x) * (B.y - A.y);\n"
                             "    float l1 = ((B.x - uv.x) * (Cp.y - uv.y) - (Cp.x - uv.x) * (B.y - uv.y)) / area;\n"
                             "    float l2 = ((Cp.x - uv.x) * (A.y - uv.y) - (A.x - uv.x) * (Cp.y - uv.y)) / area;\n"
                             "    vec3 lambda = vec3(l1, l2, 1.0 - l1 - l2);\n";
    std::vector<Case> cases;
    for (const auto& c : colours) {
        std::string body =
            bary + "    result = gouraudColor(lambda, " + v3(c[0]) + ", " + v3(c[1]) + ", " + v3(c[2]) + ");";
        cases.push_back({"gouraudColor(C1 = " + fmt(c[0]) + ", C2 = " + fmt(c[1]) + ", C3 = " + fmt(c[2]) + ")",
                         i18n::format(_("the triangle A (0.1, 0.1), B (0.9, 0.25), C (0.3, 0.9) in the image; λ of "
                                        "every pixel; C1 = {1}, C2 = {2}, C3 = {3}"),
                                      {fmt(c[0]), fmt(c[1]), fmt(c[2])}),
                         [body](const Impl& impl) { return renderGlsl(impl.glsl, body); }});
    }
    return cases;
}

Impl lightingVariant(const char* function, const char* code) {
    return Impl{nullptr, replaceFunction(readShader("common/lighting_terms.glsl"), function, code)};
}
Impl gouraudVariant(const char* code) {
    return Impl{nullptr, replaceFunction(readShader("common/gouraud.glsl"), "gouraudColor", code)};
}

}  // namespace

const Exercise& lightingTermsExercise() {
    static const Exercise ex{
        "lighting_terms",
        "05_lighting",
        Kind::Glsl,
        "ambientTerm, diffuseTerm, specularTerm",
        N_("The lighting model in GLSL: ambient, diffuse, specular"),
        N_("the three terms of the illumination model, and the cases the slide leaves implicit (light behind, grazing "
           "light)"),
        "lighting",
        {N_("Each term is a product of the object's colour, the light's colour and a factor: 1, (n • d), (v • r)^α."),
         N_("In the lighting demo, turn each term on alone, and move the light behind the object."),
         N_("ambient: C_a * I_a; diffuse: C_d * I_d * max(dot(n, d), 0.0); specular: 0 if dot(n, d) <= 0, else C_s * "
            "I_s * pow(max(dot(v, r), 0.0), alpha).")},
        Impl{nullptr, readShader("common/lighting_terms.glsl")},
        {{"no-max", N_("diffuse without max(0, n • d): light subtracts on the dark side"),
          N_("A light behind the surface gives nothing, not a negative colour: max(dot(n, d), 0.0)."),
          lightingVariant(
              "diffuseTerm",
              "vec3 diffuseTerm(vec3 C_d, vec3 I_d, vec3 n, vec3 d) {\n    return C_d * I_d * dot(n, d);\n}")},
         {"no-guard", N_("specular without the guard: a highlight when the light is behind the surface"),
          N_("When n • d ≤ 0 the light does not reach the surface: return vec3(0.0) before the power."),
          lightingVariant(
              "specularTerm",
              "vec3 specularTerm(vec3 C_s, vec3 I_s, vec3 n, vec3 d, vec3 v, float alpha) {\n"
              "    vec3 r = 2.0 * dot(n, d) * n - d;\n    return C_s * I_s * pow(max(dot(v, r), 0.0), alpha);\n}")},
         {"reflect-sign", N_("r = d − 2 · (n • d) n: the reflected direction has the wrong sign"),
          N_("GLSL's reflect(i, n) wants i towards the surface: reflect(-d, n), or write 2.0 * dot(n, d) * n - d."),
          lightingVariant(
              "specularTerm",
              "vec3 specularTerm(vec3 C_s, vec3 I_s, vec3 n, vec3 d, vec3 v, float alpha) {\n"
              "    if (dot(n, d) <= 0.0) return vec3(0.0);\n    vec3 r = d - 2.0 * dot(n, d) * n;\n"
              "    float b = max(dot(v, r), 0.0);\n    return C_s * I_s * (b <= 0.0 ? 0.0 : pow(b, alpha));\n}")},
         {"pow-negative",
          N_("pow(v • r, α) without max(0, v • r): GLSL's pow of a negative base is undefined (NaN or garbage)"),
          N_("GLSL defines pow(x, y) only for x >= 0: clamp first, pow(max(dot(v, r), 0.0), alpha)."),
          lightingVariant("specularTerm",
                          "vec3 specularTerm(vec3 C_s, vec3 I_s, vec3 n, vec3 d, vec3 v, float alpha) {\n"
                          "    if (dot(n, d) <= 0.0) return vec3(0.0);\n    vec3 r = 2.0 * dot(n, d) * n - d;\n"
                          "    return C_s * I_s * pow(dot(v, r), alpha);\n}")}},
        lightingCases,
        2e-3f};
    return ex;
}

const Exercise& gouraudExercise() {
    static const Exercise ex{
        "gouraud",
        "06_shading",
        Kind::Glsl,
        "gouraudColor",
        N_("Gouraud: barycentric interpolation of the vertex colours"),
        N_("what the rasterizer does between the vertices: C(P) = λ1·C1 + λ2·C2 + λ3·C3"),
        "shading",
        {N_("Each vertex's colour weighs as much as the point is close to it: its λ."),
         N_("In the shading demo, choose Gouraud and look at a vertex: its colour is exactly C_i there."),
         N_("return lambda.x * C1 + lambda.y * C2 + lambda.z * C3;")},
        Impl{nullptr, readShader("common/gouraud.glsl")},
        {{"flat-mean", N_("the flat colour (the mean) instead of the interpolation"),
          N_("The mean is flat shading; Gouraud weighs each colour by its λ."),
          gouraudVariant(
              "vec3 gouraudColor(vec3 lambda, vec3 C1, vec3 C2, vec3 C3) {\n    return (C1 + C2 + C3) / 3.0;\n}")},
         {"wrong-vertex", N_("the weights on the wrong vertices (λ1 with C3, λ3 with C1)"),
          N_("λ1 belongs to A, whose colour is C1."),
          gouraudVariant("vec3 gouraudColor(vec3 lambda, vec3 C1, vec3 C2, vec3 C3) {\n    return lambda.x * C3 + "
                         "lambda.y * C2 + lambda.z * C1;\n}")},
         {"provoking", N_("the last vertex's colour everywhere (GLSL's flat qualifier)"),
          N_("That is the provoking vertex; interpolate instead."),
          gouraudVariant("vec3 gouraudColor(vec3 lambda, vec3 C1, vec3 C2, vec3 C3) {\n    return C3;\n}")}},
        gouraudCases,
        2e-3f};
    return ex;
}

}  // namespace ms::exercise
