// The window loop: real time, idle when nothing moves, hot reload of the shaders and of an
// exercise's file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/app.hpp"
#include "core/bench_table.hpp"

using ms::i18n::format;

namespace ms {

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
    // A preset step moving (or its highlight fading) is an animation too. A recording is not:
    // its clip holds the last picture while the window sleeps (Recorder::advanceTo).
    auto frameWanted = [&] {
        return opt_.frames > 0 || framesToDraw > 0 || opt_.orbitDrag != 0.0f || demo_->animating() ||
               transitions_.animating() || ImGui::GetIO().WantTextInput;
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
        if (pendingChapter_) {
            // Hosted: the next chapter in this window. The screen keeps the last frame until
            // the new chapter's first one is swapped in (settled as a fresh start is).
            const auto t0 = Clock::now();
            const int index = *pendingChapter_;
            pendingChapter_.reset();
            openChapter(index);  // the new chapter, or (when it failed) the current one again
            for (int i = 0; i < 2; ++i) frameStep(kFixedStep, false);
            frameStep(kFixedStep, true);
            present();
            if (opt_.verbose)
                std::printf("%s: %s\n", info_.id,
                            format(_("chapter opened in {1} ms"), {std::to_string(std::lround(msSince(t0)))}).c_str());
            framesToDraw = kSettleFrames;
            last = Clock::now();
            continue;
        }
        if (opt_.quitAfter && msSince(start) >= *opt_.quitAfter * 1000.0) break;
        if (msSince(lastReloadCheck) >= kReloadCheckSec * 1000.0) {
            lastReloadCheck = Clock::now();
            if (exercise_ && exercise_->poll()) framesToDraw = kSettleFrames;
            const std::string before = shaders_->error();
            const std::vector<std::string> changed = shaders_->reloadChanged();
            for (const auto& f : changed) std::printf("%s: %s\n", info_.id, format(_("reloaded {1}"), {f}).c_str());
            std::fflush(stdout);
            if (shaders_->error() != before && !shaders_->error().empty())
                std::fprintf(stderr, "%s: %s\n", info_.id, shaders_->error().c_str());
            if (!changed.empty() || shaders_->error() != before) framesToDraw = kSettleFrames;
        }
        if (recorder_) recordFrame(false);  // the clip keeps pace with real time, drawn or not
        if (!frameWanted()) continue;  // nothing changed: the picture on screen is still right

        const auto now = Clock::now();
        lastFrameMs_ = std::chrono::duration<double, std::milli>(now - last).count();
        last = now;
        // The frame time shown (app/frame_readout.hpp): before the first frame, the interval is the
        // loop's start; after a wait, the time asleep.
        frameReadout_.frame(lastFrameMs_, framesDrawn > 0 && !waited);
        // After a wait the clock moves by one frame, not by the time spent asleep. A recording
        // keeps the live clock: the clip is real time, so it plays at the speed of the lecture.
        const float dt = fixedClock_ || waited ? kFixedStep : float(std::min(lastFrameMs_ / 1000.0, 0.1));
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
        if (opt_.orbitDrag != 0.0f) demo_->camera.orbit(glm::vec2(opt_.orbitDrag, 0.0f));  // as handleInput's drag does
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
            std::printf("%s: %s\n", info_.id, format(_("wrote {1} (window)"), {shot}).c_str());
        }
        present();
        bench::frameDone();  // callgrind's mark between two frames (see core/bench_table.hpp)
        if (lastFrame) break;
    }
    if (opt_.verbose)
        std::printf("%s: %s\n", info_.id,
                    format(_("{1} frames shown whole, {2} in parts (the scene and the panel's changed parts)"),
                           {std::to_string(framesWhole_), std::to_string(framesInPart_)})
                        .c_str());
    const double ranSec = msSince(start) / 1000.0;  // before a clip's encoder finishes
    if (recorder_) stopRecording();
    if (opt_.quitAfter) {
        std::printf("%s\n", format(_("{1}: quit after {2} s: {3} frames drawn"),
                                    {info_.id, i18n::decimal(ranSec, 1), std::to_string(framesDrawn)}).c_str());
    }
    if (!opt_.report.empty()) writeReport(opt_.report);  // the state the window was left in
    return 0;
}

// With a software renderer, showing a frame is a copy of the whole back buffer into the window,
// on this thread (8 MB at 1920x1080). Where the screen still shows the last frame's column, the
// panel copied only its changed parts into the back buffer (UiLayer::partialColumn): only those and
// the scene are shown, the screen keeping the rest of the column as it was, the same pixels. Else,
// or where the context cannot show parts (a GPU; the window exposed or resized since), the whole.
void App::present() {
    const std::vector<glm::ivec4>* column = ui_ ? ui_->partialColumn() : nullptr;
    bool shown = false;
    if (column) {
        const glm::ivec2 fb = context_->framebufferSize();
        const int px = int(panelWidth_);
        std::vector<glm::ivec4> rects = *column;
        rects.push_back({px, 0, fb.x - px, fb.y});  // the scene, right of the column
        shown = context_->presentRegions(rects);
    }
    if (!shown) {
        if (ui_) ui_->completeWindowColumn();
        context_->swapBuffers();
    }
    ++(shown ? framesInPart_ : framesWhole_);
    screenShowsColumn_ = ui_ && ui_->columnFromCacheAlone();
}

}  // namespace ms
