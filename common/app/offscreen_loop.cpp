// The offscreen loop (--offscreen, --bench, the goldens): fixed steps of the clock, then what
// the run was asked to leave behind, and the --bench table.
#include <cstdio>
#include <utility>
#include <vector>

#include "app/app.hpp"
#include "core/bench_table.hpp"
#include "core/errors.hpp"
#include "gl/gl.hpp"

using ms::i18n::format;

namespace ms {

using bench::processCpuMs;

// Offscreen: fixed 1/60 s steps, --frames N (default 1) or --bench N timed frames; then the
// probe, the bench table, the report and the screenshot, in that order.
int App::runOffscreen(const std::string& shot, Clock::time_point t0) {
    // Settle ImGui's layout (it sizes some items on their first frame) without drawing.
    for (int i = 0; i < 2; ++i) frameStep(kFixedStep, false);
    if (opt_.probe) probeAt(*opt_.probe);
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
            if (opt_.orbitDrag != 0.0f)
                demo_->camera.orbit(glm::vec2(opt_.orbitDrag, 0.0f));  // as handleInput's drag does
        }
        frameStep(kFixedStep, true);
        glFinish();
        bench::frameDone();
        checkGl("offscreen frame " + std::to_string(i + 1));
        if (recorder_) recordFrame();
        if (i == 0) startupMs = msSince(t0);
        if (opt_.bench > 0 && i >= 10) frameMs.push_back(msSince(f0));
    }
    // The layout at this scale, for the tests and whoever tunes it: any item cut by the panel's edge.
    if (opt_.verbose && !opt_.noUi && showPanel_)
        std::fprintf(stderr, "%s: UI scale %g, panel %d px, items past its right edge: %.0f px\n", info_.id,
                     double(uiScale_), int(panelWidth_), double(panelOverflowPx_));
    const double cpuMsPerFrame = opt_.bench > 0 ? (processCpuMs() - cpuStartMs) / double(opt_.bench) : 0.0;
    gl::checkError("the last frame");
    if (opt_.probe) {
        const ProbeReadout* measured = demo_->probeReadout();
        if (!measured || measured->text.empty())
            throw UsageError(format(_("--probe: the {1} demo has no pixel probe"), {info_.id}));
        std::printf("%s\n", measured->text.c_str());
        probeReadout_ = measured->text;
    }
    if (opt_.bench > 0) printBench(startupMs, frameMs, cpuMsPerFrame);
    if (recorder_) stopRecording();
    if (!opt_.report.empty()) writeReport(opt_.report);
    if (!shot.empty()) {
        saveScreenshot(shot);
        std::printf(
            "%s: %s\n", info_.id,
            format(_("wrote {1} ({2}, {3})"), {shot, std::to_string(opt_.size.x) + "x" + std::to_string(opt_.size.y),
                                               backendName(context_->backend())})
                .c_str());
    }
    return 0;
}

void App::printBench(double startupMs, std::vector<double> ms, double cpuMsPerFrame) const {
    const std::string headline = std::string(info_.id) + " bench: " + context_->description() + ", " +
                                 gl::rendererString() + ", " + std::to_string(opt_.size.x) + "x" +
                                 std::to_string(opt_.size.y) + ", UI " + (opt_.noUi ? "off" : "on") + ", " +
                                 std::to_string(ms.size()) + " frames";
    bench::printTable(headline, {startupMs, std::move(ms), cpuMsPerFrame}, true);
    for (const BenchRow& row : demo_->benchRows())
        std::printf("  %-28s %7.3f %s\n", row.measure.c_str(), row.value, row.unit.c_str());
}

// --probe X,Y: that pixel of the probed pane, measured every frame whether or not the switch is
// on; refused where the demo's view of the moment has nothing to probe.
void App::probeAt(glm::ivec2 pixel) {
    if (!demo_->probeState_.available) throw UsageError(demo_->probeUnavailable());
    const Pane pane = demo_->probePane(frame_);
    const glm::ivec4& r = pane.rect;
    if (!pane.contains(pixel))
        throw UsageError(format(_("--probe {1} is outside the probed view (allowed x in [{2}, {3}], y in [{4}, {5}])"),
                                {std::to_string(pixel.x) + "," + std::to_string(pixel.y), std::to_string(r.x),
                                 std::to_string(r.x + r.z - 1), std::to_string(r.y), std::to_string(r.y + r.w - 1)}));
    demo_->probeState_.at = pane.fractionOf(pixel);
    demo_->probeState_.forced = true;
}

}  // namespace ms
