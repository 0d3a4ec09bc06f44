// mathsynth 1.3 — Projections: the demo's class, shared by its files, one job each:
//   projections.cpp  the parameters and presets, the meshes, the two views, the maths once per
//                    frame (updateMath), the probe's hooks, --report
//   scene.cpp        the scene through a matrix, and the outside view's construction (eye,
//                    image plane, rays, GL's frustum, the vanishing point)
//   panel.cpp        the panel (the seed's M, M·p / w, what OpenGL uses) and the pixel probe's readout
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "app/demo.hpp"
#include "gl/mesh.hpp"
#include "gl/program.hpp"
#include "math/projections.hpp"
#include "math/transforms.hpp"

namespace mm = ms::math;

namespace projections {
constexpr float kGroundY = -1.0f;                     // the ground plane y = -1
constexpr glm::vec3 kProbeColor{1.0f, 0.25f, 0.85f};  // p and its image
}  // namespace projections

class Projections : public ms::Demo {
public:
    void declareParams(ms::Params& p) override;
    void init() override;
    void render(const ms::Frame& frame) override;
    ms::Pane probePane(const ms::Frame& f) const override { return f.pane(2, 1, 1); }
    ms::ProbeReadout measureProbe(const ms::ProbeSample& s, const ms::Frame&) override;
    void drawUi() override;  // panel.cpp
    void report(ms::json::Value& v) override;

private:
    // A pixel of the image view: its posNdc (x, y from the pixel, z from the depth buffer) and
    // the point of the eye's frame that the image view's matrix sends there (panel.cpp).
    struct PixelProbe {
        bool inImage = false, hit = false;
        glm::ivec2 pixel{0};
        glm::vec3 posNdc{0.0f}, pEye{0.0f}, pWorld{0.0f}, color{0.0f};
        float depth = 1.0f;
    };
    PixelProbe measurePixel(const ms::ProbeSample& s) const;
    std::string pixelReadout(const PixelProbe& pr) const;
    ms::json::Value pixelProbeJson(const PixelProbe& pr) const;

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
    glm::mat4 railsModel() const;

    void updateMath();
    void drawScene(const glm::mat4& viewProj, bool depth);  // scene.cpp
    void drawConstruction();                                 // scene.cpp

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
