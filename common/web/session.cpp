#include "web/session.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "app/preset_step.hpp"
#include "app/report.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/theme.hpp"
#include "gl/gl.hpp"
#include "gl/overlay.hpp"
#include "gl/state.hpp"

namespace ms::web {

namespace {
constexpr float kMaxStep = 0.1f;  // a frame's clock step at most (a tab in the background, then back)
}  // namespace

Session::Session(const DemoEntry& entry, const std::string& selector, const std::string& preset,
                 const std::vector<std::string>& sets)
    : info_(entry.info) {
    context_ = createBrowserContext(selector);
    gl::loadFunctions(context_->procAddress());
    shaders_ = std::make_unique<gl::ShaderLibrary>(MATHSYNTH_SHADER_DIR);
    shaders_->setGlslEs(true);
    gizmos_ = std::make_unique<gl::Gizmos>();
    gizmos_->init(*shaders_);
    gizmos_->setTheme(theme::get(theme::Id::Dark));
    target_ = std::make_unique<gl::webgl::CanvasTarget>();
    demo_ = entry.make();
    demo_->host_ = this;
    declareDemo(*demo_, params_, info_);
    if (!preset.empty()) {
        params_.applyPreset(preset);  // throws, naming the closest preset
        preset_ = params_.presetIndex(preset);
    }
    params_.setAssignments(sets);
    const glm::ivec2 fb = context_->framebufferSize();
    frame_.framebuffer = fb;
    frame_.viewport = glm::ivec4(0, 0, fb.x, fb.y);
    frame_.aspect = float(fb.x) / float(fb.y);
    demo_->init();
}

Session::~Session() {
    makeCurrent();
    // GL objects die while their context is current: demo first, context last.
    demo_.reset();
    gizmos_.reset();
    target_.reset();
    shaders_.reset();
    context_.reset();
}

void Session::makeCurrent() { context_->makeCurrent(); }

gl::Program& Session::loadProgram(const std::string& vert, const std::string& frag, const std::string& defines) {
    auto path = [&](const std::string& p) {
        return p.find('/') == std::string::npos ? std::string(info_.shaderDir) + "/" + p : p;
    };
    return shaders_->load(path(vert), path(frag), defines);
}

std::string Session::set(const std::string& name, const std::string& text) {
    return apply(panel::Action::setting({{name, text}}));
}

std::string Session::apply(const panel::Action& action) {
    try {
        applyAction(*this, params_, action);
    } catch (const UsageError& e) {
        return e.what();
    }
    dirty_ = true;
    return "";
}

std::string Session::preset(const std::string& name) {
    try {
        goToPresetNamed(name);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

void Session::goToPresetNamed(const std::string& name) { goToPreset(presetIndexNamed(params_, name)); }

// As App::goToPreset in a window: the step animates from the values on screen (app/preset_step.hpp).
void Session::goToPreset(int index) {
    const std::optional<PresetStep> step = stepToPreset(params_, index);
    if (!step) return;
    preset_ = step->index;
    transitions_.start(params_, step->before, true);
    dirty_ = true;
}

void Session::step(int direction) {
    if (direction > 0) goToPreset(preset_ + 1);
    else goToPreset(preset_ < 0 ? -1 : preset_ - 1);
}

void Session::reset() {
    if (preset_ >= 0) return goToPreset(preset_);
    const Transitions::Snapshot before = Transitions::snapshot(params_);
    params_.resetAll();
    transitions_.start(params_, before, true);
    dirty_ = true;
}

// As App::click: the probe moves to the pixel when it is on the probe's pane, then the demo's own click.
void Session::click(glm::vec2 css) {
    const glm::ivec2 pixel(glm::floor(css * pixelRatio_));
    ProbeState& probe = demo_->probeState_;
    const Pane pane = demo_->probePane(frame_);
    if (probe.wanted && pane.contains(pixel)) {
        probe.at = pane.fractionOf(pixel);
        probe.on = true;
    }
    demo_->onClick(pixel, frame_);
    dirty_ = true;
}

void Session::orbit(glm::vec2 deltaCss) {
    demo_->camera.orbit(deltaCss * pixelRatio_);  // the native drag's framebuffer pixels
    dirty_ = true;
}

void Session::zoom(float factor) {
    if (!(factor > 0.0f) || !std::isfinite(factor)) return;
    demo_->camera.zoom(std::log(factor) / -std::log(0.9f));  // OrbitCamera::zoom's wheel steps: 0.9 a step
    dirty_ = true;
}

void Session::resize(glm::ivec2 css, float devicePixelRatio) {
    pixelRatio_ = std::isfinite(devicePixelRatio) && devicePixelRatio > 0.0f ? devicePixelRatio : 1.0f;
    dirty_ = true;
    static_cast<void>(css);  // the page sets the canvas's drawing buffer: framebufferSize() reads it
}

bool Session::frame(double nowMs) {
    const float dt = lastMs_ < 0.0 ? 0.0f : float(std::clamp((nowMs - lastMs_) / 1000.0, 0.0, double(kMaxStep)));
    lastMs_ = nowMs;
    if (transitions_.moving() && dt > 0.0f) {
        transitions_.advance(dt);  // a preset step moves on (App's window loop does the same)
        dirty_ = true;
    }
    if (demo_->animating() && dt > 0.0f) {
        demo_->update(dt);
        clock_ += dt;
        dirty_ = true;
    }
    const glm::ivec2 fb = context_->framebufferSize();
    if (fb != frame_.framebuffer) dirty_ = true;
    if (!dirty_) return false;
    dirty_ = false;
    draw();
    std::string text = state().dump();
    if (text == lastState_) return false;
    lastState_ = std::move(text);
    return true;
}

// App::frameStep without the panel: the scene fills the canvas.
void Session::draw() {
    makeCurrent();
    const glm::ivec2 fb = context_->framebufferSize();
    frame_.framebuffer = fb;
    frame_.viewport = glm::ivec4(0, 0, fb.x, fb.y);
    frame_.aspect = float(fb.x) / float(fb.y);
    deriveDemoState(*demo_, params_, frame_.viewport, seen_);
    frame_.camera = demo_->camera;
    frame_.view = demo_->camera.view();
    frame_.proj = demo_->camera.projection(frame_.aspect);
    target_->bind(fb);  // the canvas's stand-in, whose depth the probe can read (gl/webgl/canvas_target.hpp)
    glViewport(0, 0, fb.x, fb.y);
    glDisable(GL_SCISSOR_TEST);
    const glm::vec3 bg = gizmos_->theme().sceneBg;
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl::resetState();
    glViewport(frame_.viewport.x, frame_.viewport.y, frame_.viewport.z, frame_.viewport.w);
    demo_->render(frame_);
    if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, fb);
    // The probe's one read-back, as App::measureProbe.
    ProbeState& probe = demo_->probeState_;
    probe.readout.reset();
    if (probe.measured()) {
        probe.readout = demo_->measureProbe(readProbe(probe, demo_->probePane(frame_), fb), frame_);
        if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, fb);
    }
    target_->present();
    labels_ = gizmos_->screenLabels();
    gizmos_->screenLabels().clear();
    // The demo's scene overlay (captions, lines, rings: gl/overlay.hpp), drawn by the page under
    // the labels as the native UI layer draws it; emptied after each frame as natively.
    shapes_ = gl::overlayJson(gizmos_->overlay());
    gizmos_->overlay().clear();
}

json::Value Session::overlay() const {
    json::Value out = shapes_;  // the overlay first: the labels go over it
    for (const auto& l : labels_) {
        json::Value s = json::Value::object();
        s["shape"] = "label";
        s["at"] = l.pos;
        s["clip"] = glm::vec4(l.clip);
        s["text"] = l.text;
        s["color"] = l.color;
        s["size"] = l.size;
        s["priority"] = l.priority;
        out.push(std::move(s));
    }
    return out;
}

json::Value Session::state() {
    deriveDemoState(*demo_, params_, frame_.viewport, seen_);
    record_.clear();
    demo_->describe(record_);
    json::Value s = buildReport({info_, params_, preset_, clock_, frame_, demo_->camera, notices_, record_});
    s["title"] = i18n::tr(info_.title);
    s["summary"] = i18n::tr(info_.summary);
    s["language"] = i18n::code(i18n::current());
    s["schema"] = paramsSchema(params_);
    s["presets"] = presetsList(params_);
    s["preset_index"] = preset_;
    s["stepping"] = transitions_.moving();
    // What the page's link holds after the preset: NAME -> TEXT, in the order --set applies them.
    json::Value link = json::Value::object();
    for (const auto& [name, text] : params_.changedSincePreset()) link[name] = text;
    s["link"] = std::move(link);
    s["overlay"] = overlay();
    return s;
}

}  // namespace ms::web
