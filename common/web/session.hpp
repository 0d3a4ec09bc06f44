// The browser's host of one chapter (the web build): what App is natively, without what the
// browser has no use for (the ImGui panel, the recorder, screenshots, file writes). The page
// draws the panel from state() (the record, as --report writes it) and drives the frames from
// its requestAnimationFrame (web/site/mathsynth-api.js over web/exports.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/demo.hpp"
#include "app/params.hpp"
#include "app/record.hpp"
#include "app/transitions.hpp"
#include "core/json.hpp"
#include "gl/gizmos.hpp"
#include "gl/program.hpp"
#include "gl/webgl/canvas_target.hpp"
#include "platform/context.hpp"

namespace ms::web {

class Session final : public DemoHost {
public:
    // Opens `entry` on the canvas `selector` ("#id"): context, shaders, gizmos, the demo's
    // parameters and presets, its init; then `preset` ("" : none) and the `sets` (--set's
    // NAME=TEXT), checked as the command line checks them. Throws UsageError / RuntimeError.
    Session(const DemoEntry& entry, const std::string& selector, const std::string& preset,
            const std::vector<std::string>& sets);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Each returns "" or the one-line error (nothing changed then), as --set / --preset give it.
    std::string set(const std::string& name, const std::string& text);
    // A record action (app/record.hpp), applied as the native panel applies it (ms::applyAction):
    // its preset, or its values as one change, all or none.
    std::string apply(const panel::Action& action);
    std::string preset(const std::string& name);
    void step(int direction);  // PageDown (+1) / PageUp (-1), wrapping as natively
    void reset();              // Home: back to the current preset, or the defaults
    void click(glm::vec2 css);             // the pixel probe (canvas CSS pixels, top-left origin)
    void orbit(glm::vec2 deltaCss);        // a drag
    void zoom(float factor);               // > 1 comes closer
    void resize(glm::ivec2 css, float devicePixelRatio);
    void languageChanged() { dirty_ = true; }

    // One animation frame at `nowMs` (the page's clock): advances the demo's animation while it
    // plays, and draws when anything changed. True when the state changed since the last frame.
    bool frame(double nowMs);
    // --report's object plus title, summary, language, schema, presets, preset_index, stepping
    // (a preset step still moving), overlay.
    json::Value state();
    const DemoInfo& info() const { return info_; }

    // DemoHost.
    gl::Program& loadProgram(const std::string& vert, const std::string& frag, const std::string& defines) override;
    gl::Gizmos& gizmos() override { return *gizmos_; }
    const Frame& frame() const override { return frame_; }
    void goToPresetNamed(const std::string& name) override;
    bool windowed() const override { return true; }  // interactive, with a live clock

private:
    void goToPreset(int index);
    void makeCurrent();
    void draw();
    json::Value overlay() const;

    DemoInfo info_;
    std::unique_ptr<GlContext> context_;
    std::unique_ptr<gl::ShaderLibrary> shaders_;
    std::unique_ptr<gl::Gizmos> gizmos_;
    std::unique_ptr<gl::webgl::CanvasTarget> target_;  // the scene is drawn here, then copied to the canvas
    std::unique_ptr<Demo> demo_;
    Params params_;
    DerivedSeen seen_;
    Frame frame_;
    panel::Record record_;
    std::vector<gl::ScreenLabel> labels_;  // the last frame's screen labels: state().overlay
    json::Value shapes_ = json::Value::array();  // ...and its scene overlay (gl::overlayJson)
    std::vector<std::string> notices_;
    Transitions transitions_;      // a preset step animated, as in a native window (app/transitions.hpp)
    int preset_ = -1;
    double clock_ = 0.0;
    double lastMs_ = -1.0;
    float pixelRatio_ = 1.0f;
    bool dirty_ = true;
    std::string lastState_;
};

}  // namespace ms::web
