// The files a run leaves behind: nothing the user did not name is deleted or
// overwritten, and a write that failed (a full disk) is an error with its cause, exit 1, the
// target left whole or absent, never "wrote". Each test reproduces one way a file could be lost.
//
// A full disk without root: the demo runs under `prlimit --fsize=N` (RLIMIT_FSIZE), so every
// write past N bytes fails with EFBIG ("File too large"), which is what ENOSPC does on a full
// filesystem; the demo ignores SIGXFSZ, so the write's error is what it sees.
#include <gtest/gtest.h>

#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/params.hpp"
#include "app/preset_file.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using ms::test::runProcess;

namespace {
std::string gDemo;       // homogeneous
std::string gProbeDemo;  // lighting (it has a pixel probe)

std::string bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A fresh, empty folder of this test's own.
std::string freshDir(const std::string& name) {
    const std::string dir = ms::test::outputDir("files/" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void expectOneLineError(const ms::test::ProcessResult& r, int code, const std::string& says) {
    EXPECT_EQ(r.exitCode, code) << r.err << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << "expected '" << says << "' in: " << r.err;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << "a failed write said 'wrote': " << r.out;
}

// argv run under a file-size limit of `limitBytes` (the full disk).
std::vector<std::string> underLimit(long limitBytes, std::vector<std::string> argv) {
    argv.insert(argv.begin(), {"prlimit", "--fsize=" + std::to_string(limitBytes), "--"});
    return argv;
}

// A real full disk (ENOSPC, as on a full filesystem, beside the RLIMIT_FSIZE runs above): this test
// binary re-runs itself as `--on-full-tmpfs DIR PROGRAM ARGS...`, which mounts a 64 KiB tmpfs over
// DIR in a mount namespace of its own, fills it to the last byte, runs PROGRAM with an argument
// vector (no shell), then prints how many files PROGRAM left there ("files left: N") and exits
// with PROGRAM's status. It needs root (CI runs as root); elsewhere the test says so and skips.
std::string gSelf;
std::vector<std::string> onFullTmpfs(const std::string& dir, std::vector<std::string> argv) {
    argv.insert(argv.begin(), {gSelf, "--on-full-tmpfs", dir});
    return argv;
}
int runOnFullTmpfs(int argc, char** argv) {  // argv: self --on-full-tmpfs DIR PROGRAM ARGS...
    if (argc < 4) return 2;
    if (::unshare(CLONE_NEWNS) != 0 || ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("tmpfs", argv[2], "tmpfs", 0, "size=64k") != 0) {
        std::perror("files_test: a 64 KiB tmpfs");
        return 3;
    }
    const std::string filler = std::string(argv[2]) + "/.filler";
    if (FILE* f = std::fopen(filler.c_str(), "wb")) {
        static const char block[512] = {};
        while (std::fwrite(block, 1, sizeof block, f) == sizeof block && std::fflush(f) == 0) {}
        std::fclose(f);
    }
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::execv(argv[3], argv + 3);
        std::perror("files_test: exec");
        ::_exit(4);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    int left = 0;
    for (const auto& e : fs::recursive_directory_iterator(argv[2]))
        left += e.is_regular_file() && e.path() != filler;
    std::printf("files left: %d\n", left);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool installed(const std::string& program) {
    for (const char* dir : {"/usr/bin/", "/usr/local/bin/", "/bin/"})
        if (::access((std::string(dir) + program).c_str(), X_OK) == 0) return true;
    return false;
}
}  // namespace

// Regression: 100 frames of an earlier clip in the folder, --record DIR/ --frames 3 deleted 97.
TEST(Files, RecordIntoAFolderThatHoldsFramesIsRefusedAndKeepsThemAll) {
    const std::string dir = freshDir("record-full-folder");
    for (int i = 0; i < 100; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame-%05d.png", i);
        put(dir + name, "the user's frame " + std::to_string(i));
    }
    const auto r = runProcess({gDemo, "--offscreen", "--size", "64x48", "--record", dir + "/", "--frames", "3"});
    expectOneLineError(r, 2, "not empty");
    EXPECT_NE(r.err.find("frame-00000.png and 99 more"), std::string::npos) << r.err;
    int kept = 0;
    for (int i = 0; i < 100; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame-%05d.png", i);
        kept += bytes(dir + name) == "the user's frame " + std::to_string(i);
    }
    EXPECT_EQ(kept, 100);
    // An empty folder, given with or without the slash, or a new one, takes the frames.
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto ok = runProcess({gDemo, "--offscreen", "--size", "64x48", "--record", dir, "--frames", "2"});
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_TRUE(fs::exists(dir + "/frame-00001.png"));
}

// Regression: a path without an extension silently counted as a folder.
TEST(Files, RecordPathWithoutExtensionIsRefused) {
    const std::string dir = freshDir("record-no-extension");
    const auto r = runProcess({gDemo, "--offscreen", "--size", "64x48", "--record", dir + "/clip", "--frames", "2"});
    expectOneLineError(r, 2, "ending in /");
    EXPECT_FALSE(fs::exists(dir + "/clip"));
}

// Regression: an offscreen run with only --report (or --probe) overwrote ./DEMO.png.
TEST(Files, ReportOrProbeAloneWritesNoScreenshotInTheCurrentFolder) {
    const std::string dir = freshDir("no-demo-png");
    const std::string demoPng = dir + "/" + fs::path(gDemo).filename().string() + ".png";
    const std::string probePng = dir + "/" + fs::path(gProbeDemo).filename().string() + ".png";
    put(demoPng, "the user's picture");
    put(probePng, "the user's picture");
    // `env -C DIR`: the demo runs in that folder (runProcess keeps the test's).
    const auto r = runProcess({"env", "-C", dir, gDemo, "--offscreen", "--size", "64x48", "--report", "r.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir + "/r.json"));
    EXPECT_EQ(bytes(demoPng), "the user's picture") << r.out;
    const auto p = runProcess({"env", "-C", dir, gProbeDemo, "--offscreen", "--size", "64x48", "--probe", "40,20"});
    EXPECT_EQ(p.exitCode, 0) << p.err;
    EXPECT_EQ(bytes(probePng), "the user's picture") << p.out;
    // A plain offscreen run still writes it, as documented.
    fs::remove(demoPng);
    const auto plain = runProcess({"env", "-C", dir, gDemo, "--offscreen", "--size", "64x48"});
    EXPECT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_TRUE(fs::exists(demoPng));
}

// Regression: F12 twice in one second wrote one file and said "wrote" twice. F12 writes through
// writeFileNew(numberedName(stem, ".png", i)): the second shot gets "-2", the first stays.
TEST(Files, TwoShotsWithTheSameStampGiveTwoFiles) {
    const std::string dir = freshDir("f12");
    const std::string stem = dir + "/homogeneous-20260312-101500";
    auto name = [&](int i) { return ms::numberedName(stem, ".png", i); };
    const std::string a = ms::writeFileNew(name, "first shot");
    const std::string b = ms::writeFileNew(name, "second shot");
    EXPECT_EQ(a, stem + ".png");
    EXPECT_EQ(b, stem + "-2.png");
    EXPECT_EQ(bytes(a), "first shot");
    EXPECT_EQ(bytes(b), "second shot");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 2) << "no temporary file is left behind";
}

// Regression: --screenshot on a full disk left a truncated PNG ("disk full?", no cause).
TEST(Files, ScreenshotOnAFullDiskIsAnErrorWithItsCauseAndLeavesNoFile) {
    const std::string dir = freshDir("full-png");
    const std::string shot = dir + "/s.png";
    put(shot, "the previous screenshot");
    const auto r = runProcess(underLimit(20000, {gDemo, "--offscreen", "--size", "640x480", "--screenshot", shot}));
    expectOneLineError(r, 1, "cannot write " + shot + ": File too large");
    EXPECT_EQ(bytes(shot), "the previous screenshot") << "the target is whole or untouched";
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1) << "the temporary file is removed";
}

// Regression: --report on a full disk left a 0-byte JSON.
TEST(Files, ReportOnAFullDiskIsAnErrorWithItsCause) {
    const std::string dir = freshDir("full-json");
    const std::string report = dir + "/r.json";
    const auto r = runProcess(underLimit(1000, {gDemo, "--offscreen", "--size", "64x48", "--report", report}));
    expectOneLineError(r, 1, "cannot write " + report + ": File too large");
    EXPECT_FALSE(fs::exists(report));
    EXPECT_TRUE(fs::is_empty(dir));
}

// PNG frames on a full disk: the first frame that cannot be written stops the run with its
// cause (the earlier build was killed by SIGXFSZ, leaving a truncated frame).
TEST(Files, FramesOnAFullDiskStopWithTheCause) {
    const std::string dir = freshDir("full-frames");
    const auto r = runProcess(
        underLimit(20000, {gDemo, "--offscreen", "--size", "640x480", "--record", dir + "/f/", "--frames", "3"}));
    expectOneLineError(r, 1, "cannot write " + dir + "/f/frame-00000.png: File too large");
    EXPECT_TRUE(fs::is_empty(dir + "/f")) << "no partial frame is left";
}

// Regression: --record c.mp4 --frames 200 on a full disk exited 0 with "wrote … (200 frames)" for
// a corrupt 12 KB file (ffmpeg said "No space left on device" and still exited 0).
TEST(Files, ClipOnAFullDiskIsAnErrorWithItsCauseAndLeavesNoFile) {
    ASSERT_TRUE(installed("ffmpeg") && installed("ffprobe")) << "./run installs ffmpeg: the clip writer is tested";
    const std::string dir = freshDir("full-clip");
    for (const char* ext : {".mp4", ".gif"}) {
        const std::string clip = dir + "/c" + ext;
        const auto r = runProcess(
            underLimit(12288, {gDemo, "--offscreen", "--size", "320x240", "--record", clip, "--frames", "200"}), {},
            120);
        expectOneLineError(r, 1, "cannot write " + clip + ": ");
        EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(clip));
        EXPECT_TRUE(fs::is_empty(dir)) << "the partial file is removed";
    }
}

// The same writers on a real full filesystem (a full 64 KiB tmpfs): ENOSPC, "No space left on
// device", exit 1, no file left there, never "wrote".
TEST(Files, EveryWriterOnAFullTmpfsSaysNoSpaceAndLeavesNoFile) {
    if (::geteuid() != 0)
        GTEST_SKIP() << "a tmpfs of the test's own needs root (CI runs as root); the RLIMIT_FSIZE tests cover the rest";
    const std::string dir = freshDir("tmpfs");
    struct Writer {
        const char* what;
        std::vector<std::string> args;
        std::string target;
    };
    const std::vector<Writer> writers = {
        {"screenshot", {"--offscreen", "--size", "640x480", "--screenshot", dir + "/s.png"}, dir + "/s.png"},
        {"report", {"--offscreen", "--size", "64x48", "--report", dir + "/r.json"}, dir + "/r.json"},
        {"frames",
         {"--offscreen", "--size", "64x48", "--record", dir + "/f/", "--frames", "3"},
         dir + "/f/frame-00000.png"},
        {"clip", {"--offscreen", "--size", "64x48", "--record", dir + "/c.mp4", "--frames", "20"}, dir + "/c.mp4"},
    };
    for (const Writer& w : writers) {
        SCOPED_TRACE(w.what);
        std::vector<std::string> argv = {gDemo};
        argv.insert(argv.end(), w.args.begin(), w.args.end());
        const auto r = runProcess(onFullTmpfs(dir, argv), {}, 120);
        ASSERT_NE(r.exitCode, 3) << "could not mount the tmpfs: " << r.err;
        EXPECT_EQ(r.exitCode, 1) << r.err << r.out;
        EXPECT_NE(r.err.find("cannot "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(w.target), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("files left: 0"), std::string::npos) << "a partial or temporary file was left: " << r.out;
    }
}

// Regression: two windows saving at once both appended [mine 1]; the file then failed to load and
// the demo refused to start. Eight savers at once, each suggesting "mine 1": eight names, and
// the file loads.
TEST(Files, PresetsSavedAtOnceGetUniqueNamesAndTheFileLoads) {
    const std::string dir = freshDir("presets-race");
    const std::string path = dir + "/rig.presets";
    constexpr int kSavers = 8;
    std::vector<pid_t> savers;
    for (int i = 0; i < kSavers; ++i) {
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            int code = 0;
            try {
                ms::savePreset(path, "rig", {"mine 1", "mine 1", {{"n", std::to_string(i + 1)}}, ""}, {}, true);
            } catch (...) {
                code = 1;
            }
            _exit(code);
        }
        savers.push_back(pid);
    }
    for (pid_t pid : savers) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    int n = 2;
    ms::Params params;
    params.addInt("n", &n, 2, 1, 9);
    std::vector<ms::Preset> loaded;
    ASSERT_NO_THROW(loaded = ms::readPresetsFile(path, params)) << bytes(path);
    ASSERT_EQ(loaded.size(), size_t(kSavers));
    std::set<std::string> names, values;
    for (const auto& p : loaded) {
        names.insert(p.name);
        ASSERT_EQ(p.values.size(), 1u);
        values.insert(p.values[0].second);
    }
    EXPECT_EQ(names.size(), size_t(kSavers));
    EXPECT_TRUE(names.count("mine 1") && names.count("mine 8"));
    EXPECT_EQ(values.size(), size_t(kSavers)) << "every saver's values are in the file";
    // A name the user typed is never renumbered: taken, it is refused.
    EXPECT_THROW(ms::savePreset(path, "rig", {"mine 3", "mine 3", {}, ""}, {}, false), ms::RuntimeError);
}

// Saving a preset on a full disk: an error with its cause, and the file as it was (it loads).
TEST(Files, PresetSavedOnAFullDiskIsAnErrorAndTheFileStaysWhole) {
    const std::string dir = freshDir("presets-full");
    const std::string path = dir + "/rig.presets";
    ms::savePreset(path, "rig", {"mine 1", "mine 1", {{"n", "3"}}, ""}, {}, true);
    const std::string before = bytes(path);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const rlimit limit{rlim_t(before.size() + 8), rlim_t(before.size() + 8)};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        try {
            ms::savePreset(path, "rig", {"mine 2", "mine 2", {{"n", "4"}, {"n_long_name_that_does_not_fit", "5"}}, ""},
                           {}, true);
        } catch (const ms::RuntimeError& e) {
            const std::string what = e.what();
            _exit(what.find(path) != std::string::npos && what.find("File too large") != std::string::npos ? 0 : 2);
        }
        _exit(1);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the save said nothing; 2: the error did not name the file and the cause";
    EXPECT_EQ(bytes(path), before);
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1) << "the temporary file is removed";
}

int main(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "--on-full-tmpfs") return runOnFullTmpfs(argc, argv);
    gSelf = fs::read_symlink("/proc/self/exe").string();
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--demo" && i + 1 < argc) gDemo = argv[++i];
        else if (std::string(argv[i]) == "--probe-demo" && i + 1 < argc) gProbeDemo = argv[++i];
    }
    if (gDemo.empty() || gProbeDemo.empty()) {
        std::fprintf(stderr, "usage: files_test --demo PATH --probe-demo PATH\n");
        return 2;
    }
    return RUN_ALL_TESTS();
}
