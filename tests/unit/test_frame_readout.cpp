// The status line's frame time (app/frame_readout.hpp). Each expected figure is the mean of the
// intervals given, worked out by hand.
#include <gtest/gtest.h>

#include "app/frame_readout.hpp"

namespace {

using ms::FrameReadout;

TEST(FrameReadout, NothingIsShownBeforeAFrameTime) {
    FrameReadout r;
    EXPECT_EQ(r.shownMs(), 0.0);
    r.frame(0.06, false);  // the first frame: 0.06 ms after the loop started, not a frame time
    EXPECT_EQ(r.shownMs(), 0.0) << "the loop's start shown as a frame time (16667 FPS)";
    r.frame(600.0, false);  // nor one after a sleep, however long
    EXPECT_EQ(r.shownMs(), 0.0);
}

TEST(FrameReadout, TheMeanOfHalfASecondIsShownThenWrittenAgainEachHalfSecond) {
    FrameReadout r;
    r.frame(0.06, false);
    r.frame(110.0, true);  // the first frame drawn, compiling its shaders
    // 38 frames of 10 ms: 490 ms in all, under the half second: nothing shown yet.
    for (int i = 0; i < 38; ++i) r.frame(10.0, true);
    EXPECT_EQ(r.shownMs(), 0.0);
    r.frame(25.0, true);  // 515 ms over 40 frames
    EXPECT_DOUBLE_EQ(r.shownMs(), 515.0 / 40.0);
    for (int i = 0; i < 24; ++i) r.frame(20.0, true);  // 480 ms of a new half second: unchanged
    EXPECT_DOUBLE_EQ(r.shownMs(), 515.0 / 40.0);
    r.frame(20.0, true);  // 500 ms over 25 frames
    EXPECT_DOUBLE_EQ(r.shownMs(), 20.0);
}

TEST(FrameReadout, TimeAsleepIsNotAFrameTime) {
    FrameReadout r;
    for (int i = 0; i < 25; ++i) r.frame(20.0, true);  // 500 ms
    EXPECT_DOUBLE_EQ(r.shownMs(), 20.0);
    r.frame(3000.0, false);  // the window idle for three seconds, then a frame
    EXPECT_DOUBLE_EQ(r.shownMs(), 20.0) << "three seconds asleep shown as a frame time";
    for (int i = 0; i < 25; ++i) r.frame(30.0, true);  // 750 ms: the mean of these alone
    EXPECT_DOUBLE_EQ(r.shownMs(), 30.0);
}

}  // namespace
