// What a run leaves behind: screenshots (with the metadata --from reads back), the --report
// JSON, and recordings (--record, F9).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <imgui.h>

#include "app/app.hpp"
#include "app/report.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/json.hpp"
#include "gl/gl.hpp"
#include "gl/state.hpp"
#include "ui/imgui_compat.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;

namespace ms {

namespace {
// A number in PNG metadata: machine-read, dot-decimal in every language.
std::string metaNumber(float x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", double(x));
    return text;
}
}  // namespace

void App::saveScreenshot(const std::string& path) { image::writePng(path, captureFrame(), shotMetadata()); }

std::string App::saveNewScreenshot(const std::string& stem) {
    const std::vector<std::uint8_t> png = image::encodePng(stem + ".png", captureFrame(), shotMetadata());
    return writeFileNew([&](int i) { return numberedName(stem, ".png", i); },
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

image::Image App::captureFrame() const {
    if (ui_) ui_->completeWindowColumn();  // the panel's column whole in the back buffer (App::present)
    const glm::ivec2 size = context_->framebufferSize();
    image::Image img;
    img.width = size.x;
    img.height = size.y;
    img.rgba = gl::readPixelsTopDown(size);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // screenshots are opaque
    return img;
}

// What a screenshot records: enough for --from to open the same state.
image::Metadata App::shotMetadata() const {
    char timeText[32];  // machine-read: dot-decimal in every language
    std::snprintf(timeText, sizeof timeText, "%.4f", double(float(clock_)));
    char uiScaleText[32];
    std::snprintf(uiScaleText, sizeof uiScaleText, "%g", double(uiScale_));
    image::Metadata meta = {
        {"Software", std::string("mathsynth ") + MATHSYNTH_VERSION},
        {"demo", info_.id},
        {"chapter", info_.chapter},
        {"preset", preset_ >= 0 ? params_.presets()[size_t(preset_)].name : "(none)"},
        {"backend", backendName(context_->backend())},
        {"gl_renderer", gl::rendererString()},
        {"gl_version", gl::versionString()},
        {"imgui", ui::compat::imguiVersion()},
        {"panel_width_px", std::to_string(int(panelWidth_))},
        {"time", timeText},
        {"language", i18n::code(i18n::current())},
        {"theme", theme::get(theme_).code},
        {"camera.fovy_deg", metaNumber(demo_->camera.fovyDeg)},
        {"camera.near", metaNumber(demo_->camera.nearPlane)},
        {"camera.far", metaNumber(demo_->camera.farPlane)},
        {"camera.aspect", metaNumber(frame_.aspect)},
        {"ui_scale", uiScaleText},
    };
    for (const auto& p : params_.all()) meta.emplace_back("param." + p->name(), p->valueString());
    return meta;
}

// After the last frame: the framework's part (demo, preset, parameters, camera, probe), then
// the demo's live values under "values" (its panel record's values, and Demo::report's), and the
// record's items under "panel".
void App::writeReport(const std::string& path) {
    json::Value probe = json::Value::object();
    if (opt_.probe) {
        probe["pixel"] = *opt_.probe;
        probe["readout"] = probeReadout_;
    }
    deriveDemoState();
    describeDemo();
    const json::Value r = buildReport({info_, params_, preset_, clock_, frame_, demo_->camera, notices_, record_,
                                       opt_.probe ? &probe : nullptr, &panelText_});
    json::writeFile(path, r);
    std::printf("%s: %s\n", info_.id, format(_("wrote {1}"), {path}).c_str());
}

void App::startRecording(const std::string& path) {
    const bool window = context_->isWindow();
    recorder_ = std::make_unique<Recorder>(path, context_->framebufferSize(),
                                           window ? Recorder::kWindowFps : Recorder::kOffscreenFps, window);
    recordStart_ = Clock::now();
    recordClock0_ = clock_;
    if (context_->isWindow()) {
        context_->setTitle(windowTitle());
        std::printf("%s: %s\n", info_.id, format(_("recording {1} (F9 stops)"), {fs::absolute(path).string()}).c_str());
        std::fflush(stdout);
    }
}

// The clip's clock: a window's is real time since the recording began, whatever its frame rate
// (a slow or sleeping window's clip still lasts as long as the recording); offscreen it counts
// the fixed clock's steps, one clip frame each.
double App::recordingSeconds() const {
    if (context_->isWindow()) return std::chrono::duration<double>(Clock::now() - recordStart_).count();
    return double(std::lround((clock_ - recordClock0_) / kFixedStep)) / Recorder::kOffscreenFps;
}

void App::recordFrame(bool drawn) {
    try {
        if (drawn) recorder_->add(captureFrame(), shotMetadata(), recordingSeconds());
        else recorder_->advanceTo(recordingSeconds());  // nothing new on screen: the clip holds the last picture
    } catch (const RuntimeError& e) {
        if (!context_->isWindow()) throw;
        std::fprintf(stderr, "%s: %s\n", info_.id, format(_("error: {1}"), {e.what()}).c_str());  // the lecture goes on
        recorder_.reset();
        context_->setTitle(windowTitle());
    }
}

void App::stopRecording() {
    std::unique_ptr<Recorder> r = std::move(recorder_);
    if (context_->isWindow()) context_->setTitle(windowTitle());
    try {
        // Offscreen the last frame is shown for one step of the clock, as every other one.
        r->close(recordingSeconds() + (context_->isWindow() ? 0.0 : 1.0 / Recorder::kOffscreenFps));
    } catch (const RuntimeError& e) {
        if (!context_->isWindow()) throw;
        std::fprintf(stderr, "%s: %s\n", info_.id, format(_("error: {1}"), {e.what()}).c_str());
        return;
    }
    const std::string seconds = i18n::decimal(double(r->frames()) / r->fps(), 2);
    std::printf("%s: %s\n", info_.id,
                format(_("wrote {1} ({2} frames, {3} s)"), {r->path(), std::to_string(r->frames()), seconds}).c_str());
    std::fflush(stdout);
}

// A red square in the scene's top-right corner while F9 records (drawn after the frame
// was captured: the clip does not show it).
void App::drawRecordingIndicator() {
    const glm::ivec2 fb = context_->framebufferSize();
    const int side = std::max(8, int(18.0f * uiScale_ * ImGui::GetIO().DisplayFramebufferScale.x));
    glClearColor(0.9f, 0.1f, 0.1f, 1.0f);
    gl::clearViewport({fb.x - 2 * side, fb.y - 2 * side, side, side}, GL_COLOR_BUFFER_BIT);
}

}  // namespace ms
