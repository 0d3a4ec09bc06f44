// The App: the state of one run of a demo, shared by the files that each do one part of
// its job (app/run.cpp starts it; offscreen_loop / window_loop run it; frame_step draws a
// frame; input, panel, chapter_switch, preset_steps, outputs are what a frame may do).
// Private to common/app: a demo sees only demo.hpp.
#pragma once

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/chapters.hpp"
#include "app/demo.hpp"
#include "app/exercise_hook.hpp"
#include "app/frame_readout.hpp"
#include "app/options.hpp"
#include "app/params.hpp"
#include "app/recorder.hpp"
#include "app/shot_state.hpp"
#include "app/transitions.hpp"
#include "core/language.hpp"
#include "core/theme.hpp"
#include "math/course.hpp"
#include "gl/debug_output.hpp"
#include "gl/framebuffer.hpp"
#include "gl/gizmos.hpp"
#include "gl/program.hpp"
#include "image/image.hpp"
#include "platform/context.hpp"
#include "ui/ui_layer.hpp"

namespace ms {

class App : public DemoHost {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr float kFixedStep = 1.0f / 60.0f;  // the fixed clock's step (offscreen, --time, recordings)
    static double msSince(Clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }

    App(std::unique_ptr<Demo> demo, const DemoInfo& info, Options opt, ExerciseOpener openExercise)
        : demo_(std::move(demo)), info_(info), opt_(std::move(opt)), openExercise_(openExercise) {
        demo_->host_ = this;
    }
    ~App() {
        // GL objects die while their context is current: demo first, context last.
        recorder_.reset();
        exercise_.reset();  // its views may hold programs' overrides: before the shaders
        demo_.reset();
        gizmos_.reset();
        ui_.reset();
        shaders_.reset();
        target_.reset();
        glDebug_.reset();
        context_.reset();
    }

    int run();
    // The host (runHosted, app/host.cpp): every chapter's entry, so that the chapter switch
    // replaces the demo inside this window and GL context instead of exec'ing a program.
    // Offscreen, `tour` (ids, "ID@PRESET" to step to a preset there) is switched through after
    // the first frame, each picture written into `tourDir` ("" : none), each switch timed.
    // `then` (an id, or ""): switched to before the first frame is shown, as the chapter switch
    // does (a standalone program's switch opens the host on its own chapter, then this one, so
    // that a chapter which cannot open leaves the one that was shown).
    void host(const std::vector<DemoEntry>& entries, std::vector<std::string> tour, std::string tourDir,
              const std::string& then) {
        hosted_ = &entries;
        tour_ = std::move(tour);
        tourDir_ = std::move(tourDir);
        if (!then.empty()) pendingChapter_ = chapterIndex(then);
    }
    // Set when the user chose another chapter: runDemo execs it once this App is gone.
    const std::optional<ExecRequest>& execRequest() const { return execRequest_; }

    // For Demo's protected helpers.
    gl::Program& loadProgram(const std::string& vert, const std::string& frag, const std::string& defines) override {
        auto path = [&](const std::string& p) {
            return p.find('/') == std::string::npos ? std::string(info_.shaderDir) + "/" + p : p;
        };
        return shaders_->load(path(vert), path(frag), defines);
    }
    gl::Gizmos& gizmos() override { return *gizmos_; }
    const Frame& frame() const override { return frame_; }
    bool windowed() const override { return context_ && context_->isWindow(); }
    void goToPresetNamed(const std::string& name) override;
    // A panel control's action (app/record.hpp): its preset, as PageDown would go there, or its
    // values written as one change. Throws UsageError (nothing changed) for a bad name or value.
    void applyAction(const panel::Action& action) { ms::applyAction(*this, params_, action); }
    // An error the run survives (a typo in a presets file the command line did not name, a
    // chapter that cannot open): one line on stderr now, and a banner over the scene (window,
    // and offscreen screenshots) until the teacher dismisses it; --report lists it.
    void showError(const std::string& message);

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
    // A window's frame onto the screen (window_loop.cpp): where only parts of the panel's column
    // changed, those and the scene alone; else the whole back buffer.
    void present();
    // The UI scale this frame wants: --ui-scale or Ctrl+= / Ctrl+- when given; else, full screen
    // or in lecture mode, the automatic scale of the screen's height (ui/ui_scale.hpp); else the
    // monitor's content scale (1 offscreen). applyUiScale rebuilds the UI when it changed.
    float wantedUiScale() const;
    void applyUiScale();
    // Ctrl+= (+1), Ctrl+- (-1), Ctrl+0 (0: back to the automatic scale).
    void stepUiScale(int direction);
    static float itemsPastRightEdge();
    // Demo::paramsChanged() once per change since the last call (app/demo.hpp).
    void deriveDemoState() { ms::deriveDemoState(*demo_, params_, frame_.viewport, derivedSeen_); }
    // The demo's panel record, filled again from its derived state (panel and --report).
    void describeDemo() {
        record_.clear();
        demo_->describe(record_);
    }
    void handleInput();
    void drawPanel();
    void chapterMenu();
    void drawLecture();
    void drawNotices();  // showError's banners (app/notices.cpp)
    // Ctrl+PageDown / Ctrl+PageUp and the chapter menu: hosted, `index` replaces the demo at the
    // start of the next frame (openChapter); standalone, close this window, then become the host.
    void switchChapter(int index);
    // Hosted: the demo of chapter `index` in place of the current one (the current one's state
    // remembered for when it comes back). False, with showError, when it cannot open: the
    // current chapter is then back as it was.
    bool openChapter(int index);
    const DemoEntry* hostedEntry(const std::string& id) const;
    struct ChapterMemory;
    void bringUp(const DemoEntry& entry, const ChapterMemory* memory);
    void remember(ChapterMemory& memory);
    int runTour();
    void languageSwitch();
    void setLanguage(i18n::Language lang);
    // --theme, F3: the UI's, the gizmos' and the frame's colours.
    void setTheme(theme::Id id);
    void goToPreset(int index);
    void resetToPreset();
    // The two loops run() hands over to, after the checks and the start-up they share.
    int runOffscreen(const std::string& shot, Clock::time_point t0);
    int runWindow(const std::string& shot);
    void saveScreenshot(const std::string& path);
    // F12: STEM.png, or STEM-2.png, STEM-3.png... when taken (never overwrites); the path written.
    std::string saveNewScreenshot(const std::string& stem);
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
    // `drawn`: the frame just drawn joins the clip; else the clip only keeps pace with the clock.
    void recordFrame(bool drawn = true);
    double recordingSeconds() const;
    void drawRecordingIndicator();
    void reportTransition(bool finished);
    void startStep(const Transitions::Snapshot& before);
    void printBench(double startupMs, std::vector<double> frameMs, double cpuMsPerFrame) const;
    void click(glm::ivec2 pixel);
    void moveProbe(glm::ivec2 pixel);
    void probeAt(glm::ivec2 pixel);
    void measureProbe();
    std::string windowTitle() const {
        std::string t =
            std::string(recorder_ ? "● REC — " : "") + "mathsynth " + info_.chapter + " — " + i18n::tr(info_.title);
        if (preset_ >= 0) t += " — " + i18n::tr(params_.presets()[size_t(preset_)].title);
        return t;
    }

    std::unique_ptr<Demo> demo_;
    DemoInfo info_;
    Options opt_;
    Params params_;
    int preset_ = -1;
    DerivedSeen derivedSeen_;  // what the demo last derived its state from (deriveDemoState)
    std::unique_ptr<GlContext> context_;
    std::unique_ptr<gl::DebugOutput> glDebug_;  // --gl-debug
    std::unique_ptr<gl::Framebuffer> target_;  // offscreen only
    std::unique_ptr<gl::ShaderLibrary> shaders_;
    ExerciseOpener openExercise_ = nullptr;    // from MATHSYNTH_DEMO: the exercise session, above the framework
    std::unique_ptr<ExerciseHook> exercise_;  // --exercise NAME
    std::unique_ptr<gl::Framebuffer> diffTarget_[2];  // its Difference view: reference, mine
    void drawExerciseDifference(glm::ivec2 fb);
    std::unique_ptr<gl::Gizmos> gizmos_;
    std::unique_ptr<ui::UiLayer> ui_;
    Frame frame_;
    double clock_ = 0.0;
    bool fixedClock_ = false;
    bool showPanel_ = true;
    bool blank_ = false;    // B or '.': a black screen, as slide software does
    bool lecture_ = false;  // L or --lecture: the step's title and caption, large
    theme::Id theme_ = theme::Id::Dark;  // --theme, a --from shot's, F3
    std::optional<ExecRequest> execRequest_;
    // The host's state (app/chapter_switch.cpp, app/host.cpp).
    const std::vector<DemoEntry>* hosted_ = nullptr;
    std::optional<int> pendingChapter_;  // chosen during a frame, opened before the next one
    // What a chapter left when the switch took it away: its parameters, its preset, its panel's
    // ImGui state (tree nodes, scroll), restored when it comes back.
    struct UiMemory;
    struct ChapterMemory {
        PresetValues values;
        std::string preset;
        std::shared_ptr<UiMemory> ui;
    };
    std::map<std::string, ChapterMemory> memory_;
    std::vector<std::string> tour_;
    std::string tourDir_;
    float panelWidth_ = 0.0f;
    double lastFrameMs_ = 0.0;
    FrameReadout frameReadout_;  // the status line's frame time (window_loop.cpp)
    bool screenShowsColumn_ = false;           // the screen's column is the panel cache's alone (present())
    long framesWhole_ = 0, framesInPart_ = 0;  // frames present() showed whole, and in parts (--verbose)
    std::string lastShot_;  // the last F12 screenshot, shown in the status strip
    bool dragging_ = false;
    glm::vec2 pressPos_{0.0f};
    std::string probeReadout_;  // --probe's text, for the report
    panel::Record record_;      // the demo's live mathematics (Demo::describe), drawn and reported
    std::string panelText_;     // the last panel's text as ImGui drew it, for the report (panel_text)
    // Preset steps (app/transitions): on in a window with a live clock, unless --no-transitions.
    Transitions transitions_;
    bool transitionsOn_ = false;
    int transitionFrames_ = -1;  // frames of the running transition, for --verbose; -1: none
    std::unique_ptr<Recorder> recorder_;  // --record, F9
    Clock::time_point recordStart_;       // ...when it began (a window's clip is real time)
    double recordClock0_ = 0.0;           // ...and the clock then (offscreen, the clip counts its steps)
    std::string presetsPath_;
    std::optional<ShotState> fromShot_;  // --from
    float uiScale_ = 1.0f;      // the scale the UI is built for now
    float capPerPx_ = 0.0f;     // the UI font's capital height at 1 px (ui/font_file.hpp)
    float panelOverflowPx_ = 0.0f;  // how far the panel's widest item ran past its right edge (0: none)
    bool openSavePopup_ = false, focusSaveName_ = false, savePopupShown_ = false;
    int saveKey_ = 0;  // Enter or Esc pressed while the popup showed
    char saveName_[64] = {};
    std::string saveError_;
    std::vector<std::string> notices_;  // showError's messages not dismissed yet
};

}  // namespace ms
