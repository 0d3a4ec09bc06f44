// The main loop every demo shares: command line, context, UI panel, input,
// presets, screenshots, benchmark, and the one place errors become exit codes.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <imgui.h>
#include <iostream>
#include <numeric>
#include <optional>
#include <utility>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/chapters.hpp"
#include "app/demo.hpp"
#include "app/options.hpp"
#include "app/report.hpp"
#include "core/errors.hpp"
#include "core/json.hpp"
#include "app/preset_file.hpp"
#include "app/recorder.hpp"
#include "app/shot_state.hpp"
#include "app/transitions.hpp"
#include "exercise/session.hpp"
#include "geometry/gizmos.hpp"
#include "gl/debug_output.hpp"
#include "gl/framebuffer.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "image/image.hpp"
#include "platform/context.hpp"
#include "ui/language.hpp"
#include "ui/font_file.hpp"
#include "ui/ui_layer.hpp"
#include "ui/widgets.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;
using ms::i18n::tr;

namespace ms {

namespace {
constexpr float kFixedStep = 1.0f / 60.0f;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// CPU time of the whole process (every thread: llvmpipe rasterises on its own), in ms. On a
// machine shared with others it moves less than the wall clock does.
double processCpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// A number in PNG metadata: machine-read, dot-decimal in every language.
std::string metaNumber(float x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", double(x));
    return text;
}

std::string envOr(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v && *v ? v : fallback;
}
}  // namespace

class App {
public:
    App(std::unique_ptr<Demo> demo, const DemoInfo& info, Options opt)
        : demo_(std::move(demo)), info_(info), opt_(std::move(opt)) {
        demo_->app_ = this;
    }
    ~App() {
        // GL objects die while their context is current: demo first, context last.
        recorder_.reset();
        demo_.reset();
        gizmos_.reset();
        ui_.reset();
        shaders_.reset();
        target_.reset();
        glDebug_.reset();
        context_.reset();
    }

    int run();
    // Set when the user chose another chapter: runDemo execs it once this App is gone.
    const std::optional<ExecRequest>& execRequest() const { return execRequest_; }

    // For Demo's protected helpers.
    gl::Program& loadProgram(const std::string& vert, const std::string& frag, const std::string& defines) {
        auto path = [&](const std::string& p) { return p.find('/') == std::string::npos ? std::string(info_.shaderDir) + "/" + p : p; };
        return shaders_->load(path(vert), path(frag), defines);
    }
    geometry::Gizmos& gizmos() { return *gizmos_; }
    const Frame& frame() const { return frame_; }
    bool windowed() const { return context_ && context_->isWindow(); }
    void goToPresetNamed(const std::string& name) {
        const int i = params_.presetIndex(name);
        if (i < 0) params_.applyPreset(name);  // throws, naming the closest preset
        goToPreset(i);
    }

private:
    void declare();
    void listParams() const;
    void listPresets() const;
    void applyCommandLine();
    void checkOutputPath(const std::string& path, const char* what) const;
    // --backend, else egl for --offscreen / --bench, else a window.
    std::string requestedBackend() const {
        if (!opt_.backend.empty()) return opt_.backend;
        return opt_.offscreen || opt_.bench > 0 ? "egl" : "window";
    }
    void createContext();
    // --gl-debug: any GL error so far fails the run, naming `where`.
    void checkGl(const std::string& where) {
        if (glDebug_) glDebug_->check(where);
    }
    void frameStep(float dt, bool draw);
    void handleInput();
    void drawPanel();
    void chapterMenu();
    void drawLecture();
    // Ctrl+PageDown / Ctrl+PageUp and the chapter menu: close this window, then become `index`.
    void switchChapter(int index);
    void languageSwitch();
    void setLanguage(i18n::Language lang);
    void goToPreset(int index);
    void resetToPreset();
    // The two loops run() hands over to, after the checks and the start-up they share.
    int runOffscreen(const std::string& shot, Clock::time_point t0);
    int runWindow(const std::string& shot);
    void saveScreenshot(const std::string& path);
    void writeReport(const std::string& path);
    image::Image captureFrame() const;
    image::Metadata shotMetadata() const;
    // The teacher's presets file (--presets, else the per-demo default), after the built-ins.
    void loadPresetsFile();
    // --from: the screenshot's view settings (language, clock, size, panel) before the context...
    void readFromShot();
    // ...and its parameters and preset, in place of --preset.
    void applyFromShot();
    // Ctrl+S: the name popup, then the current state appended to the presets file.
    void drawSavePopup();
    void startRecording(const std::string& path);
    void stopRecording();
    void recordFrame();
    void drawRecordingIndicator();
    void reportTransition(bool finished);
    void startStep(const Transitions::Snapshot& before);
    void printBench(double startupMs, std::vector<double> frameMs, double cpuMsPerFrame) const;
    std::string windowTitle() const;
    void click(glm::ivec2 pixel);
    void moveProbe(glm::ivec2 pixel);
    void probeAt(glm::ivec2 pixel);
    void measureProbe();

    std::unique_ptr<Demo> demo_;
    DemoInfo info_;
    Options opt_;
    Params params_;
    int preset_ = -1;
    std::unique_ptr<GlContext> context_;
    std::unique_ptr<gl::DebugOutput> glDebug_;  // --gl-debug
    std::unique_ptr<gl::Framebuffer> target_;  // offscreen only
    std::unique_ptr<gl::ShaderLibrary> shaders_;
    std::unique_ptr<exercise::Session> exercise_;  // --exercise NAME
    std::unique_ptr<gl::Framebuffer> diffTarget_[2];  // its Difference view: reference, mine
    void drawExerciseDifference(glm::ivec2 fb);
    std::unique_ptr<geometry::Gizmos> gizmos_;
    std::unique_ptr<ui::UiLayer> ui_;
    Frame frame_;
    double clock_ = 0.0;
    bool fixedClock_ = false;
    bool showPanel_ = true;
    bool blank_ = false;    // B or '.': a black screen, as slide software does
    bool lecture_ = false;  // L or --lecture: the step's title and caption, large
    std::optional<ExecRequest> execRequest_;
    float panelWidth_ = 0.0f;
    double lastFrameMs_ = 0.0, smoothedFrameMs_ = 0.0;
    std::string lastShot_;  // the last F12 screenshot, shown in the status strip
    bool dragging_ = false;
    glm::vec2 pressPos_{0.0f};
    std::string probeReadout_;  // --probe's text, for the report
    // Preset steps (app/transitions): on in a window with a live clock, unless --no-transitions.
    Transitions transitions_;
    bool transitionsOn_ = false;
    int transitionFrames_ = -1;  // frames of the running transition, for --verbose; -1: none
    std::unique_ptr<Recorder> recorder_;  // --record, F9
    std::string presetsPath_;
    std::optional<ShotState> fromShot_;  // --from
    float uiScale_ = 1.0f;
    bool openSavePopup_ = false, focusSaveName_ = false, savePopupShown_ = false;
    int saveKey_ = 0;  // Enter or Esc pressed while the popup showed
    char saveName_[64] = {};
    std::string saveError_;
};

void App::declare() {
    demo_->declareParams(params_);
    if (demo_->probeState_.wanted) declareProbeParams(params_, demo_->probeState_);
    // The camera is state like any other: presets and --set can place it.
    OrbitCamera& cam = demo_->camera;
    params_.addFloat("camera_yaw", &cam.yawDeg, cam.yawDeg, -180.0f, 180.0f).unit("°").group("Camera").label("yaw");
    params_.addFloat("camera_pitch", &cam.pitchDeg, cam.pitchDeg, -89.0f, 89.0f).unit("°").group("Camera").label("pitch");
    params_.addFloat("camera_distance", &cam.distance, cam.distance, 0.5f, 100.0f).group("Camera").label("distance");
    params_.addVec3("camera_target", &cam.target, cam.target, -50.0f, 50.0f).group("Camera").label("target");
    // A preset that names a wrong parameter is a bug in the demo: say so at once.
    for (const auto& p : params_.presets()) {
        try {
            params_.applyPreset(p.name);
        } catch (const UsageError& e) {
            throw RuntimeError(format(_("preset '{1}' of {2} is broken: {3}"), {p.name, info_.id, e.what()}));
        }
    }
    params_.resetAll();
}

void App::listParams() const {
    std::printf("%s\n", _("NAME                   TYPE   DEFAULT          ALLOWED                      DESCRIPTION"));
    static const char* kTypes[] = {"float", "int", "bool", "enum", "color", "vec3", "vec4"};
    for (const auto& p : params_.all()) {
        std::string desc = tr(p->displayLabel());
        if (!p->unitText().empty()) desc += " [" + tr(p->unitText()) + "]";
        if (!p->helpText().empty()) desc += " — " + tr(p->helpText());
        std::printf("%-22s %-6s %-16s %-28s %s\n", p->name().c_str(), kTypes[int(p->type())], p->defaultString().c_str(),
                    p->rangeString().c_str(), desc.c_str());
    }
}

void App::listPresets() const {
    // One line a preset: NAME, its title, then a tab and its caption (what lecture mode shows);
    // the name stays the first word, as the goldens and ./run docs read it.
    for (const auto& p : params_.presets()) {
        std::printf("%-24s %s", p.name.c_str(), tr(p.title).c_str());
        if (!p.caption.empty()) std::printf("\t%s", tr(p.caption).c_str());
        std::printf("\n");
    }
}

void App::applyCommandLine() {
    if (fromShot_) applyFromShot();
    if (!opt_.preset.empty()) {
        params_.applyPreset(opt_.preset);
        preset_ = params_.presetIndex(opt_.preset);
    }
    params_.setAssignments(opt_.sets);
}

// `what` names the file's role in the message ("screenshot", "report").
void App::checkOutputPath(const std::string& path, const char* what) const {
    const fs::path p = fs::absolute(path);
    const fs::path dir = p.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw UsageError(format(_("cannot write {1} {2}: folder {3} does not exist"), {tr(what), path, dir.string()}));
    if (::access(dir.c_str(), W_OK) != 0)
        throw UsageError(format(_("cannot write {1} {2}: folder {3} is not writable"), {tr(what), path, dir.string()}));
    if (fs::is_directory(p, ec)) throw UsageError(format(_("cannot write {1} {2}: it is a folder"), {tr(what), path}));
}

void App::createContext() {
    const std::string backend = requestedBackend();
    if (backend == "window") {
        context_ = createWindowContext(windowTitle(), opt_.size, true, opt_.glDebug,
                                       WindowPlacement{opt_.fullscreen, opt_.monitor, opt_.windowPos});
    } else if (backend == "osmesa") {
        context_ = createOsMesaContext(opt_.size);
    } else {
        try {
            context_ = createEglContext(opt_.size, opt_.glDebug);
        } catch (const RuntimeError& e) {
            if (!opt_.backend.empty() || !osmesaBuilt()) throw;
            std::fprintf(stderr, "%s: %s\n", info_.id, format(_("note: egl unavailable ({1}); falling back to osmesa"), {e.what()}).c_str());
            context_ = createOsMesaContext(opt_.size);
        }
    }
    gl::loadFunctions(context_->procAddress());
    if (opt_.glDebug) glDebug_ = std::make_unique<gl::DebugOutput>(opt_.verbose);
    if (!context_->isWindow()) {
        target_ = std::make_unique<gl::Framebuffer>(opt_.size);
        target_->bind();
    }
}

std::string App::windowTitle() const {
    std::string t = std::string(recorder_ ? "● REC — " : "") + "mathsynth " + info_.chapter + " — " + tr(info_.title);
    if (preset_ >= 0) t += " — " + tr(params_.presets()[size_t(preset_)].title);
    return t;
}

void App::goToPreset(int index) {
    const int n = int(params_.presets().size());
    if (n == 0) return;
    preset_ = ((index % n) + n) % n;
    // From the values on screen now (mid-way through a step, if one is running).
    const Transitions::Snapshot before = Transitions::snapshot(params_);
    params_.applyPreset(params_.presets()[size_t(preset_)].name);
    startStep(before);
    context_->setTitle(windowTitle());
}

void App::resetToPreset() {
    if (preset_ >= 0) return goToPreset(preset_);
    const Transitions::Snapshot before = Transitions::snapshot(params_);
    params_.resetAll();
    startStep(before);
}

// A step in a window animates (or not) and highlights; offscreen nothing is drawn over time,
// so a step there stays bare: no highlight that would never fade.
void App::startStep(const Transitions::Snapshot& before) {
    if (!context_->isWindow()) return;
    transitions_.start(params_, before, transitionsOn_);
    reportTransition(false);
}

// --verbose: what a step changed and how (the window tests read it).
void App::reportTransition(bool finished) {
    if (!opt_.verbose) return;
    const std::string name = preset_ >= 0 ? params_.presets()[size_t(preset_)].name : "(none)";
    if (!finished) {
        if (transitions_.moving()) {
            transitionFrames_ = 0;
            return;
        }
        std::printf("%s: step to preset '%s': at once\n", info_.id, name.c_str());
    } else {
        std::printf("%s: step to preset '%s': animated over %d frames\n", info_.id, name.c_str(), transitionFrames_);
        transitionFrames_ = -1;
    }
    std::fflush(stdout);
}

void App::handleInput() {
    ImGuiIO& io = ImGui::GetIO();
    // GLFW's own key state: ImGui's modifier flags can lag a fast Ctrl+key by a frame; the key queue
    // also records Ctrl at the press (a quick Ctrl+PageDown is released before the frame reads it).
    auto* window = static_cast<GLFWwindow*>(context_->nativeWindow());
    auto ctrlDown = [&] {
        return io.KeyCtrl || glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
               glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    };
    const auto keys = ui_->takeShortcutKeys({GLFW_KEY_PAGE_DOWN, GLFW_KEY_PAGE_UP, GLFW_KEY_HOME, GLFW_KEY_F1, GLFW_KEY_F2, GLFW_KEY_F9,
                                             GLFW_KEY_F11, GLFW_KEY_F12, GLFW_KEY_B, GLFW_KEY_PERIOD, GLFW_KEY_L, GLFW_KEY_ESCAPE,
                                             GLFW_KEY_S, GLFW_KEY_ENTER, GLFW_KEY_KP_ENTER});
    const int chapter = chapterIndex(info_.id);
    for (const auto [key, ctrlAtPress] : keys) {
        const bool ctrl = ctrlAtPress || ctrlDown();
        // The save popup's Enter and Esc come through the app's key queue: on an ImGui without
        // an input queue (1.86), a press and release within one frame never reach ImGui.
        if (savePopupShown_ && (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER)) saveKey_ = GLFW_KEY_ENTER;
        if (savePopupShown_ && key == GLFW_KEY_ESCAPE) saveKey_ = GLFW_KEY_ESCAPE;
        if (savePopupShown_ || io.WantCaptureKeyboard) continue;  // typing into a widget
        // While the screen is black only the keys that bring it back work (slide software's B).
        if (blank_ && key != GLFW_KEY_B && key != GLFW_KEY_PERIOD && key != GLFW_KEY_ESCAPE) continue;
        switch (key) {
            case GLFW_KEY_PAGE_DOWN:
                if (ctrl) switchChapter(chapter + 1);
                else goToPreset(preset_ + 1);
                break;
            case GLFW_KEY_PAGE_UP:
                if (ctrl) switchChapter(chapter - 1);
                else goToPreset(preset_ < 0 ? -1 : preset_ - 1);
                break;
            case GLFW_KEY_F11: context_->setFullscreen(!context_->fullscreen()); break;
            case GLFW_KEY_B:
            case GLFW_KEY_PERIOD: blank_ = !blank_; break;
            case GLFW_KEY_L: lecture_ = !lecture_; break;
            case GLFW_KEY_HOME: resetToPreset(); break;
            case GLFW_KEY_F1: showPanel_ = !showPanel_; break;
            case GLFW_KEY_F2: setLanguage(i18n::french() ? i18n::Language::English : i18n::Language::French); break;
            case GLFW_KEY_F12: {
                char name[64];
                const std::time_t now = std::time(nullptr);
                std::strftime(name, sizeof name, "-%Y%m%d-%H%M%S.png", std::localtime(&now));
                const std::string path = std::string(info_.id) + name;
                saveScreenshot(path);
                lastShot_ = fs::absolute(path).string();
                std::printf("%s: wrote %s\n", info_.id, fs::absolute(path).c_str());
                std::fflush(stdout);
                break;
            }
            case GLFW_KEY_F9: {
                if (recorder_) {
                    stopRecording();
                    break;
                }
                // An mp4 when ffmpeg is there, else PNG frames: F9 always records something.
                char name[64];
                const std::time_t now = std::time(nullptr);
                std::strftime(name, sizeof name, "-%Y%m%d-%H%M%S", std::localtime(&now));
                startRecording(std::string(info_.id) + name + (findInPath("ffmpeg").empty() ? "/" : ".mp4"));
                break;
            }
            case GLFW_KEY_S:
                if (ctrl) {
                    openSavePopup_ = true;
                    const std::string next = nextPresetName(params_.presets());
                    std::snprintf(saveName_, sizeof saveName_, "%s", next.c_str());
                    saveError_.clear();
                }
                break;
            case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(static_cast<GLFWwindow*>(context_->nativeWindow()), GLFW_TRUE); break;
            default: break;
        }
    }
    // Mouse in the scene area: orbit, pan, zoom, click.
    const glm::vec2 scale(io.DisplayFramebufferScale.x, io.DisplayFramebufferScale.y);
    const glm::vec2 mouse = glm::vec2(io.MousePos.x, io.MousePos.y) * scale;
    const glm::ivec4& vp = frame_.viewport;
    const bool inScene = mouse.x >= vp.x && mouse.x < vp.x + vp.z && mouse.y >= 0 && mouse.y < vp.w;
    if (io.WantCaptureMouse && !dragging_) return;
    if (demo_->probeState_.spec.followCursor && !dragging_) moveProbe(glm::ivec2(mouse));
    if (ImGui::IsMouseClicked(0) && inScene) {
        dragging_ = true;
        pressPos_ = mouse;
    }
    if (dragging_ && ImGui::IsMouseDown(0)) demo_->camera.orbit(glm::vec2(io.MouseDelta.x, io.MouseDelta.y));
    if (dragging_ && ImGui::IsMouseReleased(0)) {
        dragging_ = false;
        if (glm::length(mouse - pressPos_) < 4.0f) click(glm::ivec2(mouse));
    }
    if (inScene && ImGui::IsMouseDown(1)) demo_->camera.pan(glm::vec2(io.MouseDelta.x, io.MouseDelta.y), float(vp.w));
    if (inScene && io.MouseWheel != 0.0f) demo_->camera.zoom(io.MouseWheel);
}

void App::drawPanel() {
    const ImGuiViewport* view = ImGui::GetMainViewport();
    const float s = ImGui::GetIO().DisplayFramebufferScale.x;
    // What changes every frame (clock, frame time) lives in a small status strip
    // below the panel, so that the panel itself is redrawn only when it changes.
    const ImGuiStyle& style = ImGui::GetStyle();
    const int statusLines = lastShot_.empty() ? 2 : 3;
    const float statusHeight = statusLines * ImGui::GetTextLineHeightWithSpacing() + 2.0f * style.WindowPadding.y;
    constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings |
                                        ImGuiWindowFlags_NoBackground;
    ImGui::SetNextWindowPos(ImVec2(view->Pos.x, view->Pos.y + view->Size.y - statusHeight));
    ImGui::SetNextWindowSize(ImVec2(panelWidth_ / s, statusHeight));
    ImGui::Begin("mathsynth-status", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs);
    if (fixedClock_) ImGui::TextDisabled("%s", format(_("t = {1} s (fixed clock) · frame time hidden"), {ui::num(float(clock_))}).c_str());
    else
        ImGui::TextDisabled("%s", format(_("{1} ms / frame · {2} FPS"),
                                         {ui::num(float(smoothedFrameMs_)), ui::num(smoothedFrameMs_ > 0 ? float(1000.0 / smoothedFrameMs_) : 0.0f, 0)})
                                      .c_str());
    ImGui::TextDisabled("%s", _("PgUp/PgDn presets · Home reset · F12 screenshot"));  // same text on every backend: goldens compare across them
    if (!lastShot_.empty()) ImGui::TextDisabled("%s", format(_("screenshot: {1}"), {lastShot_}).c_str());
    ImGui::End();

    ImGui::SetNextWindowPos(view->Pos);
    ImGui::SetNextWindowSize(ImVec2(panelWidth_ / s, view->Size.y - statusHeight));
    ImGui::Begin("mathsynth", nullptr,
                 kFixed);
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.45f, 1.0f), "%s  %s", info_.chapter, tr(info_.title));
    if (context_->isWindow()) languageSwitch();  // a control: offscreen images (goldens, docs) have no use for it
    ui::note(tr(info_.summary));
    if (context_->isWindow()) chapterMenu();  // a window only, like the language switch
    if (!shaders_->error().empty()) ui::warning(std::string(_("Shader error (last good program kept):")) + "\n" + shaders_->error());
    if (exercise_) exercise_->drawPanel();

    // Presets: the lecture's steps.
    const auto& presets = params_.presets();
    if (!presets.empty()) {
        ImGui::Separator();
        const char* current = preset_ >= 0 ? tr(presets[size_t(preset_)].title.c_str()) : _("(no preset)");
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::BeginCombo("##preset", current)) {
            for (int i = 0; i < int(presets.size()); ++i)
                if (ImGui::Selectable(tr(presets[size_t(i)].title.c_str()), i == preset_)) goToPreset(i);
            ImGui::EndCombo();
        }
        if (ImGui::Button((std::string(_("◀ Prev")) + "##prev").c_str())) goToPreset(preset_ < 0 ? -1 : preset_ - 1);
        ImGui::SameLine();
        if (ImGui::Button((std::string(_("Next ▶")) + "##next").c_str())) goToPreset(preset_ + 1);
        ImGui::SameLine();
        if (ImGui::Button((std::string(_("Reset")) + "##reset").c_str())) resetToPreset();
        ImGui::SameLine();
        ImGui::TextDisabled("%d / %d", preset_ + 1, int(presets.size()));
    }
    // The live mathematics first: it is what the lecture points at; the sliders follow.
    // "##id" keeps each header's open/closed state when the language changes.
    if (ImGui::CollapsingHeader((std::string(_("Mathematics")) + "##math").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) demo_->drawUi();
    if (ImGui::CollapsingHeader((std::string(_("Parameters")) + "##params").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
        for (const auto& p : params_.all())
            if (!p->isHidden() && p->groupName() != "Camera") p->drawWidget();
        ImGui::PopItemWidth();
    }
    if (ImGui::CollapsingHeader((std::string(_("Camera")) + "##camera").c_str())) {
        ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
        for (const auto& p : params_.all())
            if (p->groupName() == "Camera") p->drawWidget();
        ImGui::PopItemWidth();
        ui::note(_("Drag: orbit · right-drag: pan · wheel: zoom"));
    }
    ImGui::End();
}

// FR | EN on the title line, right-aligned: the language changes live, the next
// frame draws every string (panel, presets, window title) in it.
void App::languageSwitch() {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float w = ImGui::CalcTextSize("FR").x + ImGui::CalcTextSize("EN").x + 4.0f * style.FramePadding.x + style.ItemSpacing.x;
    const float x = ImGui::GetWindowContentRegionMax().x - w;
    ImGui::SameLine();
    if (ImGui::GetCursorPosX() > x) ImGui::NewLine();  // a long title: the switch goes below it
    ImGui::SetCursorPosX(x);
    for (const i18n::Language lang : {i18n::Language::French, i18n::Language::English}) {
        const bool on = i18n::current() == lang;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, style.Colors[ImGuiCol_ButtonActive]);
        if (ImGui::SmallButton(lang == i18n::Language::French ? "FR" : "EN")) setLanguage(lang);
        if (on) ImGui::PopStyleColor();
        if (lang == i18n::Language::French) ImGui::SameLine();
    }
}

void App::chapterMenu() {
    const auto& all = chapters();
    const int here = chapterIndex(info_.id);
    if (all.empty() || here < 0) return;
    auto label = [](const ChapterInfo& c) { return std::string(c.chapter) + "  " + tr(c.title); };
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##chapter", (std::string(_("Chapter")) + "  " + label(all[size_t(here)])).c_str())) {
        for (int i = 0; i < int(all.size()); ++i) {
            const bool present = !chapterBinary(all[size_t(i)].id).empty();
            if (ImGui::Selectable(label(all[size_t(i)]).c_str(), i == here, present ? 0 : ImGuiSelectableFlags_Disabled) && i != here)
                switchChapter(i);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(all[size_t(i)].summary));
        }
        ImGui::EndCombo();
    }
}

void App::switchChapter(int index) {
    const auto& all = chapters();
    if (index < 0 || index >= int(all.size()) || index == chapterIndex(info_.id)) return;  // no wrap: the course has ends
    const std::string path = chapterBinary(all[size_t(index)].id);
    if (path.empty()) {
        std::fprintf(stderr, "%s: %s\n", info_.id,
                     format(_("note: chapter {1} is not built beside this one ({2}); staying here"), {all[size_t(index)].id, binaryDir()}).c_str());
        return;
    }
    // The next chapter opens as this one is: where the window stands, its size, full screen on
    // its monitor, the UI scale, the language, lecture mode and the panel's F1 state.
    ExecRequest r{path, {}};
    auto add = [&r](std::initializer_list<std::string> a) { r.args.insert(r.args.end(), a); };
    const glm::ivec2 size = context_->windowedSize();
    add({"--size", std::to_string(size.x) + "x" + std::to_string(size.y)});
    if (const auto pos = context_->windowedPos()) add({"--window-pos", std::to_string(pos->x) + "," + std::to_string(pos->y)});
    if (context_->fullscreen()) {
        add({"--fullscreen"});
        if (context_->monitorNumber() > 0) add({"--monitor", std::to_string(context_->monitorNumber())});
    }
    if (opt_.uiScale > 0.0f) {
        char scale[32];
        std::snprintf(scale, sizeof scale, "%.3f", double(opt_.uiScale));  // the strict number grammar reads it back
        add({"--ui-scale", scale});
    }
    add({"--lang", i18n::code(i18n::current())});
    if (lecture_) add({"--lecture"});
    if (!showPanel_) add({"--panel-hidden"});
    if (opt_.noUi) add({"--no-ui"});
    if (opt_.noTransitions) add({"--no-transitions"});
    if (!opt_.shaderDir.empty()) add({"--shader-dir", opt_.shaderDir});
    if (opt_.verbose) add({"--verbose"});
    if (opt_.glDebug) add({"--gl-debug"});
    execRequest_ = r;
    glfwSetWindowShouldClose(static_cast<GLFWwindow*>(context_->nativeWindow()), GLFW_TRUE);
}

// Lecture mode: the step's title and caption, large, in a band at the bottom of the scene, with
// the step number ("3 / 7"); before the first step, the chapter's title and summary.
void App::drawLecture() {
    ImFont* font = ui_->captionFont();
    if (!font) return;
    const float s = ImGui::GetIO().DisplayFramebufferScale.x;
    const ImGuiViewport* view = ImGui::GetMainViewport();
    const float left = view->Pos.x + panelWidth_ / s, width = view->Size.x - panelWidth_ / s;
    const float titleSize = ui::UiLayer::kCaptionFontPx * ui_->scale(), captionSize = 0.8f * titleSize;
    const float margin = 0.5f * titleSize, pad = 0.45f * titleSize;
    const auto& presets = params_.presets();
    const Preset* step = preset_ >= 0 ? &presets[size_t(preset_)] : nullptr;
    const std::string title = step ? tr(step->title) : std::string(info_.chapter) + "  " + tr(info_.title);
    const std::string caption = step ? (step->caption.empty() ? "" : tr(step->caption)) : tr(info_.summary);
    const std::string number = (step ? std::to_string(preset_ + 1) : std::string("–")) + " / " + std::to_string(presets.size());
    const float numberWidth = font->CalcTextSizeA(titleSize, FLT_MAX, 0.0f, number.c_str()).x;
    const float wrap = std::max(40.0f, width - 2.0f * (margin + pad));
    const ImVec2 titleExtent = font->CalcTextSizeA(titleSize, FLT_MAX, wrap - numberWidth - pad, title.c_str());
    const ImVec2 captionExtent = caption.empty() ? ImVec2(0, 0) : font->CalcTextSizeA(captionSize, FLT_MAX, wrap, caption.c_str());
    const float height = titleExtent.y + (caption.empty() ? 0.0f : 0.35f * titleSize + captionExtent.y) + 2.0f * pad;
    const ImVec2 a(left + margin, view->Pos.y + view->Size.y - margin - height);
    const ImVec2 b(left + width - margin, view->Pos.y + view->Size.y - margin);
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    draw->AddRectFilled(a, b, IM_COL32(0, 0, 0, 200), 0.25f * titleSize);
    const ImVec2 text(a.x + pad, a.y + pad);
    draw->AddText(font, titleSize, text, IM_COL32(255, 217, 115, 255), title.c_str(), nullptr, wrap - numberWidth - pad);
    draw->AddText(font, titleSize, ImVec2(b.x - pad - numberWidth, text.y), IM_COL32(190, 190, 190, 255), number.c_str());
    if (!caption.empty())
        draw->AddText(font, captionSize, ImVec2(text.x, text.y + titleExtent.y + 0.35f * titleSize), IM_COL32(245, 245, 245, 255),
                      caption.c_str(), nullptr, wrap);
}

void App::setLanguage(i18n::Language lang) {
    i18n::select(lang);
    context_->setTitle(windowTitle());
}

// --exercise's Difference view: the scene drawn with the reference, then with the student's
// code, each into its own framebuffer; the picture is |mine − reference| × 4, per channel.
void App::drawExerciseDifference(glm::ivec2 fb) {
    const glm::ivec4 vp = frame_.viewport;
    if (!diffTarget_[0] || diffTarget_[0]->size() != fb)
        for (auto& t : diffTarget_) t = std::make_unique<gl::Framebuffer>(fb);
    std::vector<std::uint8_t> pixels[2];
    const exercise::View passes[2] = {exercise::View::Reference, exercise::View::Mine};
    for (int i = 0; i < 2; ++i) {
        exercise_->usePass(passes[i]);
        shaders_->reloadChanged();  // the GLSL exercise's include changes between the passes
        diffTarget_[i]->bind();
        glViewport(0, 0, fb.x, fb.y);
        glClearColor(0.11f, 0.12f, 0.14f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl::resetState();  // the same state as a plain frame's render
        glViewport(vp.x, vp.y, vp.z, vp.w);
        demo_->render(frame_);
        if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, fb);
        pixels[i].resize(std::size_t(vp.z) * vp.w * 4);
        glReadPixels(vp.x, vp.y, vp.z, vp.w, GL_RGBA, GL_UNSIGNED_BYTE, pixels[i].data());
    }
    exercise_->usePass(exercise::View::Mine);
    gizmos_->screenLabels().clear();  // drawn twice; the difference has no labels
    for (std::size_t i = 0; i < pixels[0].size(); ++i)
        pixels[0][i] = (i % 4 == 3) ? 255 : std::uint8_t(std::min(255, 4 * std::abs(int(pixels[1][i]) - int(pixels[0][i]))));
    // Into the first target's scene area, then copied into the real target.
    diffTarget_[0]->bind();
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, vp.z, vp.w, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels[0].data());
    GLuint readFbo = 0;
    glGenFramebuffers(1, &readFbo);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, readFbo);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    if (target_) target_->bind();
    else glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, readFbo);
    glBlitFramebuffer(0, 0, vp.z, vp.w, vp.x, vp.y, vp.x + vp.z, vp.y + vp.w, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glDeleteFramebuffers(1, &readFbo);
    glDeleteTextures(1, &tex);
    if (target_) target_->bind();
    else glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void App::frameStep(float dt, bool draw) {
    const glm::ivec2 fb = context_->framebufferSize();
    const bool panel = !opt_.noUi && showPanel_;
    const float uiScale = ui_->scale();
    panelWidth_ = panel ? std::min(float(fb.x) * 0.42f, 430.0f * uiScale * ImGui::GetIO().DisplayFramebufferScale.x) : 0.0f;
    const int px = int(panelWidth_);
    frame_.framebuffer = fb;
    frame_.viewport = glm::ivec4(px, 0, std::max(1, fb.x - px), std::max(1, fb.y));
    frame_.aspect = float(frame_.viewport.z) / float(frame_.viewport.w);

    ui_->newFrame(dt, fb);
    if (context_->isWindow()) handleInput();
    frame_.camera = demo_->camera;
    if (blank_) {
        // Nothing but black: no scene, no panel, no caption (ImGui still runs, to read B again).
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fb.x, fb.y);
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        ui_->render(false);
        return;
    }
    frame_.view = demo_->camera.view();
    frame_.proj = demo_->camera.projection(frame_.aspect);

    if (target_) target_->bind();
    else glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb.x, fb.y);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.11f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (panel) {
        // The panel's background is a scissored clear, not an ImGui rectangle: on a
        // software renderer a textured, blended quad that size costs milliseconds.
        const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, px, fb.y);
        glClearColor(bg.x, bg.y, bg.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        const ImVec4 border = ImGui::GetStyle().Colors[ImGuiCol_Border];  // the panel's right edge
        glScissor(px - 1, 0, 1, fb.y);
        glClearColor(border.x, border.y, border.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    if (draw && exercise_ && exercise_->view() == exercise::View::Difference) {
        drawExerciseDifference(fb);
    } else if (draw) {
        // Every demo starts from the same state, whatever the UI or its last frame left on.
        gl::resetState();
        glViewport(frame_.viewport.x, frame_.viewport.y, frame_.viewport.z, frame_.viewport.w);
        demo_->render(frame_);
        if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, fb);
        measureProbe();
    }
    if (panel) drawPanel();
    if (lecture_) drawLecture();
    if (context_->isWindow()) drawSavePopup();
    ui_->drawLabels(gizmos_->screenLabels());
    gizmos_->screenLabels().clear();
    glViewport(0, 0, fb.x, fb.y);
    glDisable(GL_DEPTH_TEST);
    ui_->render(draw, panel ? "mathsynth" : nullptr, px);
}

// A click (or the cursor, ProbeSpec::followCursor) on the probed pane moves the probe there
// and switches it on; a click also goes to the demo.
void App::moveProbe(glm::ivec2 pixel) {
    ProbeState& probe = demo_->probeState_;
    const Pane pane = demo_->probePane(frame_);
    if (!probe.wanted || !pane.contains(pixel)) return;
    probe.at = pane.fractionOf(pixel);
    probe.on = true;
}

void App::click(glm::ivec2 pixel) {
    moveProbe(pixel);
    demo_->onClick(pixel, frame_);
}

// --probe X,Y: that pixel of the probed pane, measured every frame whether or not the switch is on.
void App::probeAt(glm::ivec2 pixel) {
    const Pane pane = demo_->probePane(frame_);
    const glm::ivec4& r = pane.rect;
    if (!pane.contains(pixel))
        throw UsageError(format(_("--probe {1} is outside the probed view (allowed x in [{2}, {3}], y in [{4}, {5}])"),
                                {std::to_string(pixel.x) + "," + std::to_string(pixel.y), std::to_string(r.x),
                                 std::to_string(r.x + r.z - 1), std::to_string(r.y), std::to_string(r.y + r.w - 1)}));
    demo_->probeState_.at = pane.fractionOf(pixel);
    demo_->probeState_.forced = true;
}

// After render(): the framework's one read-back of the probed pixel, turned into the demo's readout.
void App::measureProbe() {
    ProbeState& probe = demo_->probeState_;
    probe.readout.reset();
    if (!probe.measured()) return;
    probe.readout = demo_->measureProbe(readProbe(probe, demo_->probePane(frame_), frame_.framebuffer), frame_);
    if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, frame_.framebuffer);
}

void App::saveScreenshot(const std::string& path) { image::writePng(path, captureFrame(), shotMetadata()); }

image::Image App::captureFrame() const {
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
// the demo's live values under "values" (Demo::report, from the record its panel draws).
void App::writeReport(const std::string& path) {
    json::Value r = json::Value::object();
    r["demo"] = info_.id;
    r["chapter"] = info_.chapter;
    r["preset"] = preset_ >= 0 ? json::Value(params_.presets()[size_t(preset_)].name) : json::Value();
    r["time"] = clock_;
    r["framebuffer"] = frame_.framebuffer;
    r["viewport"] = glm::vec4(frame_.viewport);
    r["params"] = paramsReport(params_);
    r["camera"] = cameraReport(demo_->camera, frame_.aspect);
    if (opt_.probe) {
        json::Value& probe = r["probe"];
        probe["pixel"] = *opt_.probe;
        probe["readout"] = probeReadout_;
    }
    json::Value& values = r["values"];
    values = json::Value::object();
    demo_->report(values);
    if (!json::writeFile(path, r)) throw RuntimeError(format(_("cannot write report {1}"), {path}));
    std::printf("%s: wrote %s\n", info_.id, path.c_str());
}

void App::printBench(double startupMs, std::vector<double> ms, double cpuMsPerFrame) const {
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    const double p95 = ms[std::min(ms.size() - 1, size_t(std::ceil(0.95 * double(ms.size()))) - 1)];
    const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("%s bench: %s, %s, %dx%d, UI %s, %zu frames\n", info_.id, context_->description().c_str(),
                gl::rendererString().c_str(), opt_.size.x, opt_.size.y, opt_.noUi ? "off" : "on", ms.size());
    std::printf("  %-28s %10s\n", "measure", "value");
    std::printf("  %-28s %7.1f ms\n", "startup to first frame", startupMs);
    std::printf("  %-28s %7.2f ms\n", "frame time median", median);
    std::printf("  %-28s %7.2f ms\n", "frame time p95", p95);
    std::printf("  %-28s %7.2f ms\n", "frame time mean", mean);
    std::printf("  %-28s %7.2f ms\n", "CPU per frame, all threads", cpuMsPerFrame);
    std::printf("  %-28s %7.1f MiB\n", "peak memory (RSS)", double(usage.ru_maxrss) / 1024.0);
    for (const BenchRow& row : demo_->benchRows()) std::printf("  %-28s %7.3f %s\n", row.measure.c_str(), row.value, row.unit.c_str());
}

int App::run() {
    const auto t0 = Clock::now();
    declare();
    if (opt_.help) {
        std::fputs(usageText(info_.id, info_.title, info_.chapter, info_.summary).c_str(), stdout);
        return 0;
    }
    if (opt_.listParams) {
        listParams();
        return 0;
    }
    loadPresetsFile();
    if (opt_.listPresets) {
        listPresets();
        return 0;
    }
    readFromShot();
    applyCommandLine();
    const bool offscreenRun = requestedBackend() != "window";
    std::string shot = opt_.screenshot;
    if (shot.empty() && offscreenRun && opt_.bench == 0 && opt_.record.empty()) shot = std::string(info_.id) + ".png";
    if (!opt_.record.empty()) Recorder::check(opt_.record);
    if (opt_.quitAfter && offscreenRun) throw UsageError(_("--quit-after is for a window: allowed with --backend window, not offscreen"));
    if (!shot.empty()) checkOutputPath(shot, N_("screenshot"));
    if (!opt_.report.empty()) checkOutputPath(opt_.report, N_("report"));
    // Refused before any frame is drawn, not after the whole run.
    if (opt_.probe && !demo_->hasProbe() && !demo_->probeState_.wanted)
        throw UsageError(format(_("--probe: the {1} demo has no pixel probe: allowed only on a demo whose --help lists one; leave --probe out"), {info_.id}));
    if (opt_.probe && !offscreenRun) throw UsageError(_("--probe reads back an offscreen frame: allowed with --offscreen or --backend egl|osmesa"));
    if (opt_.backend == "osmesa" && !osmesaBuilt()) createOsMesaContext(opt_.size);  // throws its own message
    const fs::path shaderRoot = opt_.shaderDir.empty() ? envOr("MATHSYNTH_SHADER_DIR", MATHSYNTH_SHADER_DIR) : opt_.shaderDir;
    {
        std::error_code ec;
        if (!fs::is_directory(shaderRoot, ec))
            throw UsageError(format(_("shader folder not found: {1} (allowed: an existing folder for --shader-dir or MATHSYNTH_SHADER_DIR)"),
                                    {shaderRoot.string()}));
    }

    // A bad font is refused before any context exists (UiLayer reads it again, checked the same way).
    const std::string fontFile = envOr("MATHSYNTH_FONT", MATHSYNTH_FONT_FILE);
    ui::readFontFile(fontFile);

    createContext();
    if (opt_.verbose)
        std::fprintf(stderr, "%s: backend %s, GL %s, renderer %s, shaders %s\n", info_.id, context_->description().c_str(),
                     gl::versionString().c_str(), gl::rendererString().c_str(), shaderRoot.c_str());
    shaders_ = std::make_unique<gl::ShaderLibrary>(shaderRoot);
    shaders_->setStrict(opt_.glDebug);
    const float uiScale = opt_.uiScale > 0.0f ? opt_.uiScale : (context_->isWindow() ? context_->contentScale() : 1.0f);
    lecture_ = opt_.lecture;
    showPanel_ = !opt_.panelHidden;
    uiScale_ = uiScale;
    ui_ = std::make_unique<ui::UiLayer>(context_->nativeWindow(), uiScale, fontFile, context_->isWindow() || opt_.lecture);
    gizmos_ = std::make_unique<geometry::Gizmos>();
    gizmos_->init(*shaders_);
    if (!opt_.exercise.empty()) {
        exercise_ = std::make_unique<exercise::Session>(opt_.exercise, info_.id, *shaders_);
        std::printf("%s: %s\n", info_.id, exercise_->statusLine().c_str());
    }
    demo_->init();
    checkGl("start-up (shaders, meshes, UI)");

    fixedClock_ = !context_->isWindow() || opt_.time.has_value();
    // A screenshot's clock (--from) starts a window's live clock where the shot was taken.
    const std::optional<double> fromTime = fromShot_ ? fromShot_->time : std::nullopt;
    clock_ = opt_.time.value_or(fromTime.value_or(0.0));
    // Deterministic start: the demo's animation is stepped up to --time.
    if (fixedClock_ || fromTime)
        for (long i = 0, n = std::lround(clock_ / kFixedStep); i < n; ++i) demo_->update(kFixedStep);
    // The shot recorded its parameters after that animation (t of a playing slerp): they win.
    if (fromShot_) applyCommandLine();
    // A step the eye can follow needs a live clock: offscreen, --time and goldens stay instant.
    transitionsOn_ = context_->isWindow() && !fixedClock_ && !opt_.noTransitions;
    if (!opt_.record.empty()) startRecording(opt_.record);

    if (!context_->isWindow()) return runOffscreen(shot, t0);
    return runWindow(shot);
}

// Offscreen: fixed 1/60 s steps, --frames N (default 1) or --bench N timed frames; then the
// probe, the bench table, the report and the screenshot, in that order.
int App::runOffscreen(const std::string& shot, Clock::time_point t0) {
    // Settle ImGui's layout (it sizes some items on their first frame) without drawing.
    for (int i = 0; i < 2; ++i) frameStep(kFixedStep, false);
    if (opt_.probe && demo_->probeState_.wanted) probeAt(*opt_.probe);
    constexpr int kRecordFrames = 180;  // --record without --frames: a 3-second clip
    const int frames = opt_.bench > 0 ? opt_.bench + 10 : opt_.frames > 0 ? opt_.frames : recorder_ ? kRecordFrames : 1;
    std::vector<double> frameMs;
    double startupMs = 0.0, cpuStartMs = 0.0;
    for (int i = 0; i < frames; ++i) {
        if (i == 10) cpuStartMs = processCpuMs();
        const auto f0 = Clock::now();
        if (i > 0) {
            demo_->update(kFixedStep);
            clock_ += kFixedStep;
        }
        frameStep(kFixedStep, true);
        glFinish();
        checkGl("offscreen frame " + std::to_string(i + 1));
        if (recorder_) recordFrame();
        if (i == 0) startupMs = msSince(t0);
        if (opt_.bench > 0 && i >= 10) frameMs.push_back(msSince(f0));
    }
    const double cpuMsPerFrame = opt_.bench > 0 ? (processCpuMs() - cpuStartMs) / double(opt_.bench) : 0.0;
    gl::checkError("the last frame");
    if (opt_.probe) {
        gl::resetState();  // the UI has drawn since render(): the probe starts from the same state
        const ProbeReadout* measured = demo_->probeReadout();
        const std::string readout = demo_->probeState_.wanted ? (measured ? measured->text : "") : demo_->probe(*opt_.probe, frame_);
        if (readout.empty()) throw UsageError(format(_("--probe: the {1} demo has no pixel probe"), {info_.id}));
        std::printf("%s\n", readout.c_str());
        probeReadout_ = readout;
    }
    if (opt_.bench > 0) printBench(startupMs, frameMs, cpuMsPerFrame);
    if (recorder_) stopRecording();
    if (!opt_.report.empty()) writeReport(opt_.report);
    if (!shot.empty()) {
        saveScreenshot(shot);
        std::printf("%s: wrote %s (%dx%d, %s)\n", info_.id, shot.c_str(), opt_.size.x, opt_.size.y,
                    backendName(context_->backend()));
    }
    return 0;
}

int App::runWindow(const std::string& shot) {
    // Window: real time unless --time fixed it; --frames N stops after N frames.
    // Idle means idle: a frame is drawn only when something may have changed (an event,
    // an animation playing, a shader reloaded, a widget being typed into), plus a few
    // settling frames after it for ImGui; otherwise the loop sleeps in waitEvents.
    // --frames N draws every frame (the tests count on N frames coming).
    constexpr int kSettleFrames = 3;
    constexpr double kReloadCheckSec = 0.5;
    const auto start = Clock::now();
    auto last = start, lastReloadCheck = start;
    int framesToDraw = kSettleFrames;
    bool waited = false;  // slept since the last frame: its interval is not a frame time
    long framesDrawn = 0;
    // A preset step moving (or its highlight fading) and a recording are animations too.
    auto frameWanted = [&] {
        return opt_.frames > 0 || framesToDraw > 0 || demo_->animating() || transitions_.animating() || recorder_ ||
               ImGui::GetIO().WantTextInput;
    };
    while (!context_->shouldClose()) {
        if (frameWanted()) {
            context_->pollEvents();
        } else {
            double timeout = kReloadCheckSec;
            if (opt_.quitAfter) timeout = std::clamp(*opt_.quitAfter - msSince(start) / 1000.0, 0.0, timeout);
            context_->waitEvents(timeout);
            waited = true;
        }
        if (context_->takeEventCount() > 0) framesToDraw = kSettleFrames;
        if (opt_.quitAfter && msSince(start) >= *opt_.quitAfter * 1000.0) break;
        if (msSince(lastReloadCheck) >= kReloadCheckSec * 1000.0) {
            lastReloadCheck = Clock::now();
            if (exercise_ && exercise_->poll()) framesToDraw = kSettleFrames;
            const std::string before = shaders_->error();
            const std::vector<std::string> changed = shaders_->reloadChanged();
            for (const auto& f : changed) std::printf("%s: reloaded %s\n", info_.id, f.c_str());
            std::fflush(stdout);
            if (shaders_->error() != before && !shaders_->error().empty())
                std::fprintf(stderr, "%s: %s\n", info_.id, shaders_->error().c_str());
            if (!changed.empty() || shaders_->error() != before) framesToDraw = kSettleFrames;
        }
        if (!frameWanted()) continue;  // nothing changed: the picture on screen is still right

        const auto now = Clock::now();
        lastFrameMs_ = std::chrono::duration<double, std::milli>(now - last).count();
        last = now;
        if (!waited) smoothedFrameMs_ = smoothedFrameMs_ == 0.0 ? lastFrameMs_ : 0.9 * smoothedFrameMs_ + 0.1 * lastFrameMs_;
        // After a wait the clock moves by one frame, not by the time spent asleep; a recording
        // moves it by 1/60 s a frame, so that the clip plays at the speed of the lecture.
        const float dt = fixedClock_ || waited || recorder_ ? kFixedStep : float(std::min(lastFrameMs_ / 1000.0, 0.1));
        waited = false;
        if (framesDrawn > 0) {
            const bool stepping = transitions_.moving();
            transitions_.advance(dt);  // a preset step moves on, its highlight fades
            if (stepping && transitionFrames_ >= 0) {
                ++transitionFrames_;
                if (!transitions_.moving()) reportTransition(true);
            }
            demo_->update(dt);
            clock_ += dt;
        }
        frameStep(dt, true);
        framesToDraw = std::max(0, framesToDraw - 1);
        ++framesDrawn;
        checkGl("window frame " + std::to_string(framesDrawn));
        if (recorder_) {
            recordFrame();  // before the indicator: the clip does not show it
            drawRecordingIndicator();
        }
        const bool lastFrame = opt_.frames > 0 && framesDrawn >= opt_.frames;
        if (lastFrame && !shot.empty()) {
            saveScreenshot(shot);  // from the default framebuffer's back buffer, before the swap
            std::printf("%s: wrote %s (window)\n", info_.id, shot.c_str());
        }
        context_->swapBuffers();
        if (lastFrame) break;
    }
    if (recorder_) stopRecording();
    if (opt_.quitAfter) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.1f", msSince(start) / 1000.0);
        std::printf("%s\n", format(_("{1}: quit after {2} s: {3} frames drawn"),
                                    {info_.id, seconds, std::to_string(framesDrawn)}).c_str());
    }
    if (!opt_.report.empty()) writeReport(opt_.report);  // the state the window was left in
    return 0;
}

void App::loadPresetsFile() {
    presetsPath_ = opt_.presetsFile.empty() ? defaultPresetsPath(info_.id) : opt_.presetsFile;
    std::error_code ec;
    if (presetsPath_.empty() || !fs::exists(presetsPath_, ec)) {
        if (opt_.presetsFile.empty()) return;  // no default file yet: Ctrl+S creates it
        if (requestedBackend() != "window")
            throw UsageError(format(_("presets file {1} does not exist: allowed an existing file (Ctrl+S in a window creates it)"), {presetsPath_}));
        std::fprintf(stderr, "%s: %s\n", info_.id,
                     format(_("note: presets file {1} does not exist yet; Ctrl+S will create it"), {presetsPath_}).c_str());
        return;
    }
    for (auto& p : readPresetsFile(presetsPath_, params_)) params_.addPreset(p.name, p.title, p.values);
    if (opt_.verbose) std::fprintf(stderr, "%s: presets from %s\n", info_.id, presetsPath_.c_str());
}

void App::readFromShot() {
    if (opt_.from.empty()) return;
    fromShot_ = readShotState(opt_.from, info_.id);
    if (opt_.lang.empty())
        if (const auto lang = i18n::parse(fromShot_->language)) i18n::select(*lang);
    if (!opt_.sizeGiven && fromShot_->size.x >= 16 && fromShot_->size.y >= 16) opt_.size = fromShot_->size;
    if (fromShot_->noUi) opt_.noUi = true;
    if (opt_.uiScale <= 0.0f && fromShot_->uiScale) opt_.uiScale = *fromShot_->uiScale;
    // Offscreen the clock is fixed: the shot's time is --time's default.
    if (!opt_.time && requestedBackend() != "window") opt_.time = fromShot_->time;
}

void App::applyFromShot() {
    params_.resetAll();
    for (const auto& [name, value] : fromShot_->params) {
        try {
            params_.get(name).restoreFromString(value);  // a recorded state, not an edit: no onChange
        } catch (const UsageError& e) {
            throw UsageError(format(_("--from {1}: {2}"), {opt_.from, e.what()}));
        }
    }
    if (fromShot_->preset.empty()) return;
    preset_ = params_.presetIndex(fromShot_->preset);
    if (preset_ < 0)
        throw UsageError(format(_("--from {1}: its preset '{2}' is not one of this demo's presets: allowed a built-in preset, or a teacher's own with --presets FILE"),
                                {opt_.from, fromShot_->preset}));
}

void App::drawSavePopup() {
    constexpr const char* kId = "###save-preset";
    if (openSavePopup_) {
        ImGui::OpenPopup(kId);
        openSavePopup_ = false;
        focusSaveName_ = true;
    }
    const ImGuiViewport* view = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(view->Pos.x + view->Size.x * 0.5f, view->Pos.y + view->Size.y * 0.5f), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    savePopupShown_ = ImGui::BeginPopupModal((std::string(_("Save as a preset")) + kId).c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    const int key = std::exchange(saveKey_, 0);
    if (!savePopupShown_) return;
    ImGui::TextUnformatted(format(_("Into {1}"), {presetsPath_.empty() ? std::string("?") : presetsPath_}).c_str());
    if (focusSaveName_) ImGui::SetKeyboardFocusHere();
    focusSaveName_ = false;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 16.0f);
    const bool enter = ImGui::InputText(_("name"), saveName_, sizeof saveName_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (!saveError_.empty()) ui::warning(saveError_);
    const bool save = ImGui::Button((std::string(_("Save")) + "##save").c_str()) || enter || key == GLFW_KEY_ENTER;
    ImGui::SameLine();
    if (ImGui::Button((std::string(_("Cancel")) + "##cancel").c_str()) || key == GLFW_KEY_ESCAPE) ImGui::CloseCurrentPopup();
    if (save) {
        const std::string name = saveName_;
        saveError_ = presetNameProblem(name, params_.presets());
        if (saveError_.empty() && presetsPath_.empty()) saveError_ = _("no presets file: set HOME or XDG_CONFIG_HOME, or give --presets FILE");
        if (saveError_.empty()) {
            const Preset preset{name, name, currentValues(params_), ""};
            try {
                appendPreset(presetsPath_, info_.id, preset);
                params_.addPreset(preset.name, preset.title, preset.values);
                preset_ = int(params_.presets().size()) - 1;
                context_->setTitle(windowTitle());
                std::printf("%s: %s\n", info_.id, format(_("saved preset '{1}' into {2}"), {name, presetsPath_}).c_str());
                std::fflush(stdout);
                ImGui::CloseCurrentPopup();
            } catch (const RuntimeError& e) {
                saveError_ = e.what();
            }
        }
    }
    ImGui::EndPopup();
}

void App::startRecording(const std::string& path) {
    recorder_ = std::make_unique<Recorder>(path, context_->framebufferSize());
    if (context_->isWindow()) {
        context_->setTitle(windowTitle());
        std::printf("%s: %s\n", info_.id, format(_("recording {1} (F9 stops)"), {fs::absolute(path).string()}).c_str());
        std::fflush(stdout);
    }
}

void App::recordFrame() {
    try {
        recorder_->add(captureFrame(), shotMetadata());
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
        r->close();
    } catch (const RuntimeError& e) {
        if (!context_->isWindow()) throw;
        std::fprintf(stderr, "%s: %s\n", info_.id, format(_("error: {1}"), {e.what()}).c_str());
        return;
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f", double(r->frames()) / Recorder::kFps);
    std::printf("%s: %s\n", info_.id,
                format(_("wrote {1} ({2} frames, {3} s)"), {r->path(), std::to_string(r->frames()), seconds}).c_str());
    std::fflush(stdout);
}

// A red square in the scene's top-right corner while F9 records (drawn after the frame
// was captured: the clip does not show it).
void App::drawRecordingIndicator() {
    const glm::ivec2 fb = context_->framebufferSize();
    const int side = std::max(8, int(18.0f * uiScale_ * ImGui::GetIO().DisplayFramebufferScale.x));
    glEnable(GL_SCISSOR_TEST);
    glScissor(fb.x - 2 * side, fb.y - 2 * side, side, side);
    glClearColor(0.9f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

// Demo's protected helpers.
gl::Program& Demo::loadProgram(const std::string& vert, const std::string& frag, const std::string& defines) {
    return app_->loadProgram(vert, frag, defines);
}
geometry::Gizmos& Demo::gizmos() { return app_->gizmos(); }
const Frame& Demo::frame() const { return app_->frame(); }
void Demo::goToPreset(const std::string& name) { app_->goToPresetNamed(name); }
bool Demo::windowed() const { return app_->windowed(); }

int runDemo(std::unique_ptr<Demo> demo, const DemoInfo& info, int argc, char** argv) {
    try {
        // The language first, so that even a bad flag is reported in it.
        const std::string lang = languageArgument(argc, argv);
        const std::optional<i18n::Language> chosen = i18n::parse(lang);
        i18n::init(chosen.value_or(i18n::fromEnvironment()), envOr("MATHSYNTH_LOCALE_DIR", MATHSYNTH_LOCALE_DIR));
        if (!lang.empty() && !chosen) throw UsageError(format(_("unknown language '{1}' for --lang: allowed fr|en"), {lang}));
        std::optional<ExecRequest> next;
        int rc = 0;
        {
            App app(std::move(demo), info, parseOptions(argc, argv));
            rc = app.run();
            next = app.execRequest();
        }  // the window and its context are gone before the next chapter opens its own
        if (!next) return rc;
        std::fflush(stdout);
        const std::string why = execNow(*next);
        throw RuntimeError(format(_("cannot start {1}: {2}"), {next->path, why}));
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s\n", info.id, format(_("error: {1}"), {e.what()}).c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", info.id, format(_("error: {1}"), {e.what()}).c_str());
        return 1;
    }
}

}  // namespace ms
