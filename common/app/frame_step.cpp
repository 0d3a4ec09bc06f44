// One frame: the scene area and the panel's place, input, the demo's render (or an exercise's
// Difference view), then the panel, lecture captions and labels over it.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <imgui.h>

#include "app/app.hpp"
#include "gl/gl.hpp"
#include "gl/state.hpp"

namespace ms {

// --exercise's Difference view: the scene drawn with the reference, then with the student's
// code, each into its own framebuffer; the picture is |mine − reference| × 4, per channel.
void App::drawExerciseDifference(glm::ivec2 fb) {
    const glm::ivec4 vp = frame_.viewport;
    if (!diffTarget_[0] || diffTarget_[0]->size() != fb)
        for (auto& t : diffTarget_) t = std::make_unique<gl::Framebuffer>(fb);
    std::vector<std::uint8_t> pixels[2];
    const ExerciseHook::View passes[2] = {ExerciseHook::View::Reference, ExerciseHook::View::Mine};
    for (int i = 0; i < 2; ++i) {
        exercise_->usePass(passes[i]);
        deriveDemoState();          // the pass's functions: the state derived with them
        shaders_->reloadChanged();  // the GLSL exercise's include changes between the passes
        diffTarget_[i]->bind();
        glViewport(0, 0, fb.x, fb.y);
        const glm::vec3 bg = theme::get(theme_).sceneBg;
        glClearColor(bg.r, bg.g, bg.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        gl::resetState();  // the same state as a plain frame's render
        glViewport(vp.x, vp.y, vp.z, vp.w);
        demo_->render(frame_);
        if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, fb);
        pixels[i].resize(std::size_t(vp.z) * vp.w * 4);
        glReadPixels(vp.x, vp.y, vp.z, vp.w, GL_RGBA, GL_UNSIGNED_BYTE, pixels[i].data());
    }
    exercise_->usePass(ExerciseHook::View::Mine);
    gizmos_->screenLabels().clear();  // drawn twice; the difference has no labels, no overlay
    gizmos_->overlay().clear();
    for (std::size_t i = 0; i < pixels[0].size(); ++i)
        pixels[0][i] =
            (i % 4 == 3) ? 255 : std::uint8_t(std::min(255, 4 * std::abs(int(pixels[1][i]) - int(pixels[0][i]))));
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
    applyUiScale();  // full screen, lecture mode or Ctrl+= / Ctrl+- may have changed it since the last frame
    const float uiScale = ui_->scale();
    // The panel widens with the scale, at most to 42 % of the width at scale 1 (as the goldens
    // were drawn) and to half of it from scale 1.2 on: the scene keeps at least half the width.
    const float maxShare = std::min(0.5f, 0.42f * std::max(1.0f, uiScale));
    panelWidth_ =
        panel ? std::min(float(fb.x) * maxShare, 430.0f * uiScale * ImGui::GetIO().DisplayFramebufferScale.x) : 0.0f;
    const int px = int(panelWidth_);
    frame_.framebuffer = fb;
    frame_.viewport = glm::ivec4(px, 0, std::max(1, fb.x - px), std::max(1, fb.y));
    frame_.aspect = float(frame_.viewport.z) / float(frame_.viewport.w);

    ui_->newFrame(dt, fb);
    deriveDemoState();  // input reads the derived state (the probe's availability) ...
    if (context_->isWindow()) handleInput();
    deriveDemoState();  // ... and may write parameters: a no-op when it wrote none
    frame_.camera = demo_->camera;
    if (blank_) {
        // Nothing but black: no scene, no panel, no caption (ImGui still runs, to read B again).
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fb.x, fb.y);
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        ui_->render(false);
        return;
    }
    frame_.view = demo_->camera.view();
    frame_.proj = demo_->camera.projection(frame_.aspect);

    if (target_) target_->bind();
    else glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb.x, fb.y);
    glDisable(GL_SCISSOR_TEST);
    const glm::vec3 bg = theme::get(theme_).sceneBg;  // the theme's; the panel's column is the UI's
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    // The stencil too, though nothing uses it: the depth is packed with it (24 + 8 bits), and a
    // depth cleared alone is a read, mask and write of every pixel, where both are one fill.
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    // The panel's column (background, edge line, the panel) is the UI layer's: ui_->render below.
    if (draw && exercise_ && exercise_->view() == ExerciseHook::View::Difference) {
        drawExerciseDifference(fb);
    } else if (draw) {
        // Every demo starts from the same state, whatever the UI or its last frame left on.
        gl::resetState();
        glViewport(frame_.viewport.x, frame_.viewport.y, frame_.viewport.z, frame_.viewport.w);
        demo_->render(frame_);
        if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, fb);
        measureProbe();
        // The scene goes to the rasterizer now (llvmpipe's threads, or the GPU), so that it is
        // drawn while this thread builds the panel, instead of after it.
        glFlush();
    }
    if (panel) drawPanel();
    else panelText_.clear();  // no panel drawn this frame: none to report
    if (lecture_) drawLecture();
    drawNotices();
    if (context_->isWindow()) drawSavePopup();
    ui_->drawOverlay(gizmos_->overlay());  // the background list, in the order drawn, under the labels
    gizmos_->overlay().clear();
    ui_->drawLabels(gizmos_->screenLabels());
    gizmos_->screenLabels().clear();
    glViewport(0, 0, fb.x, fb.y);
    glDisable(GL_DEPTH_TEST);
    // The panel and its status strip below it: the column the UI layer draws from its cache.
    // Into a window whose screen shows the last frame's column, only the parts that change.
    ui_->allowPartialColumn(!target_ && context_->presentsRegions(), screenShowsColumn_);
    if (panel)
        ui_->render(draw, {"mathsynth", "mathsynth-status"}, px);
    else
        ui_->render(draw);
}

// After render(): the framework's one read-back of the probed pixel, turned into the demo's readout.
void App::measureProbe() {
    ProbeState& probe = demo_->probeState_;
    probe.readout.reset();
    if (!probe.measured()) return;
    if (probe.spec.windowOnly && !context_->isWindow() && !probe.forced && opt_.report.empty()) return;
    probe.readout = demo_->measureProbe(readProbe(probe, demo_->probePane(frame_), frame_.framebuffer), frame_);
    if (gizmos_->pending()) gizmos_->flush(frame_.view, frame_.proj, frame_.viewport, frame_.framebuffer);
}

}  // namespace ms
