// ============================================================================================
// mathsynth 1.3 — Projections                            (chapter 1.3, "Les projections")
//
//   M = [1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1/f 0]    M·(x, y, z, 1) = (x, y, z, z/f) ≡ (f·x/z, f·y/z, f, 1)
//   M = [1 0 0 0; 0 1 0 0; 0 0 0 f; 0 0 0 1]      M·(x, y, z, 1) = (x, y, f, 1)
//   posClip = P·V·p,   posNdc = posClip / w,   depth = (z_ndc + 1) / 2
//
// The slide's perspective (the plane (i, j) at distance f from the origin along k) and its
// orthographic projection (« Elle correspond à la perspective cavalière »: the cavalier
// perspective), then the division by w. Parallel lines of direction d meet at the image of
// (d, 0): the vanishing point. f is only the slide's distance of the image plane; OpenGL's
// planes are near and far, its window glFrustum(left, right, bottom, top, near, far); t is
// only the blend.
//
// Left: the outside view (eye, image plane at f, rays, GL's frustum). Right: the image seen
// through the projection, with the horizon and the vanishing point of the rails.
// Controls: f, orthographic, blend t, fovy, near, far, ortho_width, probe p (in the eye's frame),
//           tilt α (the eye looks down), rails_yaw β, show_depth, show_rays;
//           drag to orbit the outside view, PgUp/PgDn for presets; click a pixel of the image view
//           (offscreen: --probe X,Y) to take it back through P: posNdc, its depth, the point seen there.
// Presets: perspective, orthographic, blend, short-f, long-f, vanishing-point, near-far,
//          depth, behind-eye, eye-plane, negative-f, f-zero, near-after-far.
// Files: projections.cpp the demo (parameters, the meshes, the two views and their captions, the
//        probe's hooks); rig.hpp the parameters and the eye's frame, rig.cpp the maths derived
//        from them once per change; scene.cpp the scene through a matrix and the outside view's
//        construction; panel.cpp the panel as a record, --report's values, the pixel probe.
// ============================================================================================
#include <cmath>
#include <string>

#include "app/demo.hpp"
#include "core/language.hpp"
#include "geometry/bodies.hpp"
#include "geometry/tessellation.hpp"
#include "gl/gizmos.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "panel.hpp"
#include "rig.hpp"
#include "scene.hpp"
#include "ui/math_names.hpp"

namespace ms::projections {

using i18n::format;
using i18n::tr;

class Projections : public Demo {
public:
    void declareParams(Params& p) override;
    void init() override;
    // Once per change of a parameter or of the frame's size (the image view's aspect).
    void paramsChanged() override { maths_ = deriveMaths(rig_, frame().pane(2, 1, 1).aspect); }
    void render(const Frame& frame) override;
    Pane probePane(const Frame& f) const override { return f.pane(2, 1, 1); }
    // The framework's probe (a click, --probe X,Y, probe_x/probe_y): a pixel of the image view
    // taken back through the projection.
    ProbeReadout measureProbe(const ProbeSample& s, const Frame&) override {
        const PixelProbe pr = measurePixel(s, rig_, maths_);
        return {pixelReadout(pr), pixelProbeJson(pr)};
    }
    // The panel and --report (keys in docs/03_projections.md), from the derived maths. The pixel
    // probe's readout is in the panel in a window; offscreen --probe prints it, --report writes it.
    void describe(panel::Record& r) const override {
        describeValues(r, rig_, maths_);
        r.value("meshes", tessellations_);
        const ProbeReadout* probe = probeReadout();
        if (probe && !windowed()) r.value("pixel_probe", probe->values);
        describePanel(r, rig_, maths_, windowed() ? probe : nullptr);
    }

private:
    void drawImageOverlay(const Pane& outside, const Pane& image);

    Rig rig_;                       // the parameters
    Maths maths_;                   // derived from them and the image view's aspect (paramsChanged)
    gl::Program* scene_ = nullptr;  // colours
    gl::Program* depth_ = nullptr;  // the depth buffer, for show_depth
    SceneMeshes meshes_;
    json::Value tessellations_ = json::Value::object();  // the meshes' tessellation, for --report
};

void Projections::declareParams(ms::Params& p) {
    // The groups' names are msgids: the panel and the page translate them where they show them.
    const char *const seed = N_("Seed"), *const opengl = N_("OpenGL's projections"), *const scene = N_("Scene");
    p.addFloat("f", &rig_.f, 1.0f, -2.0f, 6.0f).help("distance of the image plane (i, j) along k").group(seed);
    p.addBool("orthographic", &rig_.orthographic, false).help("use the orthographic matrix (blend = 1)").group(seed);
    p.addFloat("blend", &rig_.blend, 0.0f, 0.0f, 1.0f)
        .label("blend t")
        .help("(1 - t)·perspective + t·orthographic")
        .group(seed);
    p.addFloat("fovy", &rig_.fovyDeg, 60.0f, 1.0f, 170.0f)
        .unit("°")
        .help("OpenGL's vertical field of view")
        .group(opengl);
    p.addFloat("near", &rig_.near, 0.1f, 0.01f, 50.0f).help("near clipping plane (distance)").group(opengl);
    p.addFloat("far", &rig_.far, 40.0f, 0.1f, 200.0f).help("far clipping plane (distance)").group(opengl);
    p.addFloat("ortho_width", &rig_.orthoWidth, 5.0f, 0.1f, 20.0f).help("width of glOrtho's window").group(opengl);
    p.addVec3("probe", &rig_.probe, {0.6f, 0.4f, 4.0f}, -10.0f, 40.0f)
        .label("probe p")
        .help("a point in the eye's frame (O, i, j, k)")
        .group(scene);
    p.addFloat("tilt", &rig_.tiltDeg, 15.0f, -45.0f, 45.0f)
        .unit("°")
        .help("the eye looks down by α: its frame is the world turned by α about i")
        .group(scene);
    p.addFloat("rails_yaw", &rig_.railsYawDeg, 0.0f, -60.0f, 60.0f)
        .unit("°")
        .help("turn the rails about j (angle β)")
        .group(scene);
    p.addBool("show_depth", &rig_.showDepth, false)
        .help("image view shows the depth buffer (z_ndc + 1) / 2")
        .group(scene);
    p.addBool("show_rays", &rig_.showRays, true).help("rays from scene points to the eye").group(scene);
    useProbe({.sliders = false,
              .windowOnly = true});  // probe_x, probe_y: the framework's, in the image view, moved by a click
    // From above and behind the eye: k runs up into the picture.
    camera = {.yawDeg = -165.0f, .pitchDeg = 40.0f, .distance = 7.0f, .target = {0.3f, -0.3f, 2.0f}};
}

void Projections::init() {
    scene_ = &loadProgram("projections.vert", "projections.frag");
    depth_ = &loadProgram("projections.vert", "depth.frag");
    // The ground, and a corridor of boxes on both sides of the rails (seed frame: k ahead).
    ms::geometry::MeshData solids;
    for (int i = 0; i < 7; ++i) {
        const float z = 3.0f + 3.0f * float(i);
        ms::geometry::appendBox(solids, {-1.9f, kGroundY + 0.8f, z}, {0.7f, 1.6f, 0.7f}, {0.95f, 0.55f, 0.25f});
        ms::geometry::appendBox(solids, {1.9f, kGroundY + 0.8f, z}, {0.7f, 1.6f, 0.7f}, {0.25f, 0.75f, 0.75f});
    }
    // The ground last, so that the depth test spares the pixels the boxes already cover.
    ms::geometry::appendBox(solids, {0.0f, kGroundY - 0.05f, 17.0f}, {16.0f, 0.1f, 48.0f}, {0.22f, 0.25f, 0.22f});
    meshes_.corridor.upload(solids);
    tessellations_["corridor"] = ms::geometry::tessellation(solids);
    // The rails along +k from their start (0, -1, 0.5), sleepers across them.
    ms::geometry::MeshData rails;
    // 42 units long: past the default far plane, where their images are already at the vanishing point.
    for (float x : {-0.5f, 0.5f})
        ms::geometry::appendBox(rails, {x, 0.05f, 21.0f}, {0.08f, 0.1f, 42.0f}, {0.8f, 0.8f, 0.85f});
    for (int i = 0; i < 42; ++i)
        ms::geometry::appendBox(rails, {0.0f, 0.0f, 0.5f + float(i)}, {1.4f, 0.04f, 0.18f}, {0.45f, 0.3f, 0.2f});
    meshes_.rails.upload(rails);
    tessellations_["rails"] = ms::geometry::tessellation(rails);
    ms::geometry::MeshData grid = ms::geometry::makeGrid(20, 1.0f, glm::vec3(0.36f), glm::vec3(0.5f));
    for (auto& v : grid.vertices) v.position = {v.position.x * 0.4f, kGroundY + 0.005f, v.position.z + 20.0f};
    meshes_.grid.upload(grid);
    tessellations_["grid"] = ms::geometry::tessellation(grid);
}

void Projections::render(const Frame& frame) {
    // The two views side by side: outside view left, image view right.
    const Pane outside = frame.pane(2, 1, 0), image = frame.pane(2, 1, 1);
    const glm::ivec4 &outsideVp = outside.viewport, &imageVp = image.viewport;
    const Rig& rig = rig_;
    const Maths& m = maths_;

    // ---- Outside view: the eye, the plane at f, rays, OpenGL's frustum ----
    glViewport(outsideVp.x, outsideVp.y, outsideVp.z, outsideVp.w);
    drawScene(*scene_, meshes_, rig, outside.proj * camera.view());
    drawConstruction(gizmos(), rig, m);
    gizmos().flush(camera.view(), outside.proj, outsideVp, frame.framebuffer);

    // ---- Image view: the scene through M, on the theme's inset background ----
    const theme::Theme& theme = gizmos().theme();
    glClearColor(theme.insetBg.r, theme.insetBg.g, theme.insetBg.b, 1.0f);
    gl::clearViewport(imageVp, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    drawImageOverlay(outside, image);
    if (!m.image.ok()) return;
    glViewport(imageVp.x, imageVp.y, imageVp.z, imageVp.w);
    drawScene(rig.showDepth ? *depth_ : *scene_, meshes_, rig, m.image.matrix * rig.eyeFromWorld());
    if (m.probeImage.status == mm::ProjectionCase::Ok) gizmos().point(rig.toWorld(rig.probe), kProbeColor, 0.08f);
    // Gizmos take (view, proj): view = half-turn · eye frame, so proj = M · half-turn⁻¹ (its own inverse).
    gizmos().flush(mm::seedToGlEye() * rig.eyeFromWorld(), m.image.matrix * mm::seedToGlEye(), imageVp,
                   frame.framebuffer);
}

// The views' captions, and over the image view its border, the horizon and the vanishing point
// (or why there is no image): the framework's overlay, in framebuffer pixels, drawn by the UI.
void Projections::drawImageOverlay(const Pane& outside, const Pane& image) {
    using Text = gl::OverlayText;
    const Maths& m = maths_;
    const theme::Theme& theme = gizmos().theme();
    gl::Overlay& overlay = gizmos().overlay();
    const glm::vec2 topLeft = image.ndcToPixel({-1.0f, 1.0f}), bottomRight = image.ndcToPixel({1.0f, -1.0f});
    // The captions in the theme's text colours on its label box (the scene under them may be dark
    // in any theme); the orange marks kept visible on its background.
    const glm::vec4 captionColour(theme.textSecondary, 1.0f), hintColour(theme.textDisabled, 1.0f);
    const glm::vec4 warnColour(theme.warning, 1.0f);
    const glm::vec3 markColour = gizmos().ink({1.0f, 0.55f, 0.157f});
    const glm::vec4 markTextColour(gizmos().ink({1.0f, 0.627f, 0.275f}), 1.0f);
    const glm::vec2 outsideCorner(float(outside.rect.x), float(outside.rect.y));
    overlay.text({.at = outsideCorner,
                  .offset = {6, 4},
                  .text = _("outside view"),
                  .color = captionColour,
                  .box = theme.labelBox});
    overlay.text(
        {.at = topLeft, .offset = {6, 4}, .text = _("image: M·p / w"), .color = captionColour, .box = theme.labelBox});
    overlay.text({.at = topLeft,
                  .offset = {6, 6},
                  .row = 1,
                  .text = _("seen from the eye: i ←, j ↑"),
                  .color = hintColour,
                  .box = theme.labelBox});
    overlay.line(topLeft, {topLeft.x, bottomRight.y}, glm::vec4(theme.border, 1.0f), 2.0f);
    if (!m.image.ok()) {
        overlay.text({.at = {topLeft.x, 0.5f * (topLeft.y + bottomRight.y)},
                      .offset = {10, 0},
                      .text = std::string(_("No image.")) + " " + tr(ui::explain(m.image.status)),
                      .color = warnColour,
                      .within = image.rect,
                      .margin = 10,
                      .wrap = true});
        return;
    }
    if (m.probeImage.status != mm::ProjectionCase::Ok)
        overlay.text({.at = {topLeft.x, bottomRight.y},
                      .offset = {6, -6},
                      .valign = Text::VAlign::Bottom,
                      .text = format(_("p is not drawn: {1}"), {tr(ui::caseName(m.probeImage.status))}),
                      .color = warnColour});
    const mm::Projected& horizon = m.horizon;
    if (horizon.status == mm::ProjectionCase::Ok && std::fabs(horizon.posProjected.y) < 1.0f) {
        // The horizon: where every horizontal direction vanishes (the tilt is about i only).
        const float y = image.ndcToPixel({0.0f, horizon.posProjected.y}).y;
        overlay.line({topLeft.x, y}, {bottomRight.x, y}, glm::vec4(markColour, 140.0f / 255.0f), 1.5f);
        overlay.text({.at = {bottomRight.x, y},
                      .offset = {-6, -2},
                      .align = Text::Align::Right,
                      .valign = Text::VAlign::Bottom,
                      .text = _("horizon"),
                      .color = markTextColour});
    }
    const glm::vec3 v = m.vanishingImage.posProjected;
    if (m.vanishingImage.status == mm::ProjectionCase::Ok && std::fabs(v.x) < 1.0f && std::fabs(v.y) < 1.0f) {
        const glm::vec2 c = image.ndcToPixel(glm::vec2(v));
        overlay.circle(c, 7.0f, glm::vec4(markColour, 1.0f), 2.0f, 20);
        overlay.text({.at = c,
                      .offset = {0, 9},
                      .align = Text::Align::Centre,
                      .text = _("vanishing point"),
                      .color = markTextColour,
                      .within = image.rect,
                      .margin = 4});
    }
}

}  // namespace ms::projections

using ms::projections::Projections;
MATHSYNTH_DEMO(Projections, "projections", N_("Projections"), "1.3", "03_projections",
               N_("Perspective and orthographic matrices, the division by w, vanishing points, OpenGL's frustum"))
