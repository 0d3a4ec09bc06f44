// ============================================================================================
// mathsynth 1.3 — Projections                            (chapter 1.3, "Les projections")
//
//   perspective   M = [1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1/f 0]   (x, y, z, 1) -> (f·x/z, f·y/z, f)
//   orthographic  M = [1 0 0 0; 0 1 0 0; 0 0 0 f; 0 0 0 1]     (x, y, z, 1) -> (x, y, f)
//   then divide by w. Parallel lines of direction d meet at the image of (d, 0): the vanishing
//   point. OpenGL: posClip = P·V·p, posNdc = posClip / w, depth = (z_ndc + 1) / 2.
//
// Left: the outside view (eye, image plane at f, rays, GL's frustum). Right: the image seen
// through the projection, with the horizon and the vanishing point of the rails.
// Controls: f, orthographic, blend t, fovy, near, far, ortho_width, probe p (in the eye's frame),
//           tilt α (the eye looks down), rails_yaw β, show_depth, show_rays;
//           drag to orbit the outside view, PgUp/PgDn for presets; click a pixel of the image view
//           (offscreen: --probe X,Y) to take it back through P: posNdc, its depth, the point seen there.
// Presets: perspective, orthographic, blend, short-f, long-f, vanishing-point, near-far,
//          depth, behind-eye, eye-plane, negative-f, f-zero, near-after-far.
// ============================================================================================
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "app/demo.hpp"
#include "geometry/bodies.hpp"
#include "geometry/gizmos.hpp"
#include "geometry/tessellation.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "math/projections.hpp"
#include "math/transforms.hpp"
#include "ui/language.hpp"
#include "ui/widgets.hpp"

namespace mm = ms::math;
using ms::ui::num;
using ms::i18n::format;
using ms::i18n::tr;

namespace {

constexpr float kGroundY = -1.0f;                     // the ground plane y = -1
constexpr float kFilmHalfHeight = 0.57735f;           // tan 30°: fovy = 60° at f = 1
constexpr glm::vec3 kProbeColor{1.0f, 0.25f, 0.85f};  // p and its image
constexpr glm::vec3 kRayColor{0.95f, 0.85f, 0.35f};
constexpr glm::vec3 kVanishColor{1.0f, 0.55f, 0.15f};
constexpr glm::vec3 kFrustumColor{0.45f, 0.75f, 1.0f};
// The slides' matrices, cell by cell.
constexpr const char* kPerspCells[16] = {"1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "1/f", "0"};
constexpr const char* kOrthoCells[16] = {"1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "0", "f", "0", "0", "0", "1"};

// The fovy that frames the same film (half-height kFilmHalfHeight) at distance f, as a preset value.
// A preset value: --set syntax, dot-decimal in every language (ui::num is for display).
std::string fovyForFocal(float f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", double(glm::degrees(mm::fovyFromFocal(f, kFilmHalfHeight))));
    return buf;
}

ms::json::Value projectedJson(const mm::Projected& p) {
    ms::json::Value v = ms::json::Value::object();
    v["status"] = mm::caseKey(p.status);
    v["homogeneous"] = p.posHomogeneous;
    if (p.divided) v["divided"] = p.posProjected;
    return v;
}

ImVec2 toImGui(glm::vec2 px) {
    const ImVec2 s = ImGui::GetIO().DisplayFramebufferScale;
    return {px.x / s.x, px.y / s.y};
}

}  // namespace

class Projections : public ms::Demo {
public:
    void declareParams(ms::Params& p) override {
        p.addFloat("f", &f_, 1.0f, -2.0f, 6.0f).help("distance of the image plane (i, j) along k").group("Seed");
        p.addBool("orthographic", &orthographic_, false).help("use the orthographic matrix (blend = 1)").group("Seed");
        p.addFloat("blend", &blend_, 0.0f, 0.0f, 1.0f).label("blend t").help("(1 - t)·perspective + t·orthographic").group("Seed");
        p.addFloat("fovy", &fovyDeg_, 60.0f, 1.0f, 170.0f).unit("°").help("OpenGL's vertical field of view").group("OpenGL");
        p.addFloat("near", &near_, 0.1f, 0.01f, 50.0f).help("near clipping plane (distance)").group("OpenGL");
        p.addFloat("far", &far_, 40.0f, 0.1f, 200.0f).help("far clipping plane (distance)").group("OpenGL");
        p.addFloat("ortho_width", &orthoWidth_, 5.0f, 0.1f, 20.0f).help("width of glOrtho's window").group("OpenGL");
        p.addVec3("probe", &probe_, {0.6f, 0.4f, 4.0f}, -10.0f, 40.0f).label("probe p").help("a point in the eye's frame (O, i, j, k)").group("Scene");
        p.addFloat("tilt", &tiltDeg_, 15.0f, -45.0f, 45.0f).unit("°").help("the eye looks down by α: its frame is the world turned by α about i").group("Scene");
        p.addFloat("rails_yaw", &railsYawDeg_, 0.0f, -60.0f, 60.0f).unit("°").help("turn the rails about j (angle β)").group("Scene");
        p.addBool("show_depth", &showDepth_, false).help("image view shows the depth buffer (z_ndc + 1) / 2").group("Scene");
        p.addBool("show_rays", &showRays_, true).help("rays from scene points to the eye").group("Scene");
        useProbe({.sliders = false});  // probe_x, probe_y: the framework's, in the image view, moved by a click
        // From above and behind the eye: k runs up into the picture.
        camera = {.yawDeg = -165.0f, .pitchDeg = 40.0f, .distance = 7.0f, .target = {0.3f, -0.3f, 2.0f}};

        p.addPreset("perspective", "Perspective: the rails meet at the vanishing point", {});
        p.addPreset("orthographic", "Orthographic: parallel lines stay parallel", {{"orthographic", "true"}});
        p.addPreset("blend", "Halfway: the eye moves back by t·f/(1 − t)", {{"blend", "0.5"}});
        p.addPreset("short-f", "Short f, same film: wide angle", {{"f", "0.5"}, {"fovy", fovyForFocal(0.5f)}});
        p.addPreset("long-f", "Long f, same film: telephoto", {{"f", "3"}, {"fovy", fovyForFocal(3.0f)}, {"tilt", "4"}});
        p.addPreset("vanishing-point", "Rails turned by β: the vanishing point slides on the horizon", {{"rails_yaw", "12"}});
        p.addPreset("near-far", "near = 2.5, far = 12: OpenGL clips what lies outside", {{"near", "2.5"}, {"far", "12"}});
        p.addPreset("depth", "Depth buffer: z_ndc is not linear in distance", {{"show_depth", "true"}, {"near", "0.5"}});
        p.addPreset("behind-eye", "p behind the eye: w < 0", {{"probe", "0.6,0.4,-2"}, {"camera_target", "0.3,-0.3,0.5"}, {"camera_distance", "8"}});
        p.addPreset("eye-plane", "p on the eye plane: w = 0", {{"probe", "0.9,0.4,0"}, {"camera_target", "0.3,-0.3,0.5"}, {"camera_distance", "8"}});
        p.addPreset("negative-f", "f < 0: the plane behind the eye (camera obscura)", {{"f", "-1"}});
        p.addPreset("f-zero", "f → 0: every image collapses onto the eye", {{"f", "0"}});
        p.addPreset("near-after-far", "near ≥ far: no depth range", {{"near", "20"}, {"far", "10"}});
        // What the class should notice at each step (lecture mode L, --list-presets).
        p.caption("perspective", "The slide's perspective matrix puts z/f into w: the division by w shrinks distant points, and parallel rails meet at the horizon.");
        p.caption("orthographic", "The orthographic matrix leaves w = 1: no division, sizes do not depend on distance and parallel lines stay parallel.");
        p.caption("blend", "Between the two: the eye backs away by t·f/(1 − t) while the image keeps its size; at t = 1 the eye is at infinity, orthographic.");
        p.caption("short-f", "A short distance f to the image plane, on the same film: a wide field of view and a strong perspective.");
        p.caption("long-f", "A long f: a narrow field of view, the scene looks flatter, closer to the orthographic picture.");
        p.caption("vanishing-point", "Turning the rails by β slides their vanishing point along the horizon: each family of parallel lines has its own.");
        p.caption("near-far", "OpenGL's frustum keeps only what lies between near and far: the rest is clipped away.");
        p.caption("depth", "After the division by w, z_ndc is not linear in distance: most of the depth precision sits close to near.");
        p.caption("behind-eye", "A point behind the eye gets w < 0: the division by w flips it over, which is why clipping comes before the division.");
        p.caption("eye-plane", "A point on the eye's plane gets w = 0: its image is at infinity, there is nothing to divide by.");
        p.caption("negative-f", "With f < 0 the image plane lies behind the eye, as in a camera obscura: the picture is upside down.");
        p.caption("f-zero", "As f → 0 the entry 1/f grows without bound and the whole image collapses onto the eye: f = 0 is no projection.");
        p.caption("near-after-far", "With near ≥ far no depth is left between the two planes: the frustum is empty and nothing can be drawn.");
    }

    void init() override {
        scene_ = &loadProgram("scene.vert", "scene.frag");
        depth_ = &loadProgram("scene.vert", "depth.frag");
        // The ground, and a corridor of boxes on both sides of the rails (seed frame: k ahead).
        ms::geometry::MeshData solids;
        for (int i = 0; i < 7; ++i) {
            const float z = 3.0f + 3.0f * float(i);
            ms::geometry::appendBox(solids, {-1.9f, kGroundY + 0.8f, z}, {0.7f, 1.6f, 0.7f}, {0.95f, 0.55f, 0.25f});
            ms::geometry::appendBox(solids, {1.9f, kGroundY + 0.8f, z}, {0.7f, 1.6f, 0.7f}, {0.25f, 0.75f, 0.75f});
        }
        // The ground last, so that the depth test spares the pixels the boxes already cover.
        ms::geometry::appendBox(solids, {0.0f, kGroundY - 0.05f, 17.0f}, {16.0f, 0.1f, 48.0f}, {0.22f, 0.25f, 0.22f});
        corridor_.upload(solids);
        meshes_["corridor"] = ms::geometry::tessellation(solids);
        // The rails along +k from their start (0, -1, 0.5), sleepers across them.
        ms::geometry::MeshData rails;
        // 42 units long: past the default far plane, where their images are already at the vanishing point.
        for (float x : {-0.5f, 0.5f}) ms::geometry::appendBox(rails, {x, 0.05f, 21.0f}, {0.08f, 0.1f, 42.0f}, {0.8f, 0.8f, 0.85f});
        for (int i = 0; i < 42; ++i) ms::geometry::appendBox(rails, {0.0f, 0.0f, 0.5f + float(i)}, {1.4f, 0.04f, 0.18f}, {0.45f, 0.3f, 0.2f});
        rails_.upload(rails);
        meshes_["rails"] = ms::geometry::tessellation(rails);
        ms::geometry::MeshData grid = ms::geometry::makeGrid(20, 1.0f, glm::vec3(0.36f), glm::vec3(0.5f));
        for (auto& v : grid.vertices) v.position = {v.position.x * 0.4f, kGroundY + 0.005f, v.position.z + 20.0f};
        grid_.upload(grid);
        meshes_["grid"] = ms::geometry::tessellation(grid);
    }

    void render(const ms::Frame& frame) override {
        // The two views side by side: outside view left, image view right.
        const ms::Pane outside = frame.pane(2, 1, 0), image = frame.pane(2, 1, 1);
        const glm::ivec4 &outsideVp = outside.viewport, &imageVp = image.viewport;
        updateMath();

        // ---- Outside view: the eye, the plane at f, rays, OpenGL's frustum ----
        const glm::mat4& outsideProj = outside.proj;
        glViewport(outsideVp.x, outsideVp.y, outsideVp.z, outsideVp.w);
        drawScene(outsideProj * camera.view(), false);
        drawConstruction();
        gizmos().flush(camera.view(), outsideProj, outsideVp, frame.framebuffer);

        // ---- Image view: the scene through M, on a slightly lighter background ----
        glEnable(GL_SCISSOR_TEST);
        glScissor(imageVp.x, imageVp.y, imageVp.z, imageVp.w);
        glClearColor(0.16f, 0.17f, 0.2f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        ImDrawList* draw = ImGui::GetBackgroundDrawList();
        const glm::ivec2 fb = frame.framebuffer;
        auto ndcToPx = [&](glm::vec2 ndc) { return toImGui(image.ndcToPixel(ndc)); };
        const ImVec2 topLeft = ndcToPx({-1.0f, 1.0f}), bottomRight = ndcToPx({1.0f, -1.0f});
        draw->AddText(ImVec2(toImGui({float(outside.rect.x), float(outside.rect.y)}).x + 6, 4), IM_COL32(200, 200, 210, 255), _("outside view"));
        draw->AddText(ImVec2(topLeft.x + 6, topLeft.y + 4), IM_COL32(200, 200, 210, 255), _("image: M·p / w"));
        draw->AddText(ImVec2(topLeft.x + 6, topLeft.y + 6 + ImGui::GetFontSize()), IM_COL32(150, 150, 160, 255),
                      _("seen from the eye: i ←, j ↑"));
        draw->AddLine(ImVec2(topLeft.x, topLeft.y), ImVec2(topLeft.x, bottomRight.y), IM_COL32(90, 90, 100, 255), 2.0f);
        if (!image_.ok()) {
            const std::string text = std::string(_("No image.")) + " " + tr(mm::explain(image_.status));
            draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(topLeft.x + 10, 0.5f * (topLeft.y + bottomRight.y)),
                          IM_COL32(255, 190, 80, 255), text.c_str(), nullptr, bottomRight.x - topLeft.x - 20);
            return;
        }
        glViewport(imageVp.x, imageVp.y, imageVp.z, imageVp.w);
        drawScene(image_.matrix * eyeFromWorld(), showDepth_);
        if (probeImage_.status == mm::ProjectionCase::Ok) gizmos().point(toWorld(probe_), kProbeColor, 0.08f);
        else draw->AddText(ImVec2(topLeft.x + 6, bottomRight.y - ImGui::GetFontSize() - 6), IM_COL32(255, 190, 80, 255),
                           format(_("p is not drawn: {1}"), {tr(mm::caseName(probeImage_.status))}).c_str());
        // Gizmos take (view, proj): view = half-turn · eye frame, so proj = M · half-turn⁻¹ (its own inverse).
        gizmos().flush(mm::seedToGlEye() * eyeFromWorld(), image_.matrix * mm::seedToGlEye(), imageVp, fb);
        const mm::Projected horizon = mm::vanishingPoint(image_.matrix, toEye({0.0f, 0.0f, 1.0f}));
        if (horizon.status == mm::ProjectionCase::Ok && std::fabs(horizon.posProjected.y) < 1.0f) {
            // The horizon: where every horizontal direction vanishes (the tilt is about i only).
            const float y = ndcToPx({0.0f, horizon.posProjected.y}).y;
            draw->AddLine(ImVec2(topLeft.x, y), ImVec2(bottomRight.x, y), IM_COL32(255, 140, 40, 140), 1.5f);
            const char* horizonText = _("horizon");
            draw->AddText(ImVec2(bottomRight.x - ImGui::CalcTextSize(horizonText).x - 6, y - ImGui::GetFontSize() - 2),
                          IM_COL32(255, 160, 70, 255), horizonText);
        }
        const mm::Projected vpNdc = mm::vanishingPoint(image_.matrix, railsDir());
        if (vpNdc.status == mm::ProjectionCase::Ok && std::fabs(vpNdc.posProjected.x) < 1.0f && std::fabs(vpNdc.posProjected.y) < 1.0f) {
            const ImVec2 c = ndcToPx(glm::vec2(vpNdc.posProjected));
            draw->AddCircle(c, 7.0f, IM_COL32(255, 140, 40, 255), 20, 2.0f);
            const char* vanishText = _("vanishing point");
            const float w = ImGui::CalcTextSize(vanishText).x;
            draw->AddText(ImVec2(std::clamp(c.x - 0.5f * w, topLeft.x + 4, bottomRight.x - w - 4), c.y + 9),
                          IM_COL32(255, 160, 70, 255), vanishText);
        }
    }

    // The framework's probe (a click, --probe X,Y, probe_x/probe_y): a pixel of the image view
    // taken back through the projection.
    ms::Pane probePane(const ms::Frame& f) const override { return f.pane(2, 1, 1); }
    ms::ProbeReadout measureProbe(const ms::ProbeSample& s, const ms::Frame&) override {
        const PixelProbe pr = measurePixel(s);
        return {pixelReadout(pr), pixelProbeJson(pr)};
    }

    void drawUi() override {
        updateMath();
        const float t = blendT();
        ms::ui::heading(t == 0.0f ? _("Seed: perspective, plane (i, j) at distance f along k")
                                  : (t == 1.0f ? _("Seed: orthographic") : _("Seed: (1 − t)·perspective + t·orthographic")));
        if (t == 0.0f || t == 1.0f) {
            ms::ui::matrixSymbolic("M", t == 0.0f ? kPerspCells : kOrthoCells, 4, 4);
            // The numbers beside the slide's symbols when the panel is wide enough, else below.
            if (ImGui::GetContentRegionAvail().x > 22.0f * ImGui::GetFontSize()) ImGui::SameLine();
        }
        ms::ui::matrix(t == 0.0f || t == 1.0f ? "" : "M", seedM_, 0, 2);
        if (seedFocal_.status != mm::ProjectionCase::Ok && t < 1.0f) ms::ui::warning(tr(mm::explain(seedFocal_.status)));
        float eyeBack = 0.0f;
        if (t > 0.0f && mm::seedBlendEyeBack(f_, t, &eyeBack))
            ms::ui::note(format(_("Same as a perspective from an eye moved back by t·f/(1 − t) = {1}, plane still at f."), {num(eyeBack)}));

        ms::ui::heading(_("Probe p: M·p, then divide by w"));
        ms::ui::vector("p", glm::vec4(probe_, 1.0f));
        ms::ui::vector("M·p", probeSeed_.posHomogeneous);
        if (probeSeed_.divided) ms::ui::vector("M·p / w", glm::vec4(probeSeed_.posProjected, 1.0f));
        if (t == 0.0f && seedFocal_.ok() && probeSeed_.divided)
            ms::ui::note(format(_("closed form (f·x/z, f·y/z, f) = {1}"), {ms::ui::list({num(f_ * probe_.x / probe_.z), num(f_ * probe_.y / probe_.z), num(f_)})}));
        if (probeSeed_.status != mm::ProjectionCase::Ok) ms::ui::warning(tr(mm::explain(probeSeed_.status)));

        ms::ui::heading(_("What OpenGL uses: posClip = P·V·p, posNdc = posClip / w"));
        const float h = f_ * std::tan(0.5f * fovyRad());
        ms::ui::formula(format(_("cot(fovy/2) = {1} = f / h, film half-height h = f·tan(fovy/2) = {2}"), {num(mm::focalFromFovy(fovyRad())), num(h)}));
        const mm::FlaggedMatrix& gl = t == 1.0f ? glOrtho_ : glPerspective_;
        if (!gl.ok()) {
            ms::ui::warning(tr(mm::explain(gl.status)));
        } else {
            ms::ui::matrix(t == 1.0f ? "glOrtho" : "gluPerspective", gl.matrix, 0, 2);
            const float top = near_ * std::tan(0.5f * fovyRad());
            if (t < 1.0f)
                ms::ui::note(format(_("= glFrustum(−r, r, −t, t, near, far) with t = near·tan(fovy/2) = {1}, r = t·aspect = {2}"),
                                    {num(top, 3), num(top * imageAspect_, 3)}));
            ms::ui::note(_("V = half-turn about j: (x, y, z) → (−x, y, −z), GL looks along −z"));
            ms::ui::vector("posClip = P·V·p", probeGl_.posHomogeneous);
            if (probeGl_.divided) ms::ui::vector("posNdc", probeGl_.posProjected);
            if (t == 0.0f && probeGl_.divided && probeSeed_.divided && seedFocal_.status == mm::ProjectionCase::Ok)
                ms::ui::note(format(_("= the seed's image in the window: (−x′/(h·aspect), y′/h) = {1}"),
                                    {ms::ui::list({num(-probeSeed_.posProjected.x / (h * imageAspect_)), num(probeSeed_.posProjected.y / h)})}));
            const mm::Depth d = t == 1.0f ? mm::depthOrtho(probe_.z, near_, far_) : mm::depthPerspective(probe_.z, near_, far_);
            if (d.valid)
                ms::ui::formula(std::string(t == 1.0f ? "z_ndc = (2·z − (far+near)) / (far−near) = "
                                                      : "z_ndc = (far+near)/(far−near) − 2·far·near/((far−near)·z) = ") +
                                num(d.ndc, 3) + format(_(", depth = (z_ndc + 1)/2 = {1}"), {num(d.window, 3)}));
            if (probeGl_.status != mm::ProjectionCase::Ok) ms::ui::warning(tr(mm::explain(probeGl_.status)));
            if (t > 0.0f && t < 1.0f) ms::ui::note(_("The image view renders (1 − t)·P/f + t·O, times V."));
        }

        // In a window; offscreen, --probe prints it and --report writes it.
        if (const ms::ProbeReadout* r = probeReadout(); r && windowed()) {
            ms::ui::heading(_("Pixel probe: the image view, back through the projection"));
            ms::drawReadout(r->text);
            ms::ui::note(_("Click a pixel of the image view: its depth, taken back through P, gives the point seen there."));
        }

        ms::ui::heading(_("Vanishing point of the rails: the image of (d, 0)"));
        const glm::vec3 d = railsDir();
        ms::ui::vector("d", glm::vec4(d, 0.0f));
        if (vanishing_.status == mm::ProjectionCase::Ok) ms::ui::vector("M·(d, 0) / w", glm::vec4(vanishing_.posProjected, 1.0f));
        else ms::ui::warning(tr(mm::explain(vanishing_.status)));
    }

    // --report: the record updateMath() fills and the panel draws (keys in docs/03_projections.md).
    void report(ms::json::Value& v) override {
        updateMath();
        const float t = blendT();
        ms::json::Value& seed = v["seed"];
        seed["t"] = t;
        seed["M"] = seedM_;
        seed["status"] = mm::caseKey(seedFocal_.status);
        float eyeBack = 0.0f;
        if (t > 0.0f && mm::seedBlendEyeBack(f_, t, &eyeBack)) seed["eye_back"] = eyeBack;
        v["probe"] = projectedJson(probeSeed_);
        v["probe"]["p"] = probe_;
        ms::json::Value& gl = v["opengl"];
        const mm::FlaggedMatrix& glm = t == 1.0f ? glOrtho_ : glPerspective_;
        gl["matrix_name"] = t == 1.0f ? "glOrtho" : "gluPerspective";
        gl["status"] = mm::caseKey(glm.status);
        gl["P"] = glm.matrix;
        gl["image_aspect"] = imageAspect_;
        gl["focal_from_fovy"] = mm::focalFromFovy(fovyRad());
        gl["probe"] = projectedJson(probeGl_);
        const mm::Depth d = t == 1.0f ? mm::depthOrtho(probe_.z, near_, far_) : mm::depthPerspective(probe_.z, near_, far_);
        if (d.valid) {
            gl["probe"]["z_ndc"] = d.ndc;
            gl["probe"]["depth"] = d.window;
        }
        ms::json::Value& vanish = v["vanishing"];
        vanish["d"] = railsDir();
        vanish["status"] = mm::caseKey(vanishing_.status);
        if (vanishing_.status == mm::ProjectionCase::Ok) vanish["point"] = vanishing_.posProjected;
        v["image_view"]["status"] = mm::caseKey(image_.status);
        v["image_view"]["matrix"] = image_.matrix;
        v["meshes"] = meshes_;
        if (const ms::ProbeReadout* r = probeReadout()) v["pixel_probe"] = r->values;
    }

private:
    // A pixel of the image view: its posNdc (x, y from the pixel, z from the depth buffer) and
    // the point of the eye's frame that the image view's matrix sends there.
    struct PixelProbe {
        bool inImage = false, hit = false;
        glm::ivec2 pixel{0};
        glm::vec3 posNdc{0.0f}, pEye{0.0f}, pWorld{0.0f}, color{0.0f};
        float depth = 1.0f;
    };
    PixelProbe measurePixel(const ms::ProbeSample& s) const {
        PixelProbe pr;
        pr.pixel = s.pixel;
        pr.inImage = image_.ok();
        if (!pr.inImage) return pr;
        const glm::vec2 c = s.pane.fractionOf(s.pixel);  // the pixel's centre, 0..1 from the top left
        pr.depth = s.depth;
        pr.color = s.color;
        pr.hit = pr.depth < 1.0f;
        pr.posNdc = {2.0f * c.x - 1.0f, 1.0f - 2.0f * c.y, 2.0f * pr.depth - 1.0f};  // depth = (z_ndc + 1) / 2
        if (!pr.hit) return pr;
        pr.pEye = mm::divideByW(glm::inverse(image_.matrix) * glm::vec4(pr.posNdc, 1.0f)).posProjected;
        pr.pWorld = toWorld(pr.pEye);
        return pr;
    }
    std::string pixelReadout(const PixelProbe& pr) const {
        const std::string head = format(_("pixel ({1}, {2})"), {std::to_string(pr.pixel.x), std::to_string(pr.pixel.y)});
        if (!pr.inImage) return head + _(": the image view shows no image");
        if (!pr.hit) return head + format(_(": posNdc = ({1}, {2}), nothing drawn there (depth 1)"), {num(pr.posNdc.x, 3), num(pr.posNdc.y, 3)});
        return head + "\n" + format(_("posNdc = {1}, depth = (z_ndc + 1)/2 = {2}"), {ms::ui::tuple(pr.posNdc), num(pr.depth, 4)}) + "\n" +
               format(_("p = P^-1·posNdc = {1} in the eye's frame, {2} in the world"), {ms::ui::tuple(pr.pEye), ms::ui::tuple(pr.pWorld)});
    }

    ms::json::Value pixelProbeJson(const PixelProbe& pr) const {
        ms::json::Value pp = ms::json::Value::object();
        pp["pixel"] = pr.pixel;
        pp["in_image"] = pr.inImage;
        pp["hit"] = pr.hit;
        if (pr.inImage) {
            pp["pos_ndc"] = pr.posNdc;
            pp["depth"] = pr.depth;
            pp["color"] = pr.color;
        }
        if (pr.hit) {
            pp["p_eye"] = pr.pEye;
            pp["p_world"] = pr.pWorld;
        }
        return pp;
    }

    float blendT() const { return orthographic_ ? 1.0f : blend_; }
    // The one place where the parameters' degrees become radians.
    float fovyRad() const { return glm::radians(fovyDeg_); }
    float tiltRad() const { return glm::radians(tiltDeg_); }
    float railsYawRad() const { return glm::radians(railsYawDeg_); }
    // The eye's frame (O, i, j, k), in which the seed writes M, is the world turned by α about i.
    glm::mat4 worldFromEye() const { return mm::rotationI(tiltRad()); }
    glm::mat4 eyeFromWorld() const { return glm::transpose(worldFromEye()); }  // a rotation: inverse = transpose
    glm::vec3 toWorld(const glm::vec3& pEye) const { return glm::vec3(worldFromEye() * glm::vec4(pEye, 1.0f)); }
    glm::vec3 toEye(const glm::vec3& pWorld) const { return glm::vec3(eyeFromWorld() * glm::vec4(pWorld, 1.0f)); }
    // The rails' direction d: k turned by β about j (world), then written in the eye's frame.
    glm::vec3 railsDirWorld() const { return glm::vec3(mm::rotationJ(railsYawRad()) * glm::vec4(0, 0, 1, 0)); }
    glm::vec3 railsDir() const { return glm::vec3(eyeFromWorld() * glm::vec4(railsDirWorld(), 0.0f)); }
    glm::mat4 railsModel() const {
        const glm::vec3 start(0.0f, kGroundY, 0.5f);
        return glm::translate(glm::mat4(1.0f), start) * mm::rotationJ(railsYawRad()) *
               glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -0.5f));
    }

    // Everything the views and the panel show, computed once per frame from the parameters.
    void updateMath() {
        const float imageAspect = frame().pane(2, 1, 1).aspect;
        const float t = blendT();
        seedFocal_ = mm::seedPerspective(f_);
        seedM_ = mm::blendProjection(seedFocal_.matrix, mm::seedOrthographic(f_).matrix, t);
        probeSeed_ = mm::projectPoint(seedM_, probe_);
        vanishing_ = mm::vanishingPoint(seedM_, railsDir());
        image_ = mm::imageViewMatrix({f_, fovyRad(), imageAspect, near_, far_, orthoWidth_, t});
        probeImage_ = mm::projectPoint(image_.matrix, probe_);
        // What OpenGL itself computes for p (without the 1/f the image view uses for the blend).
        glPerspective_ = mm::perspectiveGl(fovyRad(), imageAspect, near_, far_);
        const float halfW = 0.5f * orthoWidth_, halfH = halfW / imageAspect;
        glOrtho_ = mm::orthoGl(-halfW, halfW, -halfH, halfH, near_, far_);
        const mm::FlaggedMatrix& gl = t == 1.0f ? glOrtho_ : glPerspective_;
        probeGl_ = mm::projectPoint(gl.matrix * mm::seedToGlEye(), probe_);
        imageAspect_ = imageAspect;
    }

    void drawScene(const glm::mat4& viewProj, bool depth) {
        ms::gl::Program& program = depth ? *depth_ : *scene_;
        program.use();
        program.set("viewProj", viewProj);
        program.set("model", glm::mat4(1.0f));
        glEnable(GL_CULL_FACE);  // closed boxes, wound counter-clockwise: back faces never show (llvmpipe fill)
        corridor_.draw();
        grid_.draw();
        program.set("model", railsModel());
        rails_.draw();
        glDisable(GL_CULL_FACE);
    }

    // The outside view's geometry of the projection: computed in the eye's frame, drawn in the world.
    void drawConstruction() {
        auto& g = gizmos();
        const float t = blendT();
        float eyeBack = 0.0f;
        const bool eyeFinite = mm::seedBlendEyeBack(f_, t, &eyeBack);
        const glm::vec3 eye = toWorld({0.0f, 0.0f, -eyeBack});
        const char* names[3] = {"i", "j", "k"};
        const glm::vec3 axisColor[3] = {{0.95f, 0.3f, 0.3f}, {0.35f, 0.9f, 0.35f}, {0.35f, 0.55f, 1.0f}};
        for (int a = 0; a < 3; ++a) {
            glm::vec3 e(0.0f);
            e[a] = 0.7f;
            g.arrow(toWorld(glm::vec3(0.0f)), toWorld(e), axisColor[a], 0.015f);
            g.label(toWorld(e * 1.2f), names[a], axisColor[a]);
        }
        if (eyeFinite) {
            g.point(eye, glm::vec3(1.0f), 0.06f);
            g.label(toWorld({0.0f, -0.3f, -eyeBack}), _("eye"), glm::vec3(1.0f));
        }
        // The image plane z = f, its picture window the size the image view shows.
        const float perspHalfH = std::fabs(f_) * std::tan(0.5f * fovyRad());
        const float halfH = mm::blendHalfExtent(perspHalfH, 0.5f * orthoWidth_ / imageAspect_, t);
        const float halfW = mm::blendHalfExtent(perspHalfH * imageAspect_, 0.5f * orthoWidth_, t);
        if (halfH > 0.0f) {
            const glm::mat4 plane = worldFromEye() * glm::translate(glm::mat4(1.0f), {0, 0, f_}) *
                                    glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), {1, 0, 0}) * glm::scale(glm::mat4(1.0f), {halfW, 1.0f, halfH});
            g.quad(plane, glm::vec4(0.55f, 0.75f, 1.0f, 0.22f));
            const glm::vec3 c[4] = {{-halfW, -halfH, f_}, {halfW, -halfH, f_}, {halfW, halfH, f_}, {-halfW, halfH, f_}};
            for (int i = 0; i < 4; ++i) g.line(toWorld(c[i]), toWorld(c[(i + 1) % 4]), glm::vec3(0.6f, 0.8f, 1.0f));
            g.label(toWorld(c[2] + glm::vec3(0.0f, 0.2f, 0.0f)), _("plane z = f"), glm::vec3(0.7f, 0.85f, 1.0f));
        }
        // OpenGL's frustum: the NDC cube's corners taken back to the world through (M·eyeFromWorld)⁻¹.
        if (image_.ok()) {
            const glm::mat4 inv = glm::inverse(image_.matrix * eyeFromWorld());
            glm::vec3 corner[8];
            for (int i = 0; i < 8; ++i)
                corner[i] = mm::divideByW(inv * glm::vec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1)).posProjected;
            const int edges[12][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7}, {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
            for (const auto& e : edges) g.line(corner[e[0]], corner[e[1]], kFrustumColor * (e[1] < 4 ? 1.0f : 0.6f));
            if (near_ > 0.4f) g.label(corner[3], "near", kFrustumColor);
        }
        // Rays to the eye: the probe, and the top front corners of the first two boxes.
        const glm::vec3 points[5] = {probe_, toEye({-1.55f, 0.6f, 2.65f}), toEye({-2.25f, 0.6f, 2.65f}),
                                     toEye({1.55f, 0.6f, 2.65f}), toEye({2.25f, 0.6f, 2.65f})};
        for (int i = 0; i < (showRays_ ? 5 : 1); ++i) {
            const mm::Projected q = mm::projectPoint(seedM_, points[i]);
            const glm::vec3 color = (i == 0 ? kProbeColor : kRayColor) * 0.85f;
            const glm::vec3 from = toWorld(points[i]);
            if (q.divided) {
                const glm::vec3 image = toWorld(q.posProjected);
                if (eyeFinite) {
                    g.dashedLine(from, eye, color);
                    g.dashedLine(eye, image, color);  // beyond the eye when the point or the plane is behind it
                } else {
                    g.dashedLine(from, image, color);  // orthographic: rays parallel to k
                }
                g.point(image, color, 0.04f);
            } else if (q.status == mm::ProjectionCase::OnEyePlane && eyeFinite) {
                g.dashedLine(from, eye, color);  // parallel to the plane: its image runs off to infinity,
                const glm::vec3 centre(0.0f, 0.0f, f_);  // along (x, y) on the plane: an arrow shows which way
                g.arrow(toWorld(centre), toWorld(centre + 1.2f * q.runOffDir), color);
            }
        }
        g.point(toWorld(probe_), kProbeColor, 0.08f);
        g.label(toWorld(probe_ + glm::vec3(0.0f, 0.3f, 0.0f)), "p", kProbeColor);
        // The vanishing point: where the line through the eye parallel to the rails meets the plane.
        if (vanishing_.status == mm::ProjectionCase::Ok && eyeFinite) {
            const glm::vec3 vanish = toWorld(vanishing_.posProjected);
            g.dashedLine(eye, vanish + 2.0f * railsDirWorld(), kVanishColor);
            g.point(vanish, kVanishColor, 0.05f);
            g.label(vanish + glm::vec3(0.0f, -0.25f, 0.0f), _("vanishing pt"), kVanishColor);
        }
    }

    // Parameters
    float f_ = 1.0f, blend_ = 0.0f, fovyDeg_ = 60.0f, near_ = 0.1f, far_ = 40.0f, orthoWidth_ = 5.0f;
    float tiltDeg_ = 15.0f, railsYawDeg_ = 0.0f;
    bool orthographic_ = false, showDepth_ = false, showRays_ = true;
    glm::vec3 probe_{0.6f, 0.4f, 4.0f};
    // Per frame, from the parameters (updateMath)
    mm::FlaggedMatrix seedFocal_, image_, glPerspective_, glOrtho_;
    glm::mat4 seedM_{1.0f};
    mm::Projected probeSeed_, probeImage_, probeGl_, vanishing_;
    float imageAspect_ = 1.0f;
    // GL objects
    ms::gl::Program* scene_ = nullptr;  // colours
    ms::gl::Program* depth_ = nullptr;  // the depth buffer, for show_depth
    ms::gl::Mesh corridor_, rails_, grid_;
    ms::json::Value meshes_ = ms::json::Value::object();  // their tessellation, for --report
};

MATHSYNTH_DEMO(Projections, "projections", N_("Projections"), "1.3", "03_projections",
               N_("Perspective and orthographic matrices, the division by w, vanishing points, OpenGL's frustum"))
