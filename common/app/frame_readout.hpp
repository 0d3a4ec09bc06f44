// The status line's frame time in a window: the mean of the frames of the last half second, written
// again twice a second (a number that changes every frame cannot be read, and the status strip
// would be drawn again every frame: ui_layer.cpp's cache). No GL, no clock of its own: the window
// loop gives it each frame's interval (tests/unit/test_frame_readout.cpp).
#pragma once

namespace ms {

class FrameReadout {
public:
    static constexpr double kPeriodMs = 500.0;

    // One frame drawn, `intervalMs` after the previous one. Not a frame time, so not counted: the
    // first frame's (the loop's start) and one after a sleep (the window idle in between).
    void frame(double intervalMs, bool frameTime) {
        if (!frameTime) return;
        ++frames_;
        sumMs_ += intervalMs;
        if (sumMs_ >= kPeriodMs) {
            shownMs_ = sumMs_ / frames_;
            frames_ = 0;
            sumMs_ = 0.0;
        }
    }
    // The frame time to show; 0 until half a second of frames is counted (shown as a dash: the
    // first frames, compiling shaders, are not the demo's pace).
    double shownMs() const { return shownMs_; }

private:
    double shownMs_ = 0.0, sumMs_ = 0.0;
    int frames_ = 0;
};

}  // namespace ms
