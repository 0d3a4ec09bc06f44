// App::run: from the command line to the first frame (flags checked, context, shaders, UI,
// the demo's init, the clock), then one of the two loops; and runDemo, main()'s body, the one
// place where errors become exit codes.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "app/app.hpp"
#include "app/preset_file.hpp"
#include "app/report.hpp"
#include "core/errors.hpp"
#include "gl/state.hpp"
#include "ui/font_file.hpp"
#include "core/config.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;
using ms::i18n::tr;

namespace ms {

namespace {
std::string envOr(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v && *v ? v : fallback;
}
}  // namespace

void App::declare() { declareDemo(*demo_, params_, info_); }

namespace {
// Rows of cells as columns: each column as wide as its widest cell (by displayWidth, not bytes:
// "défaut" is one column shorter than its bytes), at least its `minWidth`, then one space; the
// last column unpadded.
void printColumns(const std::vector<std::vector<std::string>>& rows, std::vector<std::size_t> widths) {
    for (const auto& row : rows)
        for (std::size_t c = 0; c + 1 < row.size() && c < widths.size(); ++c)
            widths[c] = std::max(widths[c], i18n::displayWidth(row[c]));
    for (const auto& row : rows) {
        std::string line;
        for (std::size_t c = 0; c < row.size(); ++c)
            line += c + 1 < row.size() ? i18n::padRight(row[c], widths[c]) + " " : row[c];
        std::printf("%s\n", line.c_str());
    }
}
}  // namespace

void App::listParams() const {
    std::vector<std::vector<std::string>> rows = {{_("NAME"), _("TYPE"), _("DEFAULT"), _("ALLOWED"), _("DESCRIPTION")}};
    for (const auto& p : params_.all())
        rows.push_back(
            {p->name(), paramTypeName(p->type()), p->defaultString(), p->rangeString(), paramDescription(*p)});
    printColumns(rows, {22, 6, 16, 28});
}

void App::listPresets() const {
    // One line a preset: NAME, its title, then a tab and its caption (what lecture mode shows);
    // the name stays the first word, as the goldens and ./run docs read it.
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : params_.presets()) {
        rows.push_back({p.name, tr(p.title)});
        if (!p.caption.empty()) rows.back().back() += "\t" + tr(p.caption);
    }
    printColumns(rows, {24});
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
            std::fprintf(stderr, "%s: %s\n", info_.id,
                         format(_("note: egl unavailable ({1}); falling back to osmesa"), {e.what()}).c_str());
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

int App::run() {
    const auto t0 = Clock::now();
    declare();
    if (opt_.help) {
        // Installed, the program is mathsynth-ID (cmake/Install.cmake): its usage line says so.
        const std::string program = config::installed() ? "mathsynth-" + std::string(info_.id) : std::string(info_.id);
        std::fputs(usageText(program.c_str(), info_.title, info_.chapter, info_.summary).c_str(), stdout);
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
    // ./ID.png only for a plain offscreen run, which asks for nothing else: a run that asked for a
    // report, a probe, a clip or a bench writes what it asked for and nothing beside it.
    if (shot.empty() && offscreenRun && opt_.bench == 0 && opt_.record.empty() && opt_.report.empty() && !opt_.probe)
        shot = std::string(info_.id) + ".png";
    if (!tour_.empty()) {
        if (!offscreenRun)
            throw UsageError(_("--tour switches chapters offscreen: allowed with --offscreen or --backend egl|osmesa"));
        shot.clear();  // its pictures go to --tour-dir
        if (!tourDir_.empty()) checkOutputPath(tourDir_ + "/00.png", N_("screenshot"));
    }
    if (!opt_.record.empty()) Recorder::check(opt_.record);
    if (opt_.quitAfter && offscreenRun)
        throw UsageError(_("--quit-after is for a window: allowed with --backend window, not offscreen"));
    if (!shot.empty()) checkOutputPath(shot, N_("screenshot"));
    if (!opt_.report.empty()) checkOutputPath(opt_.report, N_("report"));
    // Refused before any frame is drawn, not after the whole run.
    if (opt_.probe && !demo_->probeState_.wanted)
        throw UsageError(format(_("--probe: the {1} demo has no pixel probe: allowed only on a demo whose --help lists "
                                  "one; leave --probe out"),
                                {info_.id}));
    if (opt_.probe && !offscreenRun)
        throw UsageError(_("--probe reads back an offscreen frame: allowed with --offscreen or --backend egl|osmesa"));
    if (opt_.backend == "osmesa" && !osmesaBuilt()) createOsMesaContext(opt_.size);  // throws its own message
    const fs::path shaderRoot =
        opt_.shaderDir.empty() ? envOr("MATHSYNTH_SHADER_DIR", MATHSYNTH_SHADER_DIR) : opt_.shaderDir;
    {
        std::error_code ec;
        if (!fs::is_directory(shaderRoot, ec))
            throw UsageError(format(_("shader folder not found: {1} (allowed: an existing folder for --shader-dir or "
                                      "MATHSYNTH_SHADER_DIR)"),
                                    {shaderRoot.string()}));
    }

    // A bad font is refused before any context exists (UiLayer reads it again, checked the same way).
    const std::string fontFile = envOr("MATHSYNTH_FONT", MATHSYNTH_FONT_FILE);
    capPerPx_ = ui::capHeightPerPx(ui::readFontFile(fontFile));

    createContext();
    if (opt_.verbose)
        std::fprintf(stderr, "%s: backend %s, GL %s, renderer %s, shaders %s\n", info_.id,
                     context_->description().c_str(), gl::versionString().c_str(), gl::rendererString().c_str(),
                     shaderRoot.c_str());
    shaders_ = std::make_unique<gl::ShaderLibrary>(shaderRoot);
    shaders_->setStrict(opt_.glDebug);
    shaders_->setVerbose(opt_.verbose);
    lecture_ = opt_.lecture;
    showPanel_ = !opt_.panelHidden;
    uiScale_ = wantedUiScale();
    // The caption font: a window's captions and banners, offscreen only when a caption or a
    // banner is drawn (the goldens' atlas stays as it was).
    ui_ = std::make_unique<ui::UiLayer>(context_->nativeWindow(), uiScale_, fontFile,
                                        context_->isWindow() || opt_.lecture || !notices_.empty());
    gizmos_ = std::make_unique<gl::Gizmos>();
    gizmos_->init(*shaders_);
    setTheme(*theme::parse(!opt_.theme.empty()                      ? opt_.theme
                           : fromShot_ && !fromShot_->theme.empty() ? fromShot_->theme
                                                                    : "dark"));
    if (!opt_.exerciseImpl.empty() && opt_.exercise.empty())
        throw UsageError(_("--exercise-impl needs --exercise NAME (the exercise whose implementation it names)"));
    if (!opt_.exercise.empty()) {
        if (!openExercise_) throw UsageError(_("--exercise: this program has no exercise session"));
        exercise_ = openExercise_({opt_.exercise, opt_.exerciseImpl, info_.id, shaders_.get()});
        std::printf("%s: %s\n", info_.id, exercise_->statusLine().c_str());
        // The exercise opens on the preset where its function shapes the picture, unless the
        // command line chose one (--preset, --from); --set still wins over it.
        const std::string preset = exercise_->preset();
        if (opt_.preset.empty() && !fromShot_ && !preset.empty()) {
            params_.applyPreset(preset);
            preset_ = params_.presetIndex(preset);
            params_.setAssignments(opt_.sets);
        }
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

    if (!context_->isWindow() && pendingChapter_) {  // the host's --then, offscreen: at once
        openChapter(*pendingChapter_);
        pendingChapter_.reset();
        if (opt_.screenshot.empty() && !shot.empty()) shot = std::string(info_.id) + ".png";
    }
    if (!context_->isWindow()) return tour_.empty() ? runOffscreen(shot, t0) : runTour();
    return runWindow(shot);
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
        throw UsageError(format(_("--from {1}: its preset '{2}' is not one of this demo's presets: allowed a built-in "
                                  "preset, or a teacher's own with --presets FILE"),
                                {opt_.from, fromShot_->preset}));
}

namespace {

// What the host adds to a demo's command line (taken out of argv before the demo's flags are read).
struct HostFlags {
    std::string chapter;                // --chapter ID: the chapter it opens on
    std::vector<std::string> tour;      // --tour ID,ID@PRESET,... (offscreen)
    std::string tourDir;                // --tour-dir DIR: each tour picture written there
    std::string then;                   // --then ID: switch to it before the first frame (a standalone's switch)
};

HostFlags takeHostFlags(int& argc, char** argv, const std::vector<DemoEntry>& entries) {
    HostFlags h;
    int out = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a != "--chapter" && a != "--tour" && a != "--tour-dir" && a != "--then") {
            argv[out++] = argv[i];
            continue;
        }
        if (i + 1 >= argc) throw UsageError(format(_("{1} needs a value"), {a}));
        const std::string v = argv[++i];
        if (a == "--chapter") h.chapter = v;
        else if (a == "--tour-dir") h.tourDir = v;
        else if (a == "--then") h.then = v;
        else
            for (size_t b = 0, e; b <= v.size(); b = e + 1) {
                e = std::min(v.find(',', b), v.size());
                h.tour.push_back(v.substr(b, e - b));
            }
    }
    argc = out;
    argv[argc] = nullptr;
    std::string ids;
    for (const DemoEntry& e : entries) ids += std::string(ids.empty() ? "" : "|") + e.info.id;
    auto known = [&](const std::string& id) {
        for (const DemoEntry& e : entries)
            if (id == e.info.id) return true;
        return false;
    };
    if (!known(h.chapter))
        throw UsageError(format(_("unknown chapter '{1}' for --chapter: allowed {2}"), {h.chapter, ids}));
    for (const std::string& t : h.tour)
        if (!known(t.substr(0, t.find('@'))))
            throw UsageError(format(
                _("unknown chapter '{1}' in --tour: allowed {2}, each optionally followed by @PRESET"), {t, ids}));
    if (!h.then.empty() && !known(h.then))
        throw UsageError(format(_("unknown chapter '{1}' for --then: allowed {2}"), {h.then, ids}));
    if (!h.tourDir.empty() && h.tour.empty())
        throw UsageError(_("--tour-dir needs --tour (the chapters to switch through)"));
    return h;
}

// main()'s body, a standalone program's (entries null) or the host's: the one place where
// errors become exit codes.
int runMain(std::unique_ptr<Demo> demo, DemoInfo info, int argc, char** argv, ExerciseOpener openExercise,
            const std::vector<DemoEntry>* entries) {
    try {
        // The language first, so that even a bad flag is reported in it.
        const std::string lang = languageArgument(argc, argv);
        const std::optional<i18n::Language> chosen = i18n::parse(lang);
        i18n::init(chosen.value_or(i18n::fromEnvironment()), envOr("MATHSYNTH_LOCALE_DIR", MATHSYNTH_LOCALE_DIR));
        if (!lang.empty() && !chosen)
            throw UsageError(format(_("unknown language '{1}' for --lang: allowed fr|en"), {lang}));
        HostFlags host;
        if (entries) {
            host = takeHostFlags(argc, argv, *entries);
            for (const DemoEntry& e : *entries)
                if (host.chapter == e.info.id) {
                    info = e.info;
                    demo = e.make();
                }
        }
        std::optional<ExecRequest> next;
        int rc = 0;
        {
            App app(std::move(demo), info, parseOptions(argc, argv), openExercise);
            if (entries) app.host(*entries, host.tour, host.tourDir, host.then);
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

}  // namespace

int runDemo(std::unique_ptr<Demo> demo, const DemoInfo& info, int argc, char** argv, ExerciseOpener openExercise) {
    return runMain(std::move(demo), info, argc, argv, openExercise, nullptr);
}

int runHosted(const std::vector<DemoEntry>& entries, int argc, char** argv, ExerciseOpener openExercise) {
    if (entries.empty()) return 1;
    return runMain(nullptr, {"mathsynth", "", "", "", ""}, argc, argv, openExercise, &entries);
}

}  // namespace ms
