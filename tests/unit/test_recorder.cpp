// The recorder's clock (app/recorder): a clip lasts as long as the recording did,
// whatever the window drew. Frame k of a clip at F frames a second is the picture last added at
// or before k / F; a window that draws 2.5 frames a second, or sleeps, still gives a clip of
// the length recorded (it gave 0.98 s for 3.5 s when only drawn frames were written).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/recorder.hpp"
#include "image/image.hpp"
#include "process.hpp"

namespace fs = std::filesystem;

namespace {
ms::image::Image flat(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    ms::image::Image img;
    img.width = 64;
    img.height = 48;
    for (int i = 0; i < img.width * img.height; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, 255});
    return img;
}

// ffprobe's duration of the clip's container, in seconds (NaN when it cannot tell).
double clipSeconds(const std::string& clip) {
    const auto r = ms::test::runProcess(
        {ms::findInPath("ffprobe"), "-v", "error", "-show_entries", "format=duration", "-of", "csv=p=0", clip});
    if (r.exitCode != 0 || r.out.empty()) return std::nan("");
    return std::strtod(r.out.c_str(), nullptr);
}
}  // namespace

// PNG frames show which picture each clip frame holds: red from 0 s, green from 0.5 s (nothing
// drawn in between: an idle window), blue from 2 s, the recording stopped at 3 s. At 30 frames a
// second: frames 0..14 red, 15..59 green, 60..89 blue, 90 frames in all.
TEST(Recorder, EachFrameIsThePictureShownAtItsTime) {
    const std::string dir = ms::test::outputDir("recorder-clock") + "/frames/";
    fs::remove_all(dir);
    ms::Recorder rec(dir, {64, 48}, 30.0);
    rec.add(flat(255, 0, 0), {}, 0.0);
    rec.advanceTo(0.2);  // the window woke up with nothing new to draw
    rec.add(flat(0, 255, 0), {}, 0.5);
    rec.advanceTo(1.0);
    rec.advanceTo(1.7);
    rec.add(flat(0, 0, 255), {}, 2.0);
    rec.close(3.0);
    EXPECT_EQ(rec.frames(), 90);
    for (int k : {0, 14, 15, 59, 60, 89}) {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%05d.png", k);
        const ms::image::Image f = ms::image::readPng(dir + name);
        const std::uint8_t* p = f.at(10, 10);
        const int expected = k < 15 ? 0 : k < 60 ? 1 : 2;  // which channel is lit
        EXPECT_EQ(int(p[expected]), 255) << name << " holds the wrong picture";
        EXPECT_EQ(int(p[(expected + 1) % 3]), 0) << name;
    }
    EXPECT_FALSE(fs::exists(dir + "frame-00090.png")) << "a frame past the 3 s the recording lasted";
}

// A slow window (2.5 frames a second for 3 s, then nothing): the mp4 lasts 3 s, as does the GIF.
TEST(Recorder, ASlowWindowsClipLastsAsLongAsTheRecording) {
    if (ms::findInPath("ffmpeg").empty() || ms::findInPath("ffprobe").empty())
        GTEST_SKIP() << "ffmpeg is not installed";
    const std::string dir = ms::test::outputDir("recorder-clock");
    for (const char* name : {"/slow.mp4", "/slow.gif"}) {
        const std::string clip = dir + name;
        fs::remove(clip);
        ms::Recorder rec(clip, {64, 48}, ms::Recorder::kWindowFps);
        for (int i = 0; i < 8; ++i) rec.add(flat(std::uint8_t(30 * i), 40, 200), {}, 0.4 * i);
        rec.close(3.0);
        EXPECT_EQ(rec.frames(), 90) << name;
        EXPECT_NEAR(clipSeconds(clip), 3.0, 0.05) << name;
    }
}

// Offscreen the fixed clock's steps are the clip's frames one for one (60 a second): N frames
// drawn at k / 60 s give N frames, N / 60 s.
TEST(Recorder, OffscreenStepsAreFramesOneForOne) {
    const std::string dir = ms::test::outputDir("recorder-clock") + "/steps/";
    fs::remove_all(dir);
    ms::Recorder rec(dir, {64, 48}, ms::Recorder::kOffscreenFps);
    for (int k = 0; k < 7; ++k) rec.add(flat(std::uint8_t(k), 0, 0), {}, double(k) / 60.0);
    rec.close(7.0 / 60.0);
    EXPECT_EQ(rec.frames(), 7);
    for (int k = 0; k < 7; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%05d.png", k);
        EXPECT_EQ(int(ms::image::readPng(dir + name).at(0, 0)[0]), k) << name;
    }
}
