/*******************************************************************************************
 *  mathsynth — 3.3 Colour interpolation: flat, Gouraud, Phong            course chapter 3.3
 *  (slides "L'interpolation de couleurs", "flat shading", "Gouraud shading", "Phong shading")
 *
 *  flat:     C = (C1 + C2 + C3) / 3
 *  Gouraud:  C(P) = λ1·C1 + λ2·C2 + λ3·C3
 *  Phong:    n(P) = normalize(λ1·n1 + λ2·n2 + λ3·n3),   C(P) = C_af + C_df + C_sf
 *  Ci = C_af + C_df + C_sf,   P = λ1·A + λ2·B + λ3·C,   Σ λi = 1
 *  λi' = (λi / wi) / Σ (λj / wj)
 *
 *  flat: « la couleur moyenne des 3 sommets »; Gouraud: lit at the vertices, colours
 *  interpolated (« sur les cartes graphiques depuis 1999 »); Phong: « interpolation des couleurs
 *  et des normales », lit per fragment (« sur les cartes graphiques depuis 2003 »); Ci at vertex
 *  i (chapter 3.2); λi' for perspective-correct interpolation. OpenGL's other flats: the
 *  provoking vertex's colour (`flat`), lighting with the face normal.
 *
 *  Views: a sphere or torus (one mode, or three side by side under one camera), and a single
 *  tilted triangle with three vertex colours, λ iso-lines, the perspective-correct toggle and,
 *  at the pixel under the cursor, λ1·P1 + λ2·P2 + λ3·P3 (yellow) and λ'·(A, B, C) (magenta).
 *  One directional light: light_dir is where it travels, the slide's d = −light_dir / ‖light_dir‖.
 *  The cost of each mode, from timer queries and glFinish: the panel (window), `--bench N`; and
 *  its work counted (count_work, the `cost` preset): vertices, fragments (GL_SAMPLES_PASSED).
 *  Controls: sliders in the panel; drag to orbit; in the triangle view the probe ring follows
 *  the cursor (offscreen: --probe X,Y prints λ, λ', the C++ colour and the rendered pixel).
 *  Presets: three-modes, coarse-highlight, fine-mesh, cost, opengl-flats, torus-normals, triangle,
 *           triangle-linear, triangle-flat
 *  Files: this one (parameters, the derived state, the passes), presets.ini (the presets) and readouts.cpp (each
 *  value the panel shows, computed once for the panel record, --probe, --report and --bench).
 ********************************************************************************************/
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "core/language.hpp"
#include "geometry/soup.hpp"
#include "buffer_texture.hpp"
#include "gl/gizmos.hpp"
#include "gpu_timer.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "math/course.hpp"
#include "gl/state.hpp"
#include "math/transforms.hpp"
#include "readouts.hpp"
#include "ui/widgets.hpp"

using namespace ms;
using math::ShadingMode;

namespace {
constexpr size_t kMaxArrowVertices = 6000;  // vertex-normal arrows only on meshes up to this size
constexpr glm::vec3 kWireColor{0.05f, 0.05f, 0.06f};
constexpr glm::vec3 kLightColor{1.0f, 0.9f, 0.3f};
constexpr glm::vec4 kRingColor{1.0f, 1.0f, 1.0f, 230.0f / 255.0f};  // the probe's ring
constexpr int kCornersUnit = 0;  // the texture unit of the samplerBuffer `corners`
constexpr int kFlatUnit = 1;     // ... and of `flatColors` (flat_mean's, computed in C++)
const ShadingMode kCourse[3] = {ShadingMode::FlatMean, ShadingMode::Gouraud, ShadingMode::Phong};
const ShadingMode kFlats[3] = {ShadingMode::FlatMean, ShadingMode::FlatProvoking, ShadingMode::FlatFaceNormal};
const char* const kPanelTitle[math::kShadingModeCount] = {N_("flat (mean)"), N_("Gouraud"), N_("Phong"),
                                                          N_("provoking"), N_("face normal")};
}  // namespace

class Shading final : public Demo {
public:
    Shading() { camera = {.yawDeg = 20.0f, .pitchDeg = 15.0f, .distance = 3.4f}; }

    void declareParams(Params& p) override {
        p.addEnum("scene", &scene_, {N_("sphere"), N_("torus"), N_("triangle")}, 0)
            .help("a mesh, or one large triangle");
        p.addEnum("layout", &layout_, {N_("single"), N_("course"), N_("opengl_flats")}, 1)
            .help("one mode; flat | Gouraud | Phong side by side; or OpenGL's three flats");
        p.addEnum("shading", &shading_, {N_("flat"), N_("gouraud"), N_("phong"), N_("provoking"), N_("face_normal")}, 2)
            .help("the mode of the single layout");
        p.addInt("segments", &segments_, 16, 6, 256).help("tessellation: segments around the sphere or torus");
        p.addBool("wireframe", &wireframe_, false);
        p.addBool("normals", &normals_, false).help("vertex-normal arrows (meshes up to 6000 vertices)");
        p.addBool("aim_highlight", &aimHighlight_, false)
            .help("place the light so the highlight falls at the centroid of the largest triangle on screen");
        p.addBool("light_arrow", &lightArrow_, true)
            .help("draw the aimed light as an arrow on the side of d, pointing where it travels (−d)");
        p.addVec3("light_dir", &lightDir_, {-0.5f, -0.6f, -1.0f}, -1.0f, 1.0f)
            .group(N_("Light"))
            .label("direction of the light (where it travels)")
            .help(
                "« direction de la lumière » of the directional light, where it travels; d, towards the source, = "
                "−light_dir / ‖light_dir‖");
        // The slide's C_a is a colour of its own (0.2·C_d by default, as this demo had it tied).
        p.addColor("C_a", &material_.ambient, 0.2f * glm::vec3(0.8f, 0.3f, 0.2f))
            .group(N_("Material"))
            .help("the object's ambient colour (« la couleur ambiante »)");
        p.addColor("C_d", &material_.diffuse, {0.8f, 0.3f, 0.2f})
            .group(N_("Material"))
            .help("the object's diffuse colour (« la couleur de diffusion »)");
        p.addColor("C_s", &material_.specular, glm::vec3(0.8f))
            .group(N_("Material"))
            .help("the object's specular colour (« la couleur spéculaire »)");
        p.addFloat("alpha", &material_.shininess, 32.0f, 1.0f, 256.0f)
            .group(N_("Material"))
            .help("α, the object's shininess (« brillance de l'objet »)");
        p.addBool("count_work", &countWork_, false)
            .help("count each mode's work: vertices and fragments that compute the model");
        p.addBool("lit", &lit_, true).help("off: the vertex colours themselves, without lighting");
        p.addBool("perspective_correct", &perspectiveCorrect_, true)
            .help("off: interpolate screen-linearly (noperspective), ignoring the w's");
        p.addBool("lambda_lines", &lambdaLines_, false).help("iso-lines λi = 0.1, 0.2, ... of the interpolated λ");
        p.addFloat("tilt_deg", &tiltDeg_, 60.0f, 0.0f, 80.0f)
            .unit("°")
            .help("the triangle's tilt away from the camera");
        useProbe(
            {.at = {0.5f, 0.58f}, .sliders = false, .followCursor = true});  // probe_x, probe_y: the triangle's pixel
    }

    void init() override {
        for (int m = 0; m < math::kShadingModeCount; ++m) modeProgram(ShadingMode(m));  // a GLSL error stops here
        overlay_ = &loadProgram("overlay.vert", "overlay.frag");  // wireframe and λ iso-lines
    }

    // Everything render, the panel, --report and the probe read, derived once per change of the
    // parameters or the camera (the aimed light and the largest triangle follow the camera).
    void paramsChanged() override {
        rebuildMeshIfNeeded();
        State& d = d_;
        d.model = model();
        // Aspect 1: the largest is the same at any aspect (it scales every area on screen alike).
        const glm::mat4 viewProj = camera.projection(1.0f) * camera.view();
        d.facing = scene_ == 2 ? 0 : geometry::largestFacingTriangle(soup_.triangles, viewProj);
        const math::Triangle& facing = soup_.triangles[size_t(d.facing)];
        d.light = light(facing);
        d.d = math::lightDirAt(d.light, glm::vec3(0.0f));
        d.shade = shading::courseModel(material_, d.light, camera.eye(), lit_);
        d.world = geometry::transformed(soup_.triangles.front(), d.model);
        d.largest.reset();  // the triangle scene has the probe's readout instead
        if (scene_ != 2) d.largest = shading::readMesh(facing, d.facing, soup_.triangles.size(), d.shade);
        // ./run exercise flat_mean: each triangle's colour from the course table's flatMean (C++).
        d.flatFromCpu = math::course().flatMean.plugged();
        if (d.flatFromCpu) flatColors_.upload(shading::flatTexels(soup_.triangles, d.shade));
    }

    void render(const Frame& f) override {
        ++frameNo_;
        work_ = {soup_.mesh.vertices.size(), soup_.triangles.size(), {-1, -1, -1, -1, -1}};
        for (int i = 0; i < panelCount(); ++i) drawPanel(panelMode(i), paneOf(f, i), f);
    }

    // The framework's probe (the cursor in a window, --probe X,Y, probe_x/probe_y), on the
    // triangle only: λ, λ', the C++ colour and the pixel as rendered, from one record.
    Pane probePane(const Frame& f) const override { return paneOf(f, 0); }
    std::string probeUnavailable() const override {
        return scene_ == 2
                   ? ""
                   : _("--probe reads the triangle view (allowed with --set scene=triangle or --preset triangle)");
    }
    ProbeReadout measureProbe(const ProbeSample& s, const Frame& f) override {
        pixel_ = shading::readPixel(s, s.pane.proj * f.view * d_.model, d_.world, ShadingMode(shading_),
                                    perspectiveCorrect_, d_.shade);
        if (s.shown)  // a ring round the probed pixel's centre, over the scene (gl/overlay.hpp)
            gizmos().overlay().circle(glm::vec2(s.pixel) + 0.5f, 7.0f, kRingColor, 1.5f, 16);
        shading::drawConstruction(pixel_, s.pane, f.framebuffer, gizmos());  // λ·P and λ'·(A, B, C) in the scene
        return {shading::probeText(pixel_), shading::toJson(pixel_)};
    }

    // The panel and --report (keys in docs/06_shading.md): the meshes' tessellation, the light,
    // the slide's lines, then the records: the cost (count_work), the probed pixel's λ (the
    // triangle) or the largest triangle's colours (mesh scenes). The values first, in the
    // report's order; the items after, in the panel's.
    void describe(panel::Record& r) const override {
        const std::vector<shading::PanelLine> lines = shading::interpolationLines(d_.d, material_);
        r.value("mesh.scene", std::vector<const char*>{"sphere", "torus", "triangle"}[size_t(scene_)]);
        r.value("mesh.segments", scene_ == 2 ? json::Value() : json::Value(segments_));
        r.value("mesh.vertices", vertices_.size());
        r.value("mesh.triangles", soup_.triangles.size());
        r.value("mesh.soup_vertices", soup_.mesh.vertices.size());
        json::Value modes = json::Value::array();
        for (int i = 0; i < panelCount(); ++i) modes.push(shading::kModeKeys[int(panelMode(i))]);
        r.value("panels", std::move(modes));
        r.value("light.direction", d_.light.direction);  // where it travels (the old key)
        r.value("light.d", d_.d);                        // the slide's d, towards the source
        r.value("panel_lines", shading::linesJson(lines));
        if (countWork_) r.value("cost", shading::toJson(work_));
        r.value("material.C_a", material_.ambient);
        r.value("material.C_d", material_.diffuse);
        r.value("material.C_s", material_.specular);
        r.value("material.alpha", material_.shininess);

        if (countWork_)
            shading::describeCost(timers_, &work_, windowed(), r);  // the `cost` preset: its counts first, in view
        if (scene_ == 2)
            shading::describePixel(pixel_, windowed(), r);
        else
            shading::describeMesh(*d_.largest, aimHighlight_, normals_ && vertices_.size() > kMaxArrowVertices, r);
        shading::describeInterpolation(lines, r);
        if (!countWork_) shading::describeCost(timers_, nullptr, windowed(), r);
        if (const ProbeReadout* probe = probeReadout()) r.value("probe", probe->values);
    }

    // --bench: each mode's draw, median over every timed frame (one in GpuTimer::kEvery).
    std::vector<BenchRow> benchRows() const override { return shading::benchRows(timers_); }

private:
    // The tilted triangle (its top moves away) or the mesh, unmoved.
    glm::mat4 model() const {
        return scene_ == 2 ? glm::rotate(glm::mat4(1.0f), -glm::radians(tiltDeg_), glm::vec3(1, 0, 0))
                           : glm::mat4(1.0f);
    }

    int panelCount() const { return layout_ == 0 ? 1 : 3; }
    ShadingMode panelMode(int i) const {
        return layout_ == 0 ? ShadingMode(shading_) : (layout_ == 1 ? kCourse : kFlats)[i];
    }

    // Panel i of the scene area, side by side. Three narrow panels keep the camera's fovy
    // across their width (Fit::Narrow), so the object keeps its size when they share the view.
    Pane paneOf(const Frame& f, int i) const {
        return f.pane(panelCount(), 1, i, panelCount() > 1 ? Fit::Narrow : Fit::Height);
    }

    // The triangle soup (geometry/soup.hpp), so that each triangle's provoking vertex can carry
    // per-triangle values; `corners` repeats its vertices for the vertex shader to read.
    void rebuildMeshIfNeeded() {
        const glm::ivec2 key(scene_, segments_);
        if (key == builtKey_) return;
        builtKey_ = key;
        geometry::MeshData indexed;
        if (scene_ == 0) indexed = geometry::makeSphere(segments_, std::max(3, segments_ / 2));
        else if (scene_ == 1)  // radius 0.98: the sphere's camera fits it too
            indexed = geometry::makeTorus(0.7f, 0.28f, segments_, std::max(3, segments_ / 2));
        else indexed = shading::singleTriangle();
        soup_ = geometry::makeSoup(indexed);
        mesh_.upload(soup_.mesh);
        corners_.upload(geometry::cornerTexels(soup_.mesh));
        vertices_ = indexed.vertices;
    }

    // The one light: directional, Light's I_a = I_d = I_s = 1 (constants of the programs, not
    // parameters: modeProgram), its direction as set ...
    static math::Light fixedLight() { math::Light l; l.type = math::LightType::Directional; return l; }
    // ... or aimed so that r = v at the centroid of t, the largest triangle on screen.
    math::Light light(const math::Triangle& t) const {
        math::Light l = fixedLight();
        l.direction = glm::length(lightDir_) > 1e-4f ? glm::normalize(lightDir_) : glm::vec3(0, 0, -1);
        if (aimHighlight_ && scene_ != 2) {
            const glm::vec3 centroid = (t[0].position + t[1].position + t[2].position) / 3.0f;
            const math::InterpolatedNormal n = math::interpolateNormalInCourse(glm::vec3(math::kThird), t[0].normal,
                                                                               t[1].normal, t[2].normal, {0, 0, 1});
            // d such that r = 2 (n • d) n − d equals v: d is v mirrored about n.
            l.direction = -math::course().reflectDirOf(n.normal, math::viewDirTowards(camera.eye(), centroid));
        }
        return l;
    }

    void setLightingUniforms(gl::Program& p) const {
        const math::Light lights[] = {d_.light};
        gl::setLightingUniforms(p, material_, lights, math::LightingOptions{});  // the lighting demo's upload
    }

    // One program per mode (shaders/06_shading/<mode>.vert|frag around shading_vert|frag.glsl), in
    // the variant for today's interpolation: the light is fixedLight(), the model Phong's
    // (gl::lightingDefines, gl::lightIntensityDefines), and perspective_correct picks the
    // interpolated values at compile time, so the varyings it does not use are dropped. Same
    // formulas, faster on llvmpipe.
    gl::Program& modeProgram(ShadingMode mode) {
        const math::Light lights[] = {fixedLight()};
        const std::string defines = gl::lightingDefines(lights, math::LightingOptions{}) +
                                    gl::lightIntensityDefines(lights) + "#define PERSPECTIVE_CORRECT " +
                                    (perspectiveCorrect_ ? "1" : "0") + "\n";
        const std::string file = shading::kModeKeys[int(mode)];
        return loadProgram(file + ".vert", file + ".frag", defines);
    }

    // The uniforms every program on the mesh shares (the shading programs and the overlay).
    void useMeshProgram(gl::Program& p, const glm::mat4& m, const glm::mat4& viewProj) const {
        p.use();
        p.set("model", m);
        p.set("normalMatrix", math::course().inverseTranspose(m));
        p.set("viewProj", viewProj);
        p.set("eyePos", camera.eye());
        p.set("lit", lit_);
        p.set("perspectiveCorrect", perspectiveCorrect_);
        p.set("corners", kCornersUnit);
    }

    void drawPanel(ShadingMode mode, const Pane& pane, const Frame& f) {
        const glm::mat4& proj = pane.proj;
        const glm::ivec4& vp = pane.viewport;
        const glm::mat4& m = d_.model;
        glViewport(vp.x, vp.y, vp.z, vp.w);
        // Closed meshes: their back faces are hidden anyway, do not shade them (the soup is
        // counter-clockwise seen from outside). The single triangle stays two-sided.
        if (scene_ != 2) glEnable(GL_CULL_FACE);
        corners_.bind(kCornersUnit);
        gl::Program& program = modeProgram(mode);
        useMeshProgram(program, m, proj * f.view);
        setLightingUniforms(program);
        const bool flatFromCpu = mode == ShadingMode::FlatMean && d_.flatFromCpu;  // ./run exercise flat_mean
        if (flatFromCpu) flatColors_.bind(kFlatUnit);
        if (mode == ShadingMode::FlatMean) {
            program.set("flatFromCpu", flatFromCpu);
            program.set("flatColors", kFlatUnit);
        }
        const bool timed = frameNo_ % gl::GpuTimer::kEvery == 0;
        if (timed) timers_[int(mode)].begin();
        if (countWork_) counters_[int(mode)].begin();
        mesh_.draw();
        if (countWork_) {
            counters_[int(mode)].end();
            work_.fragments[size_t(mode)] = counters_[int(mode)].count();
        }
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
        gl::BufferTexture::unbind(kCornersUnit);
        if (flatFromCpu) gl::BufferTexture::unbind(kFlatUnit);

        if (normals_ && scene_ != 2 && vertices_.size() <= kMaxArrowVertices)
            for (const geometry::Vertex& v : vertices_)
                gizmos().line(v.position, v.position + 0.18f * v.normal, {0.3f, 0.9f, 1.0f});
        if (aimHighlight_ && lightArrow_ && scene_ != 2) {
            const glm::vec3 d = -d_.light.direction;
            gizmos().arrow(1.8f * d, 1.2f * d, kLightColor, 0.015f);
        }
        gizmos().flush(f.view, proj, vp, f.framebuffer);
        const glm::ivec4& r = pane.rect;
        if (panelCount() > 1)
            gizmos().screenLabels().push_back({{r.x + r.z * 0.5f, r.y + 16.0f}, r, _(kPanelTitle[int(mode)]),
                                               glm::vec4(gizmos().theme().text, 1.0f)});  // dark on a light ground
    }

    // The state derived from the parameters and the camera (paramsChanged): every hook reads it.
    struct State {
        glm::mat4 model{1.0f};
        int facing = 0;           // the largest triangle on screen (mesh scenes): its index in the soup
        math::Light light;        // the one light, as set or aimed
        glm::vec3 d{0.0f};        // the slide's d, towards the source
        math::VertexShade shade;  // the course's model at a vertex (shading::courseModel)
        math::Triangle world;     // the single triangle as lit, in world space (the probe's)
        std::optional<shading::MeshReadout> largest;  // mesh scenes: the largest triangle shaded every way
        bool flatFromCpu = false;                     // flat_mean's colours come from C++ (flatColors_)
    };

    int scene_ = 0, layout_ = 1, shading_ = 2, segments_ = 16;
    bool wireframe_ = false, normals_ = false, lambdaLines_ = false, lightArrow_ = true, aimHighlight_ = false;
    bool lit_ = true, perspectiveCorrect_ = true, countWork_ = false;
    glm::vec3 lightDir_{-0.5f, -0.6f, -1.0f};
    math::Material material_;
    float tiltDeg_ = 60.0f;
    shading::PixelReadout pixel_;  // the probed pixel's, the last frame it was measured (measureProbe)
    gl::Program* overlay_ = nullptr;
    gl::Mesh mesh_;
    gl::BufferTexture corners_, flatColors_;  // the soup's corners (samplerBuffer `corners`); flat_mean's colours
    State d_;
    glm::ivec2 builtKey_{-1, -1};
    geometry::TriangleSoup soup_;
    std::vector<geometry::Vertex> vertices_;  // the indexed mesh's, for the normal arrows
    gl::GpuTimer timers_[math::kShadingModeCount];
    gl::SampleCounter counters_[math::kShadingModeCount];
    shading::WorkCount work_;  // this frame's, when count_work is on
    long frameNo_ = -1;  // frames rendered: 0 is timed, then one in GpuTimer::kEvery
};

MATHSYNTH_DEMO(Shading, "shading", N_("Colour interpolation: flat, Gouraud, Phong"), "3.3", "06_shading",
               N_("Flat, Gouraud and Phong shading; barycentric λ and perspective-correct interpolation"))
