/*******************************************************************************************
 *  mathsynth — 3.3 Colour interpolation: flat, Gouraud, Phong            course chapter 3.3
 *  (slides "L'interpolation de couleurs", "flat shading", "Gouraud shading", "Phong shading")
 *
 *  flat:     C = (C1 + C2 + C3) / 3                     the mean of the three vertex colours
 *  Gouraud:  C(P) = λ1·C1 + λ2·C2 + λ3·C3               lit at the vertices, colours interpolated
 *  Phong:    n(P) = normalize(λ1·n1 + λ2·n2 + λ3·n3)    normals interpolated, lit per fragment
 *  with Ci = C_af + C_df + C_sf at vertex i (chapter 3.2), P = λ1·A + λ2·B + λ3·C, Σ λi = 1,
 *  and, for perspective-correct interpolation, λi' = (λi / wi) / Σ (λj / wj).
 *  OpenGL's other flats: the provoking vertex's colour (`flat`), lighting with the face normal.
 *
 *  Views: a sphere or torus (one mode, or three side by side under one camera), and a single
 *  tilted triangle with three vertex colours, the λ of the pixel under the cursor and the
 *  perspective-correct / screen-linear toggle (with λ iso-lines). The cost of each mode, from
 *  timer queries and from glFinish, in the panel (window) and after `--bench N` (stdout).
 *  Controls: sliders in the panel; drag to orbit; in the triangle view the probe ring follows
 *  the cursor (offscreen: --probe X,Y prints λ, λ', the C++ colour and the rendered pixel).
 *  Presets: three-modes, coarse-highlight, fine-mesh, opengl-flats, torus-normals, triangle,
 *           triangle-linear, triangle-flat
 ********************************************************************************************/
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "core/errors.hpp"
#include "geometry/gizmos.hpp"
#include "geometry/mesh_data.hpp"
#include "gl/gpu_timer.hpp"
#include "gl/mesh.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/program.hpp"
#include "gl/readback.hpp"
#include "gl/state.hpp"
#include "math/interpolation.hpp"
#include "math/lighting.hpp"
#include "exercise/slots.hpp"
#include "math/transforms.hpp"
#include "ui/language.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using math::ShadingMode;
using ui::num;

namespace {
constexpr int kMaxArrowVertices = 6000;  // vertex-normal arrows only on meshes up to this size
constexpr glm::vec3 kWireColor{0.05f, 0.05f, 0.06f};
constexpr glm::vec3 kLightColor{1.0f, 0.9f, 0.3f};
// The single-triangle view: a large counter-clockwise triangle in the plane z = 0, tilted
// about x by tilt_deg (its top moves away), so that its vertices have different w.
constexpr glm::vec3 kTrianglePos[3] = {{-1.5f, -1.2f, 0.0f}, {1.5f, -1.2f, 0.0f}, {0.0f, 1.5f, 0.0f}};
constexpr glm::vec3 kTriangleColor[3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
const ShadingMode kCourse[3] = {ShadingMode::FlatMean, ShadingMode::Gouraud, ShadingMode::Phong};
const ShadingMode kFlats[3] = {ShadingMode::FlatMean, ShadingMode::FlatProvoking, ShadingMode::FlatFaceNormal};
const char* const kPanelTitle[math::kShadingModeCount] = {N_("flat (mean)"), N_("Gouraud"), N_("Phong"), N_("provoking"), N_("face normal")};
const char* const kModeFiles[math::kShadingModeCount] = {"flat", "gouraud", "phong", "provoking", "face_normal"};


}  // namespace

class Shading final : public Demo {
public:
    Shading() { camera = {.yawDeg = 20.0f, .pitchDeg = 15.0f, .distance = 3.4f}; }

    void declareParams(Params& p) override {
        p.addEnum("scene", &scene_, {N_("sphere"), N_("torus"), N_("triangle")}, 0).help("a mesh, or one large triangle");
        p.addEnum("layout", &layout_, {N_("single"), N_("course"), N_("opengl_flats")}, 1)
            .help("one mode; flat | Gouraud | Phong side by side; or OpenGL's three flats");
        p.addEnum("shading", &shading_, {N_("flat"), N_("gouraud"), N_("phong"), N_("provoking"), N_("face_normal")}, 2)
            .help("the mode of the single layout");
        p.addInt("segments", &segments_, 16, 6, 256).help("tessellation: segments around the sphere or torus");
        p.addBool("wireframe", &wireframe_, false);
        p.addBool("normals", &normals_, false).help("vertex-normal arrows (meshes up to 6000 vertices)");
        p.addBool("aim_highlight", &aimHighlight_, false)
            .help("place the light so the highlight falls at the centroid of the largest triangle on screen");
        p.addBool("light_arrow", &lightArrow_, true).help("draw the aimed light's direction d as an arrow");
        p.addVec3("light_dir", &lightDir_, {-0.5f, -0.6f, -1.0f}, -1.0f, 1.0f).group("Light")
            .help("direction the light travels (directional light)");
        p.addColor("C_d", &material_.diffuse, {0.8f, 0.3f, 0.2f}).group("Material").help("diffuse colour (C_a = 0.2·C_d)");
        p.addColor("C_s", &material_.specular, glm::vec3(0.8f)).group("Material").help("specular colour");
        p.addFloat("alpha", &material_.alpha, 32.0f, 1.0f, 256.0f).group("Material").help("α, the shininess");
        p.addBool("lit", &lit_, true).help("off: the vertex colours themselves, without lighting");
        p.addBool("perspective_correct", &perspectiveCorrect_, true)
            .help("off: interpolate screen-linearly (noperspective), ignoring the w's");
        p.addBool("lambda_lines", &lambdaLines_, false).help("iso-lines λi = 0.1, 0.2, ... of the interpolated λ");
        p.addFloat("tilt_deg", &tiltDeg_, 60.0f, 0.0f, 80.0f).unit("°").help("the triangle's tilt away from the camera");
        p.addFloat("probe_u", &probe_.x, 0.5f, 0.0f, 1.0f).hidden().help("probed pixel, fraction of the view's width");
        p.addFloat("probe_v", &probe_.y, 0.58f, 0.0f, 1.0f).hidden().help("probed pixel, fraction of its height (top 0)");

        const PresetValues triangleView = {{"scene", "triangle"}, {"layout", "single"}, {"lit", "false"}, {"camera_yaw", "0"},
                                           {"camera_pitch", "0"}, {"camera_distance", "5.2"}, {"lambda_lines", "true"}};
        p.addPreset("three-modes", "flat | Gouraud | Phong: one sphere, one light, one camera", {});
        p.addPreset("coarse-highlight", "6 segments, highlight mid-triangle: Gouraud loses it, Phong keeps it",
                    {{"segments", "6"}, {"aim_highlight", "true"}, {"wireframe", "true"}, {"alpha", "48"}});
        p.addPreset("fine-mesh", "64 segments: Gouraud ≈ Phong, flat still faceted", {{"segments", "64"}});
        p.addPreset("opengl-flats", "OpenGL's flats: the course's mean | provoking vertex | face normal",
                    {{"layout", "opengl_flats"}, {"segments", "10"}, {"wireframe", "true"}});
        p.addPreset("torus-normals", "What Gouraud and Phong interpolate: the vertex normals",
                    {{"scene", "torus"}, {"layout", "single"}, {"shading", "gouraud"}, {"segments", "20"},
                     {"normals", "true"}, {"wireframe", "true"}, {"camera_pitch", "35"}});
        p.addPreset("triangle", "One triangle: λ of a pixel, colours interpolated with perspective correction",
                    combine(triangleView, {{"shading", "gouraud"}}));
        p.addPreset("triangle-linear", "noperspective: screen-linear λ on a tilted triangle — the colours slide",
                    combine(triangleView, {{"shading", "gouraud"}, {"perspective_correct", "false"}}));
        p.addPreset("triangle-flat", "flat on one triangle: the mean of the three colours everywhere",
                    combine(triangleView, {{"shading", "flat"}}));
        // What the class should notice at each step (lecture mode L, --list-presets).
        p.caption("three-modes", "The three renderings side by side on one sphere: flat shading, Gouraud shading and Phong shading.");
        p.caption("coarse-highlight", "Gouraud interpolates the vertices' colours, so a highlight in the middle of a triangle is lost; Phong interpolates the normals and keeps it.");
        p.caption("fine-mesh", "On a fine mesh Gouraud comes close to Phong, while flat shading still shows its facets: not smooth.");
        p.caption("opengl-flats", "The course's flat colour is the mean of the 3 vertices; OpenGL's flat takes the provoking vertex, or lights the face normal.");
        p.caption("torus-normals", "What Gouraud and Phong start from: one normal per vertex, interpolated across each triangle.");
        p.caption("triangle", "Inside a triangle each pixel has barycentric weights λ; its colour is λ₁·C₁ + λ₂·C₂ + λ₃·C₃, corrected for perspective.");
        p.caption("triangle-linear", "Interpolated linearly on the screen, the colours slide on a tilted triangle: the perspective correction matters.");
        p.caption("triangle-flat", "Flat shading on one triangle: the mean of the three colours everywhere, simple to implement but not smooth.");
    }

    ~Shading() override {
        if (!initialised_) return;  // a bad command line: no context was made, no GL to release
        if (cornerTex_) glDeleteTextures(1, &cornerTex_);
        if (cornerBuf_) glDeleteBuffers(1, &cornerBuf_);
    }

    void init() override {
        for (int m = 0; m < math::kShadingModeCount; ++m) modeProgram(ShadingMode(m));  // a GLSL error stops here
        overlay_ = &loadProgram("overlay.vert", "overlay.frag");  // wireframe and λ iso-lines
        glGenBuffers(1, &cornerBuf_);
        glGenTextures(1, &cornerTex_);
        initialised_ = true;
    }

    void render(const Frame& f) override {
        ++frameNo_;
        rebuildMeshIfNeeded();
        if (scene_ == 2 && windowed()) followCursor(f);
        for (int i = 0; i < panelCount(); ++i) {
            const ShadingMode mode = layout_ == 0 ? ShadingMode(shading_) : (layout_ == 1 ? kCourse : kFlats)[i];
            drawPanel(mode, paneOf(f, i), f);
        }
        if (scene_ == 2) rendered_ = gl::readColor(probeAt(f).pixel, f.framebuffer);
    }

    void onClick(glm::ivec2 pixel, const Frame& f) override { setProbe(pixel, f); }

    // `--probe X,Y` (triangle view): λ, λ', the C++ colour and the pixel as rendered.
    bool hasProbe() const override { return true; }
    std::string probe(glm::ivec2 pixel, const Frame& f) override {
        if (scene_ != 2)
            throw UsageError(_("--probe reads the triangle view (allowed with --set scene=triangle or --preset triangle)"));
        const glm::ivec4 r = paneOf(f, 0).rect;
        if (!paneOf(f, 0).contains(pixel))
            throw UsageError(i18n::format(_("--probe {1} is outside the scene view (allowed x in [{2}, {3}], y in [{4}, {5}])"),
                                          {std::to_string(pixel.x) + "," + std::to_string(pixel.y), std::to_string(r.x),
                                           std::to_string(r.x + r.z - 1), std::to_string(r.y), std::to_string(r.y + r.w - 1)}));
        setProbe(pixel, f);
        Probe pr = probeAt(f);
        pr.rendered = gl::readColor(pr.pixel, f.framebuffer);
        const std::string expected = pr.inside ? ui::tuple(pr.expected) : _("none (outside the triangle: a λ < 0, no fragment)");
        return i18n::format(_("pixel ({1}, {2})\n  screen λ = {3}\n  perspective-correct λ' = {4}\n  expected C = {5}\n  rendered = {6}"),
                            {std::to_string(pr.pixel.x), std::to_string(pr.pixel.y), ui::tuple(pr.screen.lambda), ui::tuple(pr.corrected.lambda),
                             expected, ui::tuple(pr.rendered)});
    }

    void drawUi() override {
        rebuildMeshIfNeeded();
        if (scene_ == 2) drawTriangleUi();
        else drawMeshUi();
        ui::heading(_("L'interpolation de couleurs"));
        ui::note(_("A graphics card knows colours only at the vertices: inside a triangle it interpolates."));
        ui::formula("P = λ1·A + λ2·B + λ3·C,   λ1 + λ2 + λ3 = 1");
        ui::formula(_("flat:     C = (C1 + C2 + C3) / 3"));
        ui::formula(_("Gouraud:  C(P) = λ1·C1 + λ2·C2 + λ3·C3"));
        ui::formula(_("Phong:    n(P) = normalize(λ1·n1 + λ2·n2 + λ3·n3),  C(P) = C_af + C_df + C_sf at n(P)"));
        ui::formula(_("OpenGL flat: the provoking (last) vertex's C3;  face normal: n = normalize((B − A) × (C − A))"));
        drawTimingUi();
    }

private:
    struct Probe {
        glm::ivec2 pixel{0};
        math::Barycentric screen, corrected;
        glm::vec3 w{1.0f};  // the vertices' clip w, which λ' divides by
        bool inside = false;
        glm::vec3 expected{0.0f}, rendered{0.0f};
    };

    glm::mat4 model() const {
        if (scene_ == 2) return glm::rotate(glm::mat4(1.0f), -glm::radians(tiltDeg_), glm::vec3(1, 0, 0));
        return glm::mat4(1.0f);
    }

    // A triangle under model(): world-space positions and normals, as the shaders light them.
    math::Triangle toWorld(math::Triangle t) const {
        const glm::mat4 m = model();
        const glm::mat3 normalMatrix = math::inverseTranspose(m);
        for (math::ShadedVertex& v : t) {
            v.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
            v.normal = glm::normalize(normalMatrix * v.normal);
        }
        return t;
    }

    int panelCount() const { return layout_ == 0 ? 1 : 3; }

    // Panel i of the scene area, side by side. Three narrow panels keep the camera's fovy
    // across their width (Fit::Narrow), so the object keeps its size when they share the view.
    Pane paneOf(const Frame& f, int i) const { return f.pane(panelCount(), 1, i, panelCount() > 1 ? Fit::Narrow : Fit::Height); }

    // The triangle soup: every triangle owns its three vertices, so that its provoking vertex
    // can carry per-triangle values; `corners` repeats them for the vertex shader to read.
    void rebuildMeshIfNeeded() {
        const glm::ivec2 key(scene_, segments_);
        if (key == builtKey_) return;
        builtKey_ = key;
        geometry::MeshData indexed;
        if (scene_ == 0) indexed = geometry::makeSphere(segments_, std::max(3, segments_ / 2));
        else if (scene_ == 1)  // radius 0.98: the sphere's camera fits it too
            indexed = geometry::makeTorus(0.7f, 0.28f, segments_, std::max(3, segments_ / 2));
        else
            for (int i = 0; i < 3; ++i) {
                indexed.vertices.push_back({kTrianglePos[i], {0, 0, 1}, kTriangleColor[i], {}});
                indexed.indices.push_back(std::uint32_t(i));
            }
        geometry::MeshData soup;
        triangles_.clear();
        for (size_t t = 0; t + 2 < indexed.indices.size(); t += 3) {
            math::Triangle tri;
            for (int k = 0; k < 3; ++k) {
                const geometry::Vertex& v = indexed.vertices[indexed.indices[t + size_t(k)]];
                tri[size_t(k)] = {v.position, v.normal, v.color};
            }
            // Counter-clockwise seen from outside, so that the face normal points outwards.
            const glm::vec3 meanNormal = tri[0].normal + tri[1].normal + tri[2].normal;
            if (glm::dot(math::faceNormal(tri[0].position, tri[1].position, tri[2].position).normal, meanNormal) < 0.0f)
                std::swap(tri[1], tri[2]);
            triangles_.push_back(tri);
            for (const math::ShadedVertex& v : tri) {
                soup.indices.push_back(std::uint32_t(soup.vertices.size()));
                soup.vertices.push_back({v.position, v.normal, v.color, {}});
            }
        }
        mesh_.upload(soup);
        std::vector<glm::vec4> corners;
        for (const geometry::Vertex& v : soup.vertices)
            corners.insert(corners.end(), {glm::vec4(v.position, 1), glm::vec4(v.normal, 0), glm::vec4(v.color, 1)});
        glBindBuffer(GL_TEXTURE_BUFFER, cornerBuf_);
        glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(corners.size() * sizeof(glm::vec4)), corners.data(), GL_STATIC_DRAW);
        glBindTexture(GL_TEXTURE_BUFFER, cornerTex_);
        glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, cornerBuf_);
        glBindBuffer(GL_TEXTURE_BUFFER, 0);
        vertices_ = indexed.vertices;
    }

    // The directional light: as set, or aimed so that r = v at the facing triangle's centroid.
    math::Light light() const {
        math::Light l;
        l.type = math::LightType::Directional;
        l.direction = glm::length(lightDir_) > 1e-4f ? glm::normalize(lightDir_) : glm::vec3(0, 0, -1);
        l.ambient = glm::vec3(1.0f);
        if (aimHighlight_ && scene_ != 2) {
            const math::Triangle& t = triangles_[size_t(facingTriangle())];
            const glm::vec3 centroid = (t[0].position + t[1].position + t[2].position) / 3.0f;
            const math::InterpolatedNormal n =
                math::interpolateNormal(glm::vec3(math::kThird), t[0].normal, t[1].normal, t[2].normal, {0, 0, 1});
            // d such that r = 2 (n • d) n − d equals v: d is v mirrored about n.
            l.direction = -math::reflectDirOf(n.normal, math::viewDirTowards(camera.eye(), centroid));
        }
        return l;
    }

    math::Material material() const {
        math::Material m = material_;
        m.ambient = 0.2f * material_.diffuse;
        return m;
    }

    // The front-facing triangle that covers most of the screen (area in NDC at aspect 1).
    int facingTriangle() const {
        const glm::mat4 viewProj = camera.projection(1.0f) * camera.view();
        int best = 0;
        float bestArea = 0.0f;
        for (size_t i = 0; i < triangles_.size(); ++i) {
            glm::vec2 ndc[3];
            for (int k = 0; k < 3; ++k) {
                const glm::vec4 clip = viewProj * glm::vec4(triangles_[i][size_t(k)].position, 1.0f);
                ndc[k] = clip.w > math::kMinClipW ? glm::vec2(clip) / clip.w : glm::vec2(0.0f);
            }
            const float area = math::signedArea2(ndc[0], ndc[1], ndc[2]);  // > 0: counter-clockwise, front
            if (area > bestArea) {
                bestArea = area;
                best = int(i);
            }
        }
        return best;
    }

    // The C++ lighting model, in the form math::shadePoint takes (same as surface.glsl's shadeAt).
    math::VertexShade courseModel() const {
        const math::Material mat = material();
        const math::Light l = light();
        const glm::vec3 eye = camera.eye();
        const bool lit = lit_;
        return [mat, l, eye, lit](const glm::vec3& pos, const glm::vec3& n, const glm::vec3& color) {
            if (!lit) return color;
            math::Material m = mat;
            m.ambient *= color;
            m.diffuse *= color;
            const math::Light lights[] = {l};
            return math::shade(m, lights, {pos, n, math::viewDirTowards(eye, pos)}).color;
        };
    }

    void setLightingUniforms(gl::Program& p) const {
        const math::Light lights[] = {light()};
        gl::setLightingUniforms(p, material(), lights, math::LightingOptions{});  // the lighting demo's upload
    }

    // One program per mode (shaders/06_shading/<mode>.vert|frag around shading_vert|frag.glsl), in
    // the variant for today's interpolation: the light is one directional light and the model
    // Phong's (gl::lightingDefines), and perspective_correct picks the interpolated values at
    // compile time, so the varyings it does not use are dropped. Same formulas, faster on llvmpipe.
    gl::Program& modeProgram(ShadingMode mode) {
        math::Light directional;
        directional.type = math::LightType::Directional;  // as light() makes it, whatever its direction
        const math::Light lights[] = {directional};
        const std::string defines = gl::lightingDefines(lights, math::LightingOptions{}) + "#define PERSPECTIVE_CORRECT " +
                                    (perspectiveCorrect_ ? "1" : "0") + "\n";
        const std::string file = kModeFiles[int(mode)];
        return loadProgram(file + ".vert", file + ".frag", defines);
    }

    // The uniforms every program on the mesh shares (the shading programs and the overlay).
    void useMeshProgram(gl::Program& p, const glm::mat4& m, const glm::mat4& viewProj) const {
        p.use();
        p.set("model", m);
        p.set("normalMatrix", math::inverseTranspose(m));
        p.set("viewProj", viewProj);
        p.set("eyePos", camera.eye());
        p.set("lit", lit_);
        p.set("perspectiveCorrect", perspectiveCorrect_);
        p.set("corners", 0);
    }

    void drawPanel(ShadingMode mode, const Pane& pane, const Frame& f) {
        const glm::mat4& proj = pane.proj;
        const glm::ivec4& vp = pane.viewport;
        const glm::mat4 m = model();
        glViewport(vp.x, vp.y, vp.z, vp.w);
        // Closed meshes: their back faces are hidden anyway, do not shade them (the soup is
        // counter-clockwise seen from outside). The single triangle stays two-sided.
        if (scene_ != 2) glEnable(GL_CULL_FACE);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_BUFFER, cornerTex_);
        gl::Program& program = modeProgram(mode);
        useMeshProgram(program, m, proj * f.view);
        setLightingUniforms(program);
        const bool timed = frameNo_ % gl::GpuTimer::kEvery == 0;
        if (timed) timers_[int(mode)].begin();
        mesh_.draw();
        if (timed) timers_[int(mode)].end();
        if (wireframe_ || lambdaLines_) {
            // Second pass, same depths: the overlays blended over the shaded mesh.
            useMeshProgram(*overlay_, m, proj * f.view);
            overlay_->set("wireframe", wireframe_);
            overlay_->set("wireColor", kWireColor);
            overlay_->set("lambdaLines", lambdaLines_);
            glDepthFunc(GL_LEQUAL);
            {
                const gl::Blend blend(true, gl::Blend::Mode::Premultiplied, false);
                mesh_.draw();
            }
            glDepthFunc(GL_LESS);
        }
        glDisable(GL_CULL_FACE);
        glBindTexture(GL_TEXTURE_BUFFER, 0);

        if (normals_ && scene_ != 2 && int(vertices_.size()) <= kMaxArrowVertices)
            for (const geometry::Vertex& v : vertices_)
                gizmos().line(v.position, v.position + 0.18f * v.normal, {0.3f, 0.9f, 1.0f});
        if (aimHighlight_ && lightArrow_ && scene_ != 2) {
            const glm::vec3 d = -light().direction;
            gizmos().arrow(1.8f * d, 1.2f * d, kLightColor, 0.015f);
        }
        gizmos().flush(f.view, proj, vp, f.framebuffer);
        const glm::ivec4& r = pane.rect;
        if (panelCount() > 1)
            gizmos().screenLabels().push_back({{r.x + r.z * 0.5f, r.y + 16.0f}, r, _(kPanelTitle[int(mode)]), glm::vec4(1.0f)});
        if (scene_ == 2 && pane.index == 0) markProbe(f);
    }

    // ---- the single-triangle view: λ of the probed pixel (in the first panel) -------------
    void setProbe(glm::ivec2 pixel, const Frame& f) { probe_ = paneOf(f, 0).fractionOf(pixel); }

    Probe probeAt(const Frame& f) const {
        Probe pr;
        const Pane pane = paneOf(f, 0);
        pr.pixel = pane.pixelAt(probe_);
        const glm::vec2 centre = glm::vec2(pr.pixel) + 0.5f;  // pixel centre, top-left origin
        const glm::mat4 mvp = pane.proj * f.view * model();
        glm::vec2 screen[3];
        glm::vec3 w;
        for (int i = 0; i < 3; ++i) {
            const glm::vec4 clip = mvp * glm::vec4(kTrianglePos[i], 1.0f);
            w[i] = clip.w;
            screen[i] = pane.ndcToPixel(glm::vec2(clip) / clip.w);
        }
        pr.screen = math::barycentric(centre, screen[0], screen[1], screen[2]);
        pr.corrected = math::perspectiveCorrect(pr.screen.lambda, w);
        pr.w = w;
        pr.inside = math::inside(pr.screen);
        const math::Triangle t = toWorld(triangles_.front());
        const glm::vec3 lambda = perspectiveCorrect_ ? pr.corrected.lambda : pr.screen.lambda;
        pr.expected = math::shadePoint(ShadingMode(shading_), t, lambda, courseModel());
        pr.rendered = rendered_;
        return pr;
    }

    // In a window the probe follows the cursor over the first panel.
    void followCursor(const Frame& f) {
        const ImGuiIO& io = ImGui::GetIO();
        if (io.WantCaptureMouse || !ImGui::IsMousePosValid()) return;
        const glm::ivec2 pixel(glm::vec2(io.MousePos.x, io.MousePos.y) *
                               glm::vec2(io.DisplayFramebufferScale.x, io.DisplayFramebufferScale.y));
        if (paneOf(f, 0).contains(pixel)) setProbe(pixel, f);
    }

    // A ring around the probed pixel (drawn by ImGui over the scene), leaving the pixel itself clear.
    void markProbe(const Frame& f) const {
        const glm::vec2 scale(ImGui::GetIO().DisplayFramebufferScale.x, ImGui::GetIO().DisplayFramebufferScale.y);
        const glm::vec2 c = (glm::vec2(probeAt(f).pixel) + 0.5f) / scale;
        ImGui::GetBackgroundDrawList()->AddCircle(ImVec2(c.x, c.y), 7.0f, IM_COL32(255, 255, 255, 230), 16, 1.5f);
    }


    void drawTriangleUi() {
        const Probe pr = probeAt(frame());
        ui::heading(_("One triangle: the pixel in the ring"));
        ui::note(windowed() ? _("The ring follows the cursor.") : _("Move it with --set probe_u=U --set probe_v=V (0..1) or --probe X,Y."));
        for (int i = 0; i < 3; ++i) ui::formula("C" + std::to_string(i + 1) + " = " + ui::tuple(kTriangleColor[i]));
        if (!pr.screen.ok()) {
            ui::warning(i18n::tr(math::describe(pr.screen.status)));
            return;
        }
        ui::formula(i18n::format(_("screen λ = {1}"), {ui::tuple(pr.screen.lambda)}) + (pr.inside ? "" : _("   (outside: a λ < 0)")));
        if (pr.corrected.ok()) ui::formula("λi' = (λi / wi) / Σ (λj / wj) = " + ui::tuple(pr.corrected.lambda));
        else ui::warning(i18n::tr(math::describe(pr.corrected.status)));
        const glm::vec3 lambda = perspectiveCorrect_ ? pr.corrected.lambda : pr.screen.lambda;
        if (pr.inside)
            ui::formula(i18n::format(_("{1}: C = {2}"), {i18n::tr(math::shadingModeName(ShadingMode(shading_))), ui::tuple(pr.expected)}) +
                        (perspectiveCorrect_ ? _("   with λ'") : _("   with screen λ (noperspective)")));
        else
            ui::warning(_("Outside the triangle: a λ < 0, so no fragment is drawn here."));
        const glm::vec3 sum = math::interpolate(lambda, kTriangleColor[0], kTriangleColor[1], kTriangleColor[2]);
        ui::formula("Σ λi·Ci = " + ui::tuple(sum) +
                    i18n::format(_(",  mean = {1}"), {ui::tuple(exercise::slots().flatMean(kTriangleColor[0], kTriangleColor[1], kTriangleColor[2]))}));
        if (pr.inside) ui::formula(i18n::format(_("rendered pixel = {1}"), {ui::tuple(pr.rendered)}));
        ui::note(perspectiveCorrect_
                     ? _("Perspective-correct: λ' are the 3D coordinates of the surface point seen there.")
                     : _("Screen-linear: λ measured on screen; on a tilted triangle the far half gets too much room."));
    }

    // The largest triangle on screen, shaded every way at its centroid: what drawMeshUi shows.
    struct MeshReadout {
        int index = 0;
        std::array<glm::vec3, 3> vertexColor{};  // Ci: the lighting at vertex i
        glm::vec3 flat{0.0f}, gouraud{0.0f}, phong{0.0f}, faceNormal{0.0f}, provoking{0.0f};
    };
    MeshReadout meshReadout() const {
        MeshReadout r;
        r.index = facingTriangle();
        const math::Triangle& t = triangles_[size_t(r.index)];
        const math::VertexShade shade = courseModel();
        for (int i = 0; i < 3; ++i) r.vertexColor[size_t(i)] = shade(t[i].position, t[i].normal, t[i].color);
        const glm::vec3 centre(math::kThird);
        r.flat = math::shadePoint(ShadingMode::FlatMean, t, centre, shade);
        r.gouraud = math::shadePoint(ShadingMode::Gouraud, t, centre, shade);
        r.phong = math::shadePoint(ShadingMode::Phong, t, centre, shade);
        r.faceNormal = math::shadePoint(ShadingMode::FlatFaceNormal, t, centre, shade);
        r.provoking = math::provokingVertex(r.vertexColor[0], r.vertexColor[1], r.vertexColor[2]);
        return r;
    }

    void drawMeshUi() {
        if (triangles_.empty()) return;
        const MeshReadout r = meshReadout();
        ui::heading(_("The largest triangle on screen"));
        ui::note(i18n::format(_("Ci: the lighting C_af + C_df + C_sf at vertex i; {1} triangles."), {std::to_string(triangles_.size())}));
        for (int i = 0; i < 3; ++i) ui::formula("C" + std::to_string(i + 1) + " = " + ui::tuple(r.vertexColor[size_t(i)]));
        ui::formula(i18n::format(_("flat: (C1 + C2 + C3) / 3 = {1}"), {ui::tuple(r.flat)}));
        ui::formula(i18n::format(_("Gouraud at the centroid, λ = (1/3, 1/3, 1/3): {1}"), {ui::tuple(r.gouraud)}));
        ui::formula(i18n::format(_("Phong at the centroid: {1}"), {ui::tuple(r.phong)}));
        ui::formula(i18n::format(_("face normal at the centroid: {1}"), {ui::tuple(r.faceNormal)}));
        ui::formula(i18n::format(_("provoking vertex (the 3rd): {1}"), {ui::tuple(r.provoking)}));
        if (aimHighlight_)
            ui::note(_("The light is aimed so that v • r = 1 at this centroid: Phong lights the peak, Gouraud sees "
                       "only the vertices."));
        if (normals_ && int(vertices_.size()) > kMaxArrowVertices)
            ui::warning(_("Too many vertices for normal arrows: lower segments."));
    }

    // --report: the meshes' tessellation, the light, and the panel's records: the largest
    // triangle's colours (mesh scenes) or the probed pixel's λ (the triangle); keys in docs/06_shading.md.
    void report(json::Value& v) override {
        rebuildMeshIfNeeded();
        json::Value& mesh = v["mesh"];
        mesh["scene"] = std::vector<const char*>{"sphere", "torus", "triangle"}[size_t(scene_)];
        mesh["segments"] = scene_ == 2 ? json::Value() : json::Value(segments_);
        mesh["vertices"] = vertices_.size();
        mesh["triangles"] = triangles_.size();
        mesh["soup_vertices"] = 3 * triangles_.size();
        json::Value& modes = v["panels"];
        modes = json::Value::array();
        for (int i = 0; i < panelCount(); ++i) {
            const ShadingMode mode = layout_ == 0 ? ShadingMode(shading_) : (layout_ == 1 ? kCourse : kFlats)[i];
            modes.push(kModeFiles[int(mode)]);
        }
        const math::Light l = light();
        v["light"]["direction"] = l.direction;
        v["material"]["C_a"] = material().ambient;
        v["material"]["C_d"] = material_.diffuse;
        v["material"]["C_s"] = material_.specular;
        v["material"]["alpha"] = material_.alpha;
        if (scene_ == 2) {
            const Probe pr = probeAt(frame());
            json::Value& p = v["probe"];
            p["pixel"] = pr.pixel;
            p["screen_lambda"] = pr.screen.lambda;
            p["corrected_lambda"] = pr.corrected.lambda;
            p["w"] = pr.w;
            p["perspective_correct"] = perspectiveCorrect_;
            p["inside"] = pr.inside;
            if (pr.inside) p["expected"] = pr.expected;
            p["rendered"] = pr.rendered;
        } else if (!triangles_.empty()) {
            const MeshReadout r = meshReadout();
            json::Value& t = v["largest_triangle"];
            t["index"] = r.index;
            json::Value& c = t["vertex_colors"];
            c = json::Value::array();
            for (const glm::vec3& ci : r.vertexColor) c.push(ci);
            t["flat"] = r.flat;
            t["gouraud"] = r.gouraud;
            t["phong"] = r.phong;
            t["face_normal"] = r.faceNormal;
            t["provoking"] = r.provoking;
        }
    }

    void drawTimingUi() {
        ui::heading(_("Cost: « gourmand en puissance de calcul »"));
        if (!windowed()) {
            ui::note(_("GPU time per mode (timer queries) is shown in a window; offscreen, --bench prints it."));
            return;
        }
        ui::note(_("Median of the last 16 timed frames (one in 32): timer query | draw between two glFinish."));
        for (int m = 0; m < math::kShadingModeCount; ++m)
            if (!timers_[m].empty())
                ui::formula(i18n::format(_("{1}: {2} ms | {3} ms"), {i18n::tr(math::shadingModeName(ShadingMode(m))),
                                                                    num(float(timers_[m].queryMedianMs()), 2),
                                                                    num(float(timers_[m].finishMedianMs()), 2)}));
        ui::note(_("llvmpipe's timer queries do not isolate one draw; the glFinish time does."));
    }

    // --bench: each mode's draw, median over every timed frame (one in GpuTimer::kEvery).
    std::vector<BenchRow> benchRows() const override {
        std::vector<BenchRow> rows;
        if (maxSamples() < 5) return rows;  // too few timed frames for a median
        for (int m = 0; m < math::kShadingModeCount; ++m) {
            if (timers_[m].empty()) continue;
            const std::string mode = math::shadingModeName(ShadingMode(m));
            rows.push_back({mode + ": timer query", timers_[m].queryMedianMs(maxSamples()), "ms"});
            rows.push_back({mode + ": glFinish", timers_[m].finishMedianMs(maxSamples()), "ms"});
        }
        return rows;
    }

    size_t maxSamples() const {
        size_t n = 0;
        for (const gl::GpuTimer& t : timers_) n = std::max(n, t.samples());
        return n;
    }

    int scene_ = 0, layout_ = 1, shading_ = 2, segments_ = 16;
    bool wireframe_ = false, normals_ = false, lambdaLines_ = false, lightArrow_ = true, aimHighlight_ = false;
    bool lit_ = true, perspectiveCorrect_ = true;
    bool initialised_ = false;
    glm::vec3 lightDir_{-0.5f, -0.6f, -1.0f};
    math::Material material_;
    float tiltDeg_ = 60.0f;
    glm::vec2 probe_{0.5f, 0.58f};
    glm::vec3 rendered_{0.0f};
    gl::Program* overlay_ = nullptr;
    gl::Mesh mesh_;
    GLuint cornerBuf_ = 0, cornerTex_ = 0;
    glm::ivec2 builtKey_{-1, -1};
    std::vector<math::Triangle> triangles_;
    std::vector<geometry::Vertex> vertices_;
    gl::GpuTimer timers_[math::kShadingModeCount];
    long frameNo_ = -1;  // frames rendered: 0 is timed, then one in kTimedEvery
};

MATHSYNTH_DEMO(Shading, "shading", N_("Colour interpolation: flat, Gouraud, Phong"), "3.3", "06_shading",
               N_("Flat, Gouraud and Phong shading; barycentric λ and perspective-correct interpolation"))
