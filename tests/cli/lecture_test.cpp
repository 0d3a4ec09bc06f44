// The lecture-hall features of issue 16 that run offscreen, through a real demo process:
//   --record DIR/ writes N PNGs equal to N single renders at the same times;
//   --record x.mp4 without ffmpeg is one line and exit 1 (with ffmpeg, a playable file);
//   --from reproduces a screenshot byte for byte, and refuses what is not one of its own;
//   --presets FILE: the teacher's steps load after the built-ins; a bad file is FILE:LINE.
//   lecture_test --demo PATH/rotations --other PATH/homogeneous
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "image/image.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using ms::test::runProcess;

namespace {
std::string gDemo, gOther;

std::string bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void expectOneLineError(const ms::test::ProcessResult& r, int code, const std::string& says) {
    EXPECT_EQ(r.exitCode, code) << r.err << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
}

std::string metaValue(const std::string& png, const std::string& key) {
    for (const auto& [k, v] : ms::image::readPngText(png))
        if (k == key) return v;
    return "";
}
}  // namespace

// The clip's frame i is the single render at --time t0 + i/60: the same pixels, the same
// metadata, the same bytes.
TEST(Lecture, RecordedPngFramesEqualSingleRenders) {
    const std::string dir = ms::test::outputDir("lecture-record");
    fs::remove_all(dir + "/clip");
    const std::vector<std::string> state = {"--preset", "slerp_vs_euler", "--set", "play=true", "--size", "320x180", "--no-ui"};
    auto args = std::vector<std::string>{gDemo, "--offscreen", "--record", dir + "/clip/", "--frames", "4", "--time", "0.25"};
    args.insert(args.end(), state.begin(), state.end());
    const auto r = runProcess(args, {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_FALSE(fs::exists(dir + "/clip/frame-00004.png"));
    std::string previous;
    for (int i = 0; i < 4; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/clip/frame-%05d.png", i);
        const std::string frame = dir + name;
        ASSERT_TRUE(fs::exists(frame)) << frame;
        char t[32];
        std::snprintf(t, sizeof t, "%.9g", 0.25 + i / 60.0);
        const std::string single = dir + "/single-" + std::to_string(i) + ".png";
        auto one = std::vector<std::string>{gDemo, "--offscreen", "--time", t, "--screenshot", single};
        one.insert(one.end(), state.begin(), state.end());
        const auto s = runProcess(one, {}, 60);
        ASSERT_EQ(s.exitCode, 0) << s.err;
        const auto a = ms::image::readPng(frame), b = ms::image::readPng(single);
        EXPECT_EQ(a.rgba, b.rgba) << "frame " << i << " differs from the render at t = " << t;
        EXPECT_EQ(metaValue(frame, "param.t"), metaValue(single, "param.t")) << "frame " << i;
        // The slerp plays: consecutive frames differ.
        if (i > 0) EXPECT_NE(bytes(frame), previous) << "frame " << i << " did not move";
        previous = bytes(frame);
    }
}

TEST(Lecture, RecordVideoWithoutFfmpegIsOneLine) {
    const std::string dir = ms::test::outputDir("lecture-record");
    const auto r = runProcess({gDemo, "--offscreen", "--record", dir + "/x.mp4", "--frames", "2"}, {"PATH=/nonexistent"});
    expectOneLineError(r, 1, "ffmpeg");
    EXPECT_FALSE(fs::exists(dir + "/x.mp4"));
    expectOneLineError(runProcess({gDemo, "--offscreen", "--record", dir + "/x.avi"}), 2, ".mp4 or .gif");
    expectOneLineError(runProcess({gDemo, "--offscreen", "--record", "/nonexistent/dir/x.gif"}), 2, "does not exist");
}

TEST(Lecture, RecordVideoWithFfmpeg) {
    if (!fs::exists("/usr/bin/ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed (optional: apt-get install ffmpeg)";
    const std::string dir = ms::test::outputDir("lecture-record");
    for (const char* ext : {".mp4", ".gif"}) {
        const std::string clip = dir + "/clip" + ext;
        fs::remove(clip);
        const auto r = runProcess({gDemo, "--offscreen", "--record", clip, "--frames", "6", "--size", "161x91", "--no-ui"}, {}, 120);
        ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
        ASSERT_TRUE(fs::exists(clip));
        const std::string head = bytes(clip).substr(0, 12);
        if (std::string(ext) == ".gif") EXPECT_EQ(head.substr(0, 6), "GIF89a");
        else EXPECT_EQ(head.substr(4, 4), "ftyp");
    }
}

TEST(Lecture, FromReproducesAScreenshotByteForByte) {
    const std::string dir = ms::test::outputDir("lecture-from");
    const std::string shot = dir + "/shot.png", again = dir + "/again.png";
    // A preset, a changed parameter, French, a playing animation and an odd size.
    const auto a = runProcess({gDemo, "--offscreen", "--preset", "gimbal_away", "--set", "camera_yaw=-47.25", "--lang", "fr",
                               "--size", "700x430", "--time", "0.5", "--screenshot", shot},
                              {}, 60);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const auto b = runProcess({gDemo, "--offscreen", "--from", shot, "--screenshot", again}, {}, 60);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(bytes(shot), bytes(again)) << "--from did not reproduce " << shot;
    EXPECT_EQ(metaValue(again, "language"), "fr");
    EXPECT_EQ(metaValue(again, "preset"), "gimbal_away");
}

TEST(Lecture, FromRefusesWhatIsNotItsOwnScreenshot) {
    const std::string dir = ms::test::outputDir("lecture-from");
    const std::string other = dir + "/other.png", bare = dir + "/bare.png", text = dir + "/text.png";
    ASSERT_EQ(runProcess({gOther, "--offscreen", "--size", "64x64", "--screenshot", other}).exitCode, 0);
    ms::image::Image img;
    img.width = img.height = 8;
    img.rgba.assign(8 * 8 * 4, 128);
    ms::image::writePng(bare, img);
    std::ofstream(text) << "not a png";
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", other}), 2, "homogeneous");
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", bare}), 2, "no mathsynth metadata");
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", text}), 2, "not a readable PNG");
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", dir + "/missing.png"}), 2, "no such file");
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", other, "--preset", "cardan_xyz"}), 2, "--preset");
}

TEST(Lecture, TeachersPresetsFileLoadsAfterTheBuiltIns) {
    const std::string dir = ms::test::outputDir("lecture-presets");
    const std::string file = dir + "/mine.presets";
    std::ofstream(file) << "# lecture of Monday\n[lock, seen from the side]\nview=orientation\neuler_deg=0,90,0\ncamera_yaw=80\n";
    const auto list = runProcess({gDemo, "--presets", file, "--list-presets"});
    ASSERT_EQ(list.exitCode, 0) << list.err;
    const auto builtIn = list.out.find("compactness"), mine = list.out.find("lock, seen from the side");
    ASSERT_NE(mine, std::string::npos) << list.out;
    EXPECT_LT(builtIn, mine) << "the teacher's presets come after the built-in ones";
    // Its state is the one the --set syntax gives.
    const std::string a = dir + "/a.png", b = dir + "/b.png";
    ASSERT_EQ(runProcess({gDemo, "--offscreen", "--presets", file, "--preset", "lock, seen from the side", "--size", "320x180",
                          "--no-ui", "--screenshot", a})
                  .exitCode,
              0);
    ASSERT_EQ(runProcess({gDemo, "--offscreen", "--set", "euler_deg=0,90,0", "--set", "camera_yaw=80", "--size", "320x180", "--no-ui",
                          "--screenshot", b})
                  .exitCode,
              0);
    EXPECT_EQ(ms::image::readPng(a).rgba, ms::image::readPng(b).rgba);
    // The default file, under XDG_CONFIG_HOME.
    fs::create_directories(dir + "/xdg/mathsynth");
    fs::copy_file(file, dir + "/xdg/mathsynth/" + fs::path(gDemo).filename().string() + ".presets", fs::copy_options::overwrite_existing);
    EXPECT_NE(runProcess({gDemo, "--list-presets"}, {"XDG_CONFIG_HOME=" + dir + "/xdg"}).out.find("lock, seen from the side"), std::string::npos);
    // Mistakes: FILE:LINE, exit 2, before any frame.
    const std::string bad = dir + "/bad.presets";
    std::ofstream(bad) << "[ok]\neuler_deg=0,90,0\n[typo]\neuler_dg=1,2,3\n";
    expectOneLineError(runProcess({gDemo, "--offscreen", "--presets", bad}), 2, bad + ":4: unknown parameter 'euler_dg'");
    expectOneLineError(runProcess({gDemo, "--offscreen", "--presets", dir + "/missing.presets"}), 2, "does not exist");
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
        else if (std::string(argv[i]) == "--other" && i + 1 < argc) gOther = argv[++i];
    }
    return RUN_ALL_TESTS();
}
