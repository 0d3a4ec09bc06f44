#include "readouts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "core/language.hpp"
#include "math/course.hpp"
#include "ui/math_names.hpp"
#include "ui/widgets.hpp"

namespace ms::shading {

namespace {
constexpr glm::vec3 kTrianglePos[3] = {{-1.5f, -1.2f, 0.0f}, {1.5f, -1.2f, 0.0f}, {0.0f, 1.5f, 0.0f}};
constexpr glm::vec3 kTriangleColor[3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};

glm::vec3 lambdaUsed(const PixelReadout& r) { return r.perspectiveCorrect ? r.corrected.lambda : r.screen.lambda; }

constexpr glm::vec3 kRebuiltColor{1.0f, 0.85f, 0.2f};  // λ·P and its sub-triangles: yellow
constexpr glm::vec3 kSurfaceColor{1.0f, 0.3f, 1.0f};   // λ'·(A, B, C): magenta
constexpr float kGap = 10.0f;                           // px: the lines stop short of λ·P, clear of the probe ring
constexpr float kFront = 0.999f;                        // z of the overlay: in front of the triangle (ortho below)

bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
glm::vec3 onTop(glm::vec2 px) { return {px, kFront}; }

// A closed polygon of n sides around `c` (n = 4: a diamond).
void polygon(gl::Gizmos& g, glm::vec2 c, float radius, int n, const glm::vec3& color) {
    for (int i = 0; i < n; ++i) {
        const float a0 = 6.2831853f * float(i) / float(n), a1 = 6.2831853f * float(i + 1) / float(n);
        const glm::vec2 p0 = c + radius * glm::vec2(std::cos(a0), std::sin(a0)),
                        p1 = c + radius * glm::vec2(std::cos(a1), std::sin(a1));
        g.line(onTop(p0), onTop(p1), color);
    }
}

size_t mostSamples(const ModeTimers& timers) {
    size_t n = 0;
    for (const gl::GpuTimer& t : timers) n = std::max(n, t.samples());
    return n;
}
}  // namespace

geometry::MeshData singleTriangle() {
    geometry::MeshData m;
    for (int i = 0; i < 3; ++i) {
        m.vertices.push_back({kTrianglePos[i], {0, 0, 1}, kTriangleColor[i], {}});
        m.indices.push_back(std::uint32_t(i));
    }
    return m;
}

std::vector<glm::vec4> flatTexels(const std::vector<math::Triangle>& triangles, const math::VertexShade& shade) {
    std::vector<glm::vec4> texels;
    texels.reserve(triangles.size());
    for (const math::Triangle& t : triangles)
        texels.emplace_back(math::shadePoint(math::ShadingMode::FlatMean, t, glm::vec3(math::kThird), shade), 1.0f);
    return texels;
}

math::VertexShade courseModel(const math::Material& material, const math::Light& light, const glm::vec3& eye,
                              bool lit) {
    return [material, light, eye, lit](const glm::vec3& pos, const glm::vec3& n, const glm::vec3& color) {
        if (!lit) return color;
        math::Material m = material;
        m.ambient *= color;
        m.diffuse *= color;
        const math::Light lights[] = {light};
        return math::shade(m, lights, {pos, n, math::viewDirTowards(eye, pos)}).color;
    };
}

// ---- the single triangle: λ of the probed pixel ------------------------------------------
PixelReadout readPixel(const ProbeSample& sample, const glm::mat4& mvp, const math::Triangle& world,
                       math::ShadingMode mode, bool perspectiveCorrect, const math::VertexShade& shade) {
    PixelReadout r;
    r.pixel = sample.pixel;
    r.rendered = sample.color;
    const glm::vec2 centre = glm::vec2(r.pixel) + 0.5f;  // pixel centre, top-left origin
    glm::vec2 screen[3];
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 clip = mvp * glm::vec4(kTrianglePos[i], 1.0f);
        r.w[i] = clip.w;
        screen[i] = sample.pane.ndcToPixel(glm::vec2(clip) / clip.w);
    }
    r.screen = math::barycentricInCourse(centre, screen[0], screen[1], screen[2]);
    r.corrected = math::perspectiveCorrectInCourse(r.screen.lambda, r.w);
    r.inside = math::inside(r.screen);
    r.mode = mode;
    r.perspectiveCorrect = perspectiveCorrect;
    r.expected = math::shadePoint(mode, world, lambdaUsed(r), shade);
    // The scene's construction: P = λ1·P1 + λ2·P2 + λ3·P3 on screen, and the 3D point of λ'.
    for (int i = 0; i < 3; ++i) r.corner[size_t(i)] = screen[i];
    r.overTriangle = math::inside(math::barycentric(centre, screen[0], screen[1], screen[2]));
    r.rebuilt = r.screen.lambda.x * screen[0] + r.screen.lambda.y * screen[1] + r.screen.lambda.z * screen[2];
    const glm::vec3 surface = math::interpolate(r.corrected.lambda, kTrianglePos[0], kTrianglePos[1], kTrianglePos[2]);
    const glm::vec4 clip = mvp * glm::vec4(surface, 1.0f);
    if (r.corrected.ok() && clip.w > 1e-4f) r.surface = sample.pane.ndcToPixel(glm::vec2(clip) / clip.w);
    return r;
}

void drawConstruction(const PixelReadout& r, const Pane& pane, glm::ivec2 framebuffer, gl::Gizmos& g) {
    if (!r.overTriangle || !r.screen.ok()) return;
    if (finite(r.rebuilt)) {
        for (const glm::vec2& p : r.corner) {
            const glm::vec2 d = r.rebuilt - p;
            const float length = glm::length(d);
            if (length > kGap) g.line(onTop(p), onTop(p + d * ((length - kGap) / length)), kRebuiltColor);
        }
        polygon(g, r.rebuilt, 3.5f, 12, kRebuiltColor);
    }
    if (r.surface && finite(*r.surface)) {
        for (float radius : {11.0f, 12.0f})
            polygon(g, *r.surface, radius, 4, kSurfaceColor);  // two lines: bold enough to see
        // And the gap, from the probe ring to where λ' puts the point (none when λ' is right).
        const glm::vec2 probe = glm::vec2(r.pixel) + 0.5f, d = *r.surface - probe;
        if (glm::length(d) > kGap) g.line(onTop(probe + d * (kGap / glm::length(d))), onTop(*r.surface), kSurfaceColor);
    }
    // Pixels of the pane, top-left origin, onto its viewport; z = kFront maps to depth ≈ 0.
    const glm::ivec4& rc = pane.rect;
    g.flush(glm::mat4(1.0f), glm::ortho(float(rc.x), float(rc.x + rc.z), float(rc.y + rc.w), float(rc.y), -1.0f, 1.0f),
            pane.viewport, framebuffer);
}

void describePixel(const PixelReadout& r, bool windowed, panel::Record& p) {
    p.heading("pixel_heading", _("One triangle: the pixel in the ring"));
    p.note("pixel_hint", windowed ? _("The ring follows the cursor.")
                                  : _("Move it with --set probe_x=U --set probe_y=V (0..1) or --probe X,Y."));
    for (int i = 0; i < 3; ++i) {
        const std::string name = "C" + std::to_string(i + 1);
        p.formula("triangle_" + name, name + " = " + ui::tuple(kTriangleColor[i]));
    }
    if (!r.screen.ok()) {
        p.warning("screen_lambda_status", i18n::tr(ui::describe(r.screen.status)));
        return;
    }
    p.formula("screen_lambda", i18n::format(_("screen λ = {1}"), {ui::tuple(r.screen.lambda)}) +
                                   (r.inside ? "" : _("   (outside: a λ < 0)")));
    if (r.corrected.ok())
        p.formula("corrected_lambda", "λi' = (λi / wi) / Σ (λj / wj) = " + ui::tuple(r.corrected.lambda));
    else
        p.warning("corrected_lambda_status", i18n::tr(ui::describe(r.corrected.status)));
    if (r.inside)
        p.formula("expected",
                  i18n::format(_("{1}: C = {2}"), {i18n::tr(ui::shadingModeName(r.mode)), ui::tuple(r.expected)}) +
                      (r.perspectiveCorrect ? _("   with λ'") : _("   with screen λ (noperspective)")));
    else
        p.warning("outside", _("Outside the triangle: a λ < 0, so no fragment is drawn here."));
    const glm::vec3 sum = math::interpolate(lambdaUsed(r), kTriangleColor[0], kTriangleColor[1], kTriangleColor[2]);
    p.formula("lambda_sum",
              "Σ λi·Ci = " + ui::tuple(sum) +
                  i18n::format(_(",  mean = {1}"), {ui::tuple(math::course().flatMean(
                                                       kTriangleColor[0], kTriangleColor[1], kTriangleColor[2]))}));
    if (r.inside) p.formula("rendered", i18n::format(_("rendered pixel = {1}"), {ui::tuple(r.rendered)}));
    p.note("interpolation",
           r.perspectiveCorrect
               ? _("Perspective-correct: λ' are the 3D coordinates of the surface point seen there.")
               : _("Screen-linear: λ measured on screen; on a tilted triangle the far half gets too much room."));
}

std::string probeText(const PixelReadout& r) {
    const std::string expected =
        r.inside ? ui::tuple(r.expected) : _("none (outside the triangle: a λ < 0, no fragment)");
    return i18n::format(
        _("pixel ({1}, {2})\n  screen λ = {3}\n  perspective-correct λ' = {4}\n  expected C = {5}\n  rendered = {6}"),
        {std::to_string(r.pixel.x), std::to_string(r.pixel.y), ui::tuple(r.screen.lambda),
         ui::tuple(r.corrected.lambda), expected, ui::tuple(r.rendered)});
}

json::Value toJson(const PixelReadout& r) {
    json::Value p = json::Value::object();
    p["pixel"] = r.pixel;
    p["screen_lambda"] = r.screen.lambda;
    p["corrected_lambda"] = r.corrected.lambda;
    p["w"] = r.w;
    p["perspective_correct"] = r.perspectiveCorrect;
    p["inside"] = r.inside;
    if (r.inside) p["expected"] = r.expected;
    p["rendered"] = r.rendered;
    return p;
}

// ---- a mesh: its largest triangle on screen, at the centroid -----------------------------
MeshReadout readMesh(const math::Triangle& t, int index, size_t triangles, const math::VertexShade& shade) {
    MeshReadout r;
    r.index = index;
    r.triangles = triangles;
    for (size_t i = 0; i < 3; ++i) r.vertexColor[i] = shade(t[i].position, t[i].normal, t[i].color);
    const glm::vec3 centre(math::kThird);
    r.flat = math::shadePoint(math::ShadingMode::FlatMean, t, centre, shade);
    r.gouraud = math::shadePoint(math::ShadingMode::Gouraud, t, centre, shade);
    r.phong = math::shadePoint(math::ShadingMode::Phong, t, centre, shade);
    r.faceNormal = math::shadePoint(math::ShadingMode::FlatFaceNormal, t, centre, shade);
    r.provoking = math::provokingVertex(r.vertexColor[0], r.vertexColor[1], r.vertexColor[2]);
    return r;
}

void describeMesh(const MeshReadout& r, bool aimed, bool tooManyArrows, panel::Record& p) {
    p.value("largest_triangle.index", r.index);
    json::Value colors = json::Value::array();
    for (const glm::vec3& ci : r.vertexColor) colors.push(ci);
    p.value("largest_triangle.vertex_colors", std::move(colors));
    p.heading("largest_heading", _("The largest triangle on screen"));
    p.note("largest_note", i18n::format(_("Ci: the lighting C_af + C_df + C_sf at vertex i; {1} triangles."),
                                        {std::to_string(r.triangles)}));
    for (size_t i = 0; i < 3; ++i) {
        const std::string name = "C" + std::to_string(i + 1);
        p.formula("largest_" + name, name + " = " + ui::tuple(r.vertexColor[i]));
    }
    p.formula("largest_triangle.flat", i18n::format(_("flat: (C1 + C2 + C3) / 3 = {1}"), {ui::tuple(r.flat)}), r.flat);
    p.formula("largest_triangle.gouraud",
              i18n::format(_("Gouraud at the centroid, λ = (1/3, 1/3, 1/3): {1}"), {ui::tuple(r.gouraud)}), r.gouraud);
    p.formula("largest_triangle.phong", i18n::format(_("Phong at the centroid: {1}"), {ui::tuple(r.phong)}), r.phong);
    p.formula("largest_triangle.face_normal",
              i18n::format(_("face normal at the centroid: {1}"), {ui::tuple(r.faceNormal)}), r.faceNormal);
    p.formula("largest_triangle.provoking",
              i18n::format(_("provoking vertex (the 3rd): {1}"), {ui::tuple(r.provoking)}), r.provoking);
    if (aimed)
        p.note("aim_note", _("The light is aimed so that v • r = 1 at this centroid: Phong lights the peak, "
                             "Gouraud sees only the vertices."));
    if (tooManyArrows) p.warning("too_many_arrows", _("Too many vertices for normal arrows: lower segments."));
}

// ---- the slide's interpolation section ---------------------------------------------------
std::vector<PanelLine> interpolationLines(const glm::vec3& d, const math::Material& material) {
    return {
        {"slide_flat", _("flat:     C = (C1 + C2 + C3) / 3,  « la couleur moyenne des 3 sommets »")},
        {"slide_gouraud", _("Gouraud:  C(P) = λ1·C1 + λ2·C2 + λ3·C3,  « interpolation des couleurs de chaque sommet "
                            "en chaque point du triangle » (on graphics cards since 1999)")},
        {"slide_phong", _("Phong:    « interpolation des couleurs et des normales » (on graphics cards since 2003): "
                          "n(P) = normalize(λ1·n1 + λ2·n2 + λ3·n3) and the colour λ1·C1 + λ2·C2 + λ3·C3, "
                          "then C(P) = C_af + C_df + C_sf at n(P)")},
        {"opengl_flats",
         _("OpenGL flat: the provoking (last) vertex's C3;  face normal: n = normalize((B − A) × (C − A))")},
        {"slide_d",
         i18n::format(_("d = −direction / ‖direction‖ = {1}: the slide's d, « direction de la source de lumière »"),
                      {ui::tuple(d)})},
        {"material", i18n::format(_("C_a = {1} (its own colour, as on the slide)   C_d = {2}   C_s = {3}   α = {4}"),
                                  {ui::tuple(material.ambient), ui::tuple(material.diffuse),
                                   ui::tuple(material.specular), ui::num(material.shininess, 1)})},
        {"beyond_slide", _("Beyond the slide: the colours Ci are the course's model C_af + C_df + C_sf with "
                           "max(0, n • d), max(0, v • r) and C_f bounded to [0, 1]; a vertex's own colour multiplies "
                           "C_a and C_d")},
    };
}

void describeInterpolation(const std::vector<PanelLine>& lines, panel::Record& p) {
    p.heading("interpolation_heading", _("L'interpolation de couleurs"));
    p.note("interpolation_note",
           _("A graphics card knows colours only at the vertices: inside a triangle it interpolates."));
    p.formula("barycentric", "P = λ1·A + λ2·B + λ3·C,   λ1 + λ2 + λ3 = 1");
    for (const PanelLine& line : lines) p.formula(line.key, line.text);
}

json::Value linesJson(const std::vector<PanelLine>& lines) {
    json::Value texts = json::Value::array();
    for (const PanelLine& line : lines) texts.push(line.text);
    return texts;
}

// ---- the cost of each mode ---------------------------------------------------------------
bool lightsPerFragment(math::ShadingMode mode) {
    return mode == math::ShadingMode::Phong || mode == math::ShadingMode::FlatFaceNormal;
}

long evaluations(const WorkCount& w, math::ShadingMode mode) {
    if (w.fragments[size_t(mode)] < 0) return -1;  // not drawn this frame
    return lightsPerFragment(mode) ? w.fragments[size_t(mode)] : long(w.vertices);
}

json::Value toJson(const WorkCount& w) {
    json::Value v = json::Value::object();
    v["vertices"] = w.vertices;
    v["triangles"] = w.triangles;
    json::Value& modes = v["modes"];
    modes = json::Value::object();
    for (int m = 0; m < math::kShadingModeCount; ++m) {
        if (w.fragments[size_t(m)] < 0) continue;
        json::Value& e = modes[kModeKeys[m]];
        e["fragments"] = w.fragments[size_t(m)];
        e["per"] = lightsPerFragment(math::ShadingMode(m)) ? "fragment" : "vertex";
        e["evaluations"] = evaluations(w, math::ShadingMode(m));
    }
    return v;
}

void describeCost(const ModeTimers& timers, const WorkCount* work, bool windowed, panel::Record& p) {
    p.heading("cost_heading", _("Cost: « gourmand en puissance de calcul »"));
    if (work) {
        for (int m = 0; m < math::kShadingModeCount; ++m) {
            const long n = evaluations(*work, math::ShadingMode(m));
            if (n < 0) continue;
            const std::string mode = i18n::tr(ui::shadingModeName(math::ShadingMode(m)));
            p.formula(std::string("work_") + kModeKeys[m],
                      lightsPerFragment(math::ShadingMode(m))
                          ? i18n::format(_("{1}: the model computed {2} times, once per fragment drawn"),
                                         {mode, std::to_string(n)})
                          : i18n::format(_("{1}: the model computed {2} times, once per vertex ({3} triangles × 3)"),
                                         {mode, std::to_string(n), std::to_string(work->triangles)}));
        }
        const long g = evaluations(*work, math::ShadingMode::Gouraud),
                   ph = evaluations(*work, math::ShadingMode::Phong);
        if (g > 0 && ph >= 0)
            p.formula("work_ratio",
                      i18n::format(_("Phong / Gouraud = {1} / {2} = {3}× the work of the lighting model"),
                                   {std::to_string(ph), std::to_string(g),
                                    ui::num(float(double(ph) / double(g)), 1)}));
        p.note("work_counted", _("Counted this frame: the vertices each draw sends, and its fragments that reach the "
                                 "image (GL_SAMPLES_PASSED)."));
    }
    if (!windowed) {
        p.note("time_offscreen",
               _("GPU time per mode (timer queries) is shown in a window; offscreen, --bench prints it."));
        return;
    }
    p.note("time_median",
           _("Median of the last 16 timed frames (one in 32): timer query | draw between two glFinish."));
    for (int m = 0; m < math::kShadingModeCount; ++m) {
        if (timers[m].empty()) continue;
        const std::string mode = i18n::tr(ui::shadingModeName(math::ShadingMode(m)));
        const std::string finish = ui::num(float(timers[m].finishMedianMs()), 2);
        p.formula(std::string("time_") + kModeKeys[m],
                  gl::GpuTimer::kQueries  // none in the browser (gpu_timer.cpp)
                      ? i18n::format(_("{1}: {2} ms | {3} ms"),
                                     {mode, ui::num(float(timers[m].queryMedianMs()), 2), finish})
                      : i18n::format(_("{1}: no timer query in WebGL 2 | {2} ms"), {mode, finish}));
    }
    p.note("time_llvmpipe", _("llvmpipe's timer queries do not isolate one draw; the glFinish time does."));
}

std::vector<BenchRow> benchRows(const ModeTimers& timers) {
    std::vector<BenchRow> rows;
    const size_t window = mostSamples(timers);
    if (window < 5) return rows;  // too few timed frames for a median
    for (int m = 0; m < math::kShadingModeCount; ++m) {
        if (timers[m].empty()) continue;
        const std::string mode = ui::shadingModeName(math::ShadingMode(m));
        rows.push_back({mode + ": timer query", timers[m].queryMedianMs(window), "ms"});
        rows.push_back({mode + ": glFinish", timers[m].finishMedianMs(window), "ms"});
    }
    return rows;
}

}  // namespace ms::shading
