// mathsynth 1.3 — Projections, the scene: the corridor and the rails through a matrix, and the
// outside view's construction of the projection (the eye, the image plane at f, the rays,
// OpenGL's frustum, the vanishing point), computed in the eye's frame and drawn in the world.
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/language.hpp"
#include "scene.hpp"

namespace ms::projections {

namespace {
constexpr glm::vec3 kRayColor{0.95f, 0.85f, 0.35f};
constexpr glm::vec3 kVanishColor{1.0f, 0.55f, 0.15f};
constexpr glm::vec3 kFrustumColor{0.45f, 0.75f, 1.0f};
}  // namespace

void drawScene(ms::gl::Program& program, const SceneMeshes& meshes, const Rig& rig, const glm::mat4& viewProj) {
    program.use();
    program.set("viewProj", viewProj);
    program.set("model", glm::mat4(1.0f));
    glEnable(GL_CULL_FACE);  // closed boxes, wound counter-clockwise: back faces never show (llvmpipe fill)
    meshes.corridor.draw();
    meshes.grid.draw();
    program.set("model", rig.railsModel());
    // The sleepers sink 0.02 into the ground and the rails stand on it: where a face meets the
    // ground, both depths are equal and the rasterizer's rounding chose (at 372x360, row 146
    // crossed a sleeper's contact line at its pixel centres: llvmpipe gave the ground, SwiftShader
    // the sleeper). Pulled nearer by 4 units of r (the smallest resolvable depth step; llvmpipe read back 8
    // steps of 2^-24), the rails' mesh wins there; a pixel not within a hair of a contact line is as before
    // (regenerated goldens: only contact pixels changed, docs/web.md).
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, -4.0f);
    meshes.rails.draw();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CULL_FACE);
}

// The outside view's geometry of the projection: computed in the eye's frame (deriveMaths), drawn in the world.
void drawConstruction(ms::gl::Gizmos& g, const Rig& rig, const Maths& m) {
    const glm::vec3 eye = rig.toWorld({0.0f, 0.0f, -m.eyeBack});
    const char* names[3] = {"i", "j", "k"};
    for (int a = 0; a < 3; ++a) {
        glm::vec3 e(0.0f);
        e[a] = 0.7f;
        g.axis(a, rig.toWorld(glm::vec3(0.0f)), rig.toWorld(e), names[a], 0.015f, 1.2f);  // toWorld is affine
    }
    if (m.eyeFinite) {
        g.point(eye, glm::vec3(1.0f), 0.06f);
        g.label(rig.toWorld({0.0f, -0.3f, -m.eyeBack}), _("eye"), glm::vec3(1.0f));
    }
    // The image plane z = f, its picture window the size the image view shows.
    const float halfW = m.planeHalfW, halfH = m.planeHalfH;
    if (halfH > 0.0f) {
        const glm::mat4 plane = rig.worldFromEye() * glm::translate(glm::mat4(1.0f), {0, 0, rig.f}) *
                                glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), {1, 0, 0}) *
                                glm::scale(glm::mat4(1.0f), {halfW, 1.0f, halfH});
        g.quad(plane, glm::vec4(0.55f, 0.75f, 1.0f, 0.22f));
        const glm::vec3 c[4] = {
            {-halfW, -halfH, rig.f}, {halfW, -halfH, rig.f}, {halfW, halfH, rig.f}, {-halfW, halfH, rig.f}};
        for (int i = 0; i < 4; ++i) g.line(rig.toWorld(c[i]), rig.toWorld(c[(i + 1) % 4]), glm::vec3(0.6f, 0.8f, 1.0f));
        g.label(rig.toWorld(c[2] + glm::vec3(0.0f, 0.2f, 0.0f)), _("plane z = f"), glm::vec3(0.7f, 0.85f, 1.0f));
    }
    // OpenGL's frustum: the NDC cube's corners in the world.
    if (m.image.ok()) {
        const glm::vec3* corner = m.frustumCorners;
        const int edges[12][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7},
                                  {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
        for (const auto& e : edges) g.line(corner[e[0]], corner[e[1]], kFrustumColor * (e[1] < 4 ? 1.0f : 0.6f));
        if (rig.near > 0.4f) g.label(corner[3], "near", kFrustumColor);
    }
    // Rays to the eye: the probe, and the top front corners of the first two boxes.
    for (int i = 0; i < (rig.showRays ? Maths::kRays : 1); ++i) {
        const mm::Projected& q = m.rayImages[i];
        const glm::vec3 color = (i == 0 ? kProbeColor : kRayColor) * 0.85f;
        const glm::vec3 from = rig.toWorld(m.rayPoints[i]);
        if (q.divided) {
            const glm::vec3 image = rig.toWorld(q.posProjected);
            if (m.eyeFinite) {
                g.dashedLine(from, eye, color);
                g.dashedLine(eye, image, color);  // beyond the eye when the point or the plane is behind it
            } else {
                g.dashedLine(from, image, color);  // orthographic: rays parallel to k
            }
            g.point(image, color, 0.04f);
        } else if (q.status == mm::ProjectionCase::OnEyePlane && m.eyeFinite) {
            g.dashedLine(from, eye, color);             // parallel to the plane: its image runs off to infinity,
            const glm::vec3 centre(0.0f, 0.0f, rig.f);  // along (x, y) on the plane: an arrow shows which way
            g.arrow(rig.toWorld(centre), rig.toWorld(centre + 1.2f * q.runOffDir), color);
        }
    }
    g.point(rig.toWorld(rig.probe), kProbeColor, 0.08f);
    g.label(rig.toWorld(rig.probe + glm::vec3(0.0f, 0.3f, 0.0f)), "p", kProbeColor);
    // The vanishing point: where the line through the eye parallel to the rails meets the plane.
    if (m.vanishing.status == mm::ProjectionCase::Ok && m.eyeFinite) {
        const glm::vec3 vanish = rig.toWorld(m.vanishing.posProjected);
        g.dashedLine(eye, vanish + 2.0f * rig.railsDirWorld(), kVanishColor);
        g.point(vanish, kVanishColor, 0.05f);
        g.label(vanish + glm::vec3(0.0f, -0.25f, 0.0f), _("vanishing pt"), kVanishColor);
    }
}

}  // namespace ms::projections
