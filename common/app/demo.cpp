// What every host of a demo shares (App natively, web::Session in the browser): the demo's
// protected helpers, its declaration and the derivation of its state once per change.
#include "app/demo.hpp"

#include <cstdlib>
#include <filesystem>

#include "app/preset_file.hpp"
#include "core/config.hpp"
#include "math/course.hpp"

namespace fs = std::filesystem;

namespace ms {

gl::Program& Demo::loadProgram(const std::string& vert, const std::string& frag, const std::string& defines) {
    return host_->loadProgram(vert, frag, defines);
}
gl::Gizmos& Demo::gizmos() { return host_->gizmos(); }
const Frame& Demo::frame() const { return host_->frame(); }
void Demo::goToPreset(const std::string& name) { host_->goToPresetNamed(name); }
bool Demo::windowed() const { return host_->windowed(); }

void applyAction(DemoHost& host, Params& params, const panel::Action& action) {
    if (!action.preset.empty()) return host.goToPresetNamed(action.preset);
    params.setAll(action.set);
}

void declareDemo(Demo& demo, Params& params, const DemoInfo& info) {
    demo.declareParams(params);
    if (demo.probeState_.wanted) declareProbeParams(params, demo.probeState_);
    // The camera is state like any other: presets and --set can place it.
    OrbitCamera& cam = demo.camera;
    params.addFloat("camera_yaw", &cam.yawDeg, cam.yawDeg, -180.0f, 180.0f).unit("°").group("Camera").label("yaw");
    params.addFloat("camera_pitch", &cam.pitchDeg, cam.pitchDeg, -89.0f, 89.0f)
        .unit("°")
        .group("Camera")
        .label("pitch");
    params.addFloat("camera_distance", &cam.distance, cam.distance, 0.5f, 100.0f).group("Camera").label("distance");
    params.addVec3("camera_target", &cam.target, cam.target, -50.0f, 50.0f).group("Camera").label("target");
    // The demo's presets are data beside it (demos/NN_topic/presets.ini), checked value by value
    // as --set would be: a wrong parameter there stops the demo at once, naming the file and line.
    const char* dir = std::getenv("MATHSYNTH_DEMO_DIR");
    const fs::path demoRoot = dir && *dir ? dir : MATHSYNTH_DEMO_DIR;
    for (auto& p : readDemoPresets((demoRoot / info.shaderDir / "presets.ini").string(), params))
        params.addPreset(std::move(p.name), std::move(p.title), std::move(p.values), std::move(p.caption));
    params.resetAll();
}

void deriveDemoState(Demo& demo, const Params& params, const glm::ivec4& viewport, DerivedSeen& seen) {
    const OrbitCamera& c = demo.camera;
    const std::array<float, 9> camera = {c.yawDeg,   c.pitchDeg, c.distance,  c.target.x, c.target.y,
                                         c.target.z, c.fovyDeg,  c.nearPlane, c.farPlane};
    if (params.writes() == seen.writes && viewport == seen.viewport && camera == seen.camera &&
        math::courseGeneration() == seen.course)
        return;
    seen = {params.writes(), viewport, camera, math::courseGeneration()};
    demo.paramsChanged();
    demo.probeState_.available = demo.probeUnavailable().empty();
}

}  // namespace ms
