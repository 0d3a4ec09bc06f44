// The lecture-hall features that run offscreen, through a real demo process:
//   --record DIR/ writes N PNGs equal to N single renders at the same times;
//   --record x.mp4 without ffmpeg is one line and exit 1 (with ffmpeg, a playable file);
//   --from reproduces a screenshot byte for byte, and refuses what is not one of its own;
//   --presets FILE: the teacher's steps load after the built-ins; a bad file is FILE:LINE.
//   lecture_test --demo PATH/rotations --other PATH/homogeneous
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "image/image.hpp"
#include "json_read.hpp"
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
// A PNG's bytes by hand (signature, IHDR, the tEXt chunks, one IDAT that need not decode):
// enough for a header that claims any size.
void putBe32(std::string& out, std::uint32_t v) {
    for (int sh = 24; sh >= 0; sh -= 8) out += char(v >> sh);
}
void chunk(std::string& out, const std::string& type, const std::string& data) {
    putBe32(out, std::uint32_t(data.size()));
    const std::string body = type + data;
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char c : body) {
        crc ^= c;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    out += body;
    putBe32(out, crc ^ 0xffffffffu);
}
void writeCraftedPng(const std::string& path, std::uint32_t w, std::uint32_t h, const ms::image::Metadata& meta) {
    std::string png = "\x89PNG\r\n\x1a\n", ihdr;
    putBe32(ihdr, w);
    putBe32(ihdr, h);
    ihdr += std::string("\x08\x06\x00\x00\x00", 5);
    chunk(png, "IHDR", ihdr);
    for (const auto& [k, v] : meta) chunk(png, "tEXt", k + '\0' + v);
    chunk(png, "IDAT", std::string(64, '\0'));
    chunk(png, "IEND", "");
    std::ofstream(path, std::ios::binary) << png;
}
}  // namespace

// The clip's frame i is the single render at --time t0 + i/60: the same pixels, the same
// metadata, the same bytes.
TEST(Lecture, RecordedPngFramesEqualSingleRenders) {
    const std::string dir = ms::test::outputDir("lecture-record");
    fs::remove_all(dir + "/clip");
    const std::vector<std::string> state = {"--preset", "slerp-vs-euler", "--set",  "play=true",
                                            "--size",   "320x180",        "--no-ui"};
    auto args =
        std::vector<std::string>{gDemo, "--offscreen", "--record", dir + "/clip/", "--frames", "4", "--time", "0.25"};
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
    const auto r =
        runProcess({gDemo, "--offscreen", "--record", dir + "/x.mp4", "--frames", "2"}, {"PATH=/nonexistent"});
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
        const auto r = runProcess(
            {gDemo, "--offscreen", "--record", clip, "--frames", "6", "--size", "161x91", "--no-ui"}, {}, 120);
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
    const auto a = runProcess({gDemo, "--offscreen", "--preset", "gimbal-away", "--set", "camera_yaw=-47.25", "--lang",
                               "fr", "--size", "700x430", "--time", "0.5", "--screenshot", shot},
                              {}, 60);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const auto b = runProcess({gDemo, "--offscreen", "--from", shot, "--screenshot", again}, {}, 60);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(bytes(shot), bytes(again)) << "--from did not reproduce " << shot;
    EXPECT_EQ(metaValue(again, "language"), "fr");
    EXPECT_EQ(metaValue(again, "preset"), "gimbal-away");
}

// Preset names are kebab-case; rotations' were snake_case. The old names still open their preset:
// on the command line (a lecture's notes) and in an old screenshot's metadata (--from), whose
// new screenshot then records the new name and the same pixels.
TEST(Lecture, OldSnakeCaseNamesStillOpenTheirPreset) {
    const std::string dir = ms::test::outputDir("lecture-old-names");
    const std::string byNew = dir + "/new.png", byOld = dir + "/old.png", oldShot = dir + "/old-shot.png",
                      again = dir + "/again.png";
    const std::vector<std::string> common = {"--offscreen", "--size", "320x180"};
    auto shoot = [&](std::vector<std::string> args, const std::string& out) {
        args.insert(args.begin(), gDemo);
        args.insert(args.end(), common.begin(), common.end());
        args.insert(args.end(), {"--screenshot", out});
        const auto r = runProcess(args, {}, 60);
        EXPECT_EQ(r.exitCode, 0) << r.err;
    };
    shoot({"--preset", "gimbal-away"}, byNew);
    shoot({"--preset", "gimbal_away"}, byOld);
    EXPECT_EQ(metaValue(byOld, "preset"), "gimbal-away");
    EXPECT_EQ(ms::image::readPng(byOld).rgba, ms::image::readPng(byNew).rgba);
    // A screenshot an older build wrote: the same state, its preset under the old name.
    ms::image::Metadata meta;
    for (const auto& [k, v] : ms::image::readPngText(byNew)) meta.emplace_back(k, k == "preset" ? "gimbal_away" : v);
    ms::image::writePng(oldShot, ms::image::readPng(byNew), meta);
    const auto r = runProcess({gDemo, "--offscreen", "--from", oldShot, "--screenshot", again}, {}, 60);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(metaValue(again, "preset"), "gimbal-away");
    EXPECT_EQ(bytes(again), bytes(byNew)) << "--from an old name did not reproduce the preset";
    // An unknown name is still refused, the old spelling of nothing included.
    expectOneLineError(runProcess({gDemo, "--offscreen", "--preset", "gimbal_nowhere"}), 2,
                       "unknown preset 'gimbal_nowhere'");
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
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", other, "--preset", "cardan-xyz"}), 2, "--preset");
}

TEST(Lecture, TeachersPresetsFileLoadsAfterTheBuiltIns) {
    const std::string dir = ms::test::outputDir("lecture-presets");
    const std::string file = dir + "/mine.presets";
    std::ofstream(file)
        << "# lecture of Monday\n[lock, seen from the side]\nview=orientation\neuler_deg=0,90,0\ncamera_yaw=80\n";
    const auto list = runProcess({gDemo, "--presets", file, "--list-presets"});
    ASSERT_EQ(list.exitCode, 0) << list.err;
    const auto builtIn = list.out.find("compactness"), mine = list.out.find("lock, seen from the side");
    ASSERT_NE(mine, std::string::npos) << list.out;
    EXPECT_LT(builtIn, mine) << "the teacher's presets come after the built-in ones";
    // Its state is the one the --set syntax gives.
    const std::string a = dir + "/a.png", b = dir + "/b.png";
    ASSERT_EQ(runProcess({gDemo, "--offscreen", "--presets", file, "--preset", "lock, seen from the side", "--size",
                          "320x180", "--no-ui", "--screenshot", a})
                  .exitCode,
              0);
    ASSERT_EQ(runProcess({gDemo, "--offscreen", "--set", "euler_deg=0,90,0", "--set", "camera_yaw=80", "--size",
                          "320x180", "--no-ui", "--screenshot", b})
                  .exitCode,
              0);
    EXPECT_EQ(ms::image::readPng(a).rgba, ms::image::readPng(b).rgba);
    // The default file, under XDG_CONFIG_HOME.
    fs::create_directories(dir + "/xdg/mathsynth");
    fs::copy_file(file, dir + "/xdg/mathsynth/" + fs::path(gDemo).filename().string() + ".presets",
                  fs::copy_options::overwrite_existing);
    EXPECT_NE(
        runProcess({gDemo, "--list-presets"}, {"XDG_CONFIG_HOME=" + dir + "/xdg"}).out.find("lock, seen from the side"),
        std::string::npos);
    // Mistakes: FILE:LINE, exit 2, before any frame.
    const std::string bad = dir + "/bad.presets";
    std::ofstream(bad) << "[ok]\neuler_deg=0,90,0\n[typo]\neuler_dg=1,2,3\n";
    expectOneLineError(runProcess({gDemo, "--offscreen", "--presets", bad}), 2,
                       bad + ":4: unknown parameter 'euler_dg'");
    expectOneLineError(runProcess({gDemo, "--offscreen", "--presets", dir + "/missing.presets"}), 2, "does not exist");
}

// Regression: a typo in the default presets file (found under XDG_CONFIG_HOME, not named on the
// command line) closed the demo (exit 2) and, reached by a chapter switch, the lecture. Now the
// demo opens with its built-in presets; the error (FILE:LINE) is one line on stderr and a banner
// over the top of the scene: white on dark red where a clean run shows the scene's dark grey.
// The same file named by --presets stays a usage error, exit 2.
TEST(Lecture, ATypoInTheDefaultPresetsFileOpensTheDemoWithABanner) {
    const std::string dir = ms::test::outputDir("lecture-presets-typo");
    const std::string id = fs::path(gDemo).filename().string();
    fs::create_directories(dir + "/xdg/mathsynth");
    fs::create_directories(dir + "/none");
    const std::string file = dir + "/xdg/mathsynth/" + id + ".presets";
    std::ofstream(file) << "# my steps\n[ok]\neuler_deg=0,90,0\neuler_dg=1,2,3\n";
    const std::vector<std::string> xdg = {"XDG_CONFIG_HOME=" + dir + "/xdg"};
    const std::string clean = dir + "/clean.png", typo = dir + "/typo.png", report = dir + "/typo.json";
    const std::vector<std::string> view = {"--offscreen", "--size", "960x540"};
    auto args = [&](std::vector<std::string> more) {
        std::vector<std::string> a = {gDemo};
        a.insert(a.end(), view.begin(), view.end());
        a.insert(a.end(), more.begin(), more.end());
        return a;
    };
    ASSERT_EQ(runProcess(args({"--screenshot", clean}), {"XDG_CONFIG_HOME=" + dir + "/none"}).exitCode, 0);
    const auto r = runProcess(args({"--screenshot", typo, "--report", report}), xdg);
    ASSERT_EQ(r.exitCode, 0) << "a typo in the default presets file closed the demo: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "said once: " << r.err;
    EXPECT_NE(r.err.find(id + ": error: " + file + ":4: unknown parameter 'euler_dg'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("built-in presets"), std::string::npos) << r.err;
    // The banner: the scene's top strip (right of the panel) turned dark red, and only there.
    const ms::image::Image a = ms::image::readPng(clean), b = ms::image::readPng(typo);
    const int panel = std::stoi(metaValue(typo, "panel_width_px"));
    auto redShare = [&](const ms::image::Image& img, int y0, int y1) {
        int red = 0, all = 0;
        for (int y = y0; y < y1; y += 2)
            for (int x = panel + 40; x < img.width - 80; x += 3, ++all) {
                const std::uint8_t* p = img.at(x, y);
                red += p[0] > 100 && p[1] < 50 && p[2] < 50;
            }
        return double(red) / all;
    };
    EXPECT_LT(redShare(a, 14, 40), 0.05) << "the clean run has a red strip already";
    EXPECT_GT(redShare(b, 14, 40), 0.5) << "no banner at the top of the scene in " << typo;
    EXPECT_LT(redShare(b, b.height / 2, b.height - 40), 0.05) << "the banner covers the scene";
    EXPECT_EQ(a.rgba.size(), b.rgba.size());
    // The report lists it, as the banner shows it.
    const ms::test::Json j = ms::test::readJsonFile(report);
    ASSERT_EQ(j["notices"].items.size(), 1u);
    EXPECT_NE(j["notices"][0].string.find(file + ":4:"), std::string::npos) << j["notices"][0].string;
    // The built-in presets are there, the file's are not (its first, correct, one included).
    const auto list = runProcess({gDemo, "--list-presets"}, xdg);
    EXPECT_EQ(list.exitCode, 0) << list.err;
    EXPECT_NE(list.out.find("compactness"), std::string::npos) << list.out;
    EXPECT_EQ(("\n" + list.out).find("\nok "), std::string::npos) << list.out;
    // In French: the same line, translated.
    const auto fr = runProcess(args({"--screenshot", dir + "/typo-fr.png", "--lang", "fr"}), xdg);
    EXPECT_EQ(fr.exitCode, 0) << fr.err;
    EXPECT_NE(fr.err.find(id + ": erreur"), std::string::npos) << fr.err;
    EXPECT_NE(fr.err.find(file + ":4: paramètre inconnu"), std::string::npos) << fr.err;
    EXPECT_NE(fr.err.find("préréglages intégrés"), std::string::npos) << fr.err;
    // Named on the command line, the same file is a usage error.
    expectOneLineError(runProcess(args({"--presets", file}), xdg), 2, file + ":4: unknown parameter 'euler_dg'");
}

// The console in French: what a run wrote, with the decimal comma in its durations.
TEST(Lecture, ConsoleLinesAreFrenchWithTheDecimalComma) {
    const std::string dir = ms::test::outputDir("lecture-console-fr");
    fs::remove_all(dir + "/clip");
    const std::string shot = dir + "/shot.png";
    const auto s = runProcess({gDemo, "--offscreen", "--size", "64x48", "--lang", "fr", "--screenshot", shot});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    EXPECT_NE(s.out.find(": écrit : " + shot + " (64x48, "), std::string::npos) << s.out;
    const auto c = runProcess(
        {gDemo, "--offscreen", "--size", "64x48", "--lang", "fr", "--record", dir + "/clip/", "--frames", "3"});
    ASSERT_EQ(c.exitCode, 0) << c.err;
    EXPECT_NE(c.out.find("(3 images, 0,05 s)"), std::string::npos) << c.out;  // 3 frames at 60 a second
    const auto e = runProcess({gDemo, "--offscreen", "--size", "64x48", "--screenshot", dir + "/en.png"});
    EXPECT_NE(e.out.find(": wrote " + dir + "/en.png (64x48, "), std::string::npos) << e.out;
}

// A screenshot's metadata obeys the limits of the flags it stands for. Before,
// a 16000x16000 PNG rendered for 100 s at 4 GB, and bad ui_scale, language and
// panel_width_px values or a parameter given twice were silently taken or ignored.
TEST(Lecture, FromHoldsItsMetadataToTheFlagsLimits) {
    const std::string dir = ms::test::outputDir("lecture-from-limits");
    const std::string shot = dir + "/shot.png";
    ASSERT_EQ(runProcess({gDemo, "--offscreen", "--size", "64x64", "--screenshot", shot}).exitCode, 0);
    const ms::image::Metadata meta = ms::image::readPngText(shot);
    const ms::image::Image img = ms::image::readPng(shot);
    auto variant = [&](const std::string& name, const std::string& key, const std::string& value) {
        ms::image::Metadata m;
        for (const auto& [k, v] : meta) m.emplace_back(k, k == key ? value : v);
        ms::image::writePng(dir + "/" + name, img, m);
        return dir + "/" + name;
    };
    std::string alpha;  // the first parameter, given twice
    for (const auto& [k, v] : meta)
        if (alpha.empty() && k.rfind("param.", 0) == 0) alpha = k;
    ms::image::Metadata twice = meta;
    twice.emplace_back(alpha, "0");
    ms::image::writePng(dir + "/twice.png", img, twice);
    const std::pair<std::string, std::string> cases[] = {
        {variant("scale.png", "ui_scale", "100"), "its ui_scale '100' is refused: allowed a number from 0.5 to 4"},
        {variant("lang.png", "language", "xx"), "its language 'xx' is refused: allowed fr|en"},
        {variant("theme.png", "theme", "neon"), "its theme 'neon' is refused: allowed dark|light|contrast, as --theme"},
        {variant("panel.png", "panel_width_px", "-5"),
         "its panel_width_px '-5' is refused: allowed an integer from 0 to 8192"},
        {dir + "/twice.png", "its '" + alpha + "' is given twice"},
        {variant("long.png", "language", std::string(70000, 'x')), "has a text chunk of 70 kB: allowed at most 64 kB"},
    };
    for (const auto& [png, says] : cases)
        expectOneLineError(runProcess({gDemo, "--offscreen", "--from", png, "--screenshot", shot}), 2, says);
    // The header is read first: the pixels of a 16000x16000 image are never decoded.
    writeCraftedPng(dir + "/huge.png", 16000, 16000, meta);
    const auto t0 = std::chrono::steady_clock::now();
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", dir + "/huge.png", "--screenshot", shot}, {}, 30), 2,
                       "its size '16000x16000' is refused: allowed WxH with 16 <= W, H <= 8192");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
    expectOneLineError(runProcess({gDemo, "--offscreen", "--from", dir}), 2, "is a folder: allowed a regular file");
}

// Regression: a FIFO as presets file hung forever, /dev/zero grew memory by 250 MB/s, a folder
// was an empty file. Each is one line at once (a regression times out at 20 s).
TEST(Lecture, APresetsFileThatIsNotARegularFileIsRefusedAtOnce) {
    const std::string dir = ms::test::outputDir("lecture-presets-kinds");
    const std::string fifo = dir + "/fifo.presets";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    expectOneLineError(runProcess({gDemo, "--presets", fifo, "--list-presets"}, {}, 20), 2,
                       "presets file " + fifo + " is a FIFO: allowed a regular file");
    expectOneLineError(runProcess({gDemo, "--presets", "/dev/zero", "--list-presets"}, {}, 20), 2,
                       "presets file /dev/zero is a device: allowed a regular file");
    expectOneLineError(runProcess({gDemo, "--presets", dir, "--list-presets"}, {}, 20), 2,
                       "presets file " + dir + " is a folder: allowed a regular file");
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
        else if (std::string(argv[i]) == "--other" && i + 1 < argc) gOther = argv[++i];
    }
    return RUN_ALL_TESTS();
}
