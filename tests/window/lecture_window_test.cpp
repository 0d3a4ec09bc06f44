// The lecture-hall features in a real window under Xvfb, keys sent with xdotool:
//   - PageDown animates the step (the app reports it with --verbose: over several frames),
//     and the step is instant with --no-transitions and with a fixed clock (--time);
//   - Ctrl+S, Enter saves the state as "mine 1" into the presets file, which then gives
//     the same values offscreen (--preset "mine 1").
//   lecture_window_test --demo PATH/homogeneous
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>

#include "image/image.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using ms::test::runProcess;

namespace {
std::string gDemo;

bool tools() { return fs::exists("/usr/bin/xvfb-run") && fs::exists("/usr/bin/xdotool"); }

// Starts the demo under Xvfb and, once its window exists, sends `keys` (xdotool key
// names; "+" chords; "sleep" waits a second).
ms::test::ProcessResult runWithKeys(const std::vector<std::string>& demoArgs, const std::vector<std::string>& keys,
                                    const std::vector<std::string>& env = {}) {
    std::string script =
        "\"$@\" & pid=$!\nwid=$(xdotool search --sync --name mathsynth | head -1)\nsleep 1\nxdotool windowfocus --sync "
        "\"$wid\"\n";
    for (const auto& k : keys) {
        if (k == "sleep") script += "sleep 1\n";
        else if (k.rfind("ctrl+", 0) == 0)
            script +=
                "xdotool keydown ctrl; sleep 0.2; xdotool key " + k.substr(5) + "; sleep 0.2; xdotool keyup ctrl\n";
        else script += "xdotool key " + k + "\nsleep 0.3\n";
    }
    script += "wait $pid\n";
    std::vector<std::string> argv = {"xvfb-run", "-a",   "-s", "-screen 0 1280x720x24", "bash", "-c",
                                     script,     "bash", gDemo};
    argv.insert(argv.end(), demoArgs.begin(), demoArgs.end());
    return runProcess(argv, env, 120);
}

// "N" in "...: animated over N frames", -1 when absent.
int animatedFrames(const std::string& out) {
    const auto at = out.find("animated over ");
    return at == std::string::npos ? -1 : std::stoi(out.substr(at + 14));
}
}  // namespace

// ffprobe's duration of a clip, in seconds; -1 when it cannot tell.
double clipSeconds(const std::string& clip) {
    const auto r = runProcess({"ffprobe", "-v", "error", "-show_entries", "format=duration", "-of", "csv=p=0", clip});
    return r.exitCode == 0 && !r.out.empty() ? std::stod(r.out) : -1.0;
}
bool ffmpeg() { return fs::exists("/usr/bin/ffmpeg") && fs::exists("/usr/bin/ffprobe"); }

// Clips of the length recorded. A window left alone sleeps (a few frames drawn in
// 3 s), yet its 3 s recording is a 3 s clip: the last picture is held, not redrawn. Before, only
// drawn frames were written (3.5 s recorded gave a 0.98 s clip). In French, the console says
// so with the decimal comma.
TEST(LectureWindow, AnIdleWindowsRecordingLastsAsLongAsItRan) {
    if (!tools() || !ffmpeg()) GTEST_SKIP() << "xvfb-run, xdotool or ffmpeg is not installed";
    const std::string clip = ms::test::outputDir("lecture-window-record") + "/idle.mp4";
    fs::remove(clip);
    const auto r = runProcess({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", gDemo, "--record", clip, "--quit-after",
                               "3", "--size", "320x180", "--lang", "fr"},
                              {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const auto drawn = r.out.find(" images dessinées");
    ASSERT_NE(drawn, std::string::npos) << r.out;
    EXPECT_LE(std::stol(r.out.substr(r.out.rfind(' ', drawn - 1) + 1)), 30)
        << "the window did not sleep while recording: " << r.out;
    EXPECT_NEAR(clipSeconds(clip), 3.0, 0.2) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex(" images, [0-9]+,[0-9][0-9] s\\)")))
        << "seconds with the decimal comma: " << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("arrêt après [0-9]+,[0-9] s"))) << r.out;
}

// F9, three seconds, F9: a clip as long as the time between the two keys (each key's moment
// measured by the script that sends it), recorded into the current folder.
TEST(LectureWindow, F9ClipHasTheLengthRecorded) {
    if (!tools() || !ffmpeg()) GTEST_SKIP() << "xvfb-run, xdotool or ffmpeg is not installed";
    const std::string dir = ms::test::outputDir("lecture-window-f9");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string script =
        "cd \"$0\" || exit 9\n\"$@\" & pid=$!\nwid=$(xdotool search --sync --name mathsynth | head -1)\nsleep 1\n"
        "xdotool windowfocus --sync \"$wid\"\nt0=$(date +%s.%N)\nxdotool key F9\nsleep 3\nxdotool key F9\n"
        "t1=$(date +%s.%N)\necho \"keys $t0 $t1\"\nwait $pid\n";
    const auto r = runProcess({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", "bash", "-c", script, dir,
                               fs::absolute(gDemo).string(), "--quit-after", "7", "--size", "320x180"},
                              {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const auto keys = r.out.find("keys ");
    ASSERT_NE(keys, std::string::npos) << r.out;
    std::istringstream times(r.out.substr(keys + 5));
    double t0 = 0, t1 = 0;
    times >> t0 >> t1;
    std::string clip;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".mp4") clip = e.path().string();
    ASSERT_FALSE(clip.empty()) << "F9 wrote no clip in " << dir << ": " << r.out << r.err;
    EXPECT_NEAR(clipSeconds(clip), t1 - t0, 0.2) << "keys " << (t1 - t0) << " s apart; " << r.out;
}

TEST(LectureWindow, PresetStepAnimatesInAWindow) {
    if (!tools()) GTEST_SKIP() << "xvfb-run or xdotool is not installed (apt-get install xvfb xauth xdotool)";
    const auto r = runWithKeys({"--verbose", "--quit-after", "5", "--size", "640x360"}, {"Next"});
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    // 0.6 s at any frame rate a laptop gives: several frames, each drawn.
    EXPECT_GE(animatedFrames(r.out), 3) << r.out;
}

TEST(LectureWindow, PresetStepIsInstantWhenTransitionsAreOff) {
    if (!tools()) GTEST_SKIP() << "xvfb-run or xdotool is not installed (apt-get install xvfb xauth xdotool)";
    for (const std::vector<std::string>& flags :
         {std::vector<std::string>{"--no-transitions"}, std::vector<std::string>{"--time", "0"}}) {
        std::vector<std::string> args = {"--verbose", "--quit-after", "4", "--size", "640x360"};
        args.insert(args.end(), flags.begin(), flags.end());
        const auto r = runWithKeys(args, {"Next"});
        ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
        EXPECT_NE(r.out.find("step to preset '"), std::string::npos) << flags[0] << ": the key did not step: " << r.out;
        EXPECT_NE(r.out.find("': at once"), std::string::npos) << flags[0] << ": " << r.out;
        EXPECT_EQ(animatedFrames(r.out), -1) << flags[0] << ": " << r.out;
    }
}

TEST(LectureWindow, CtrlSSavesAPresetThatSteppingReaches) {
    if (!tools()) GTEST_SKIP() << "xvfb-run or xdotool is not installed (apt-get install xvfb xauth xdotool)";
    const std::string dir = ms::test::outputDir("lecture-window");
    const std::string file = dir + "/saved.presets";
    fs::remove(file);
    // Two steps on (the second preset), then Ctrl+S and Enter: the default name "mine 1".
    const auto r = runWithKeys({"--presets", file, "--quit-after", "7", "--size", "640x360"},
                               {"Next", "Next", "sleep", "ctrl+s", "sleep", "Return", "sleep"});
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    ASSERT_TRUE(fs::exists(file)) << r.out << r.err;
    std::ifstream in(file);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    EXPECT_NE(text.find("[mine 1]"), std::string::npos) << text;
    // Loaded back, "mine 1" is the state of the second preset: the same parameters.
    const std::string mine = dir + "/mine.png", second = dir + "/second.png";
    const auto list = runProcess({gDemo, "--list-presets"});
    const std::string secondName =
        list.out.substr(list.out.find('\n') + 1, list.out.find(' ', list.out.find('\n') + 1) - list.out.find('\n') - 1);
    ASSERT_EQ(
        runProcess({gDemo, "--offscreen", "--presets", file, "--preset", "mine 1", "--screenshot", mine}).exitCode, 0);
    ASSERT_EQ(runProcess({gDemo, "--offscreen", "--preset", secondName, "--screenshot", second}).exitCode, 0);
    std::map<std::string, std::string> a, b;
    for (const auto& [k, v] : ms::image::readPngText(mine))
        if (k.rfind("param.", 0) == 0) a[k] = v;
    for (const auto& [k, v] : ms::image::readPngText(second))
        if (k.rfind("param.", 0) == 0) b[k] = v;
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << "preset 'mine 1' is not the state saved from '" << secondName << "'";
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
    return RUN_ALL_TESTS();
}
