// The lecture hall, as a teacher drives it, in a real X server (run under
// `xvfb-run -s "-screen 0 1920x1080x24"`): keys typed with xdotool (XTEST), the
// screen read back with XGetImage on the root window, so every check sees what
// the room would see — not the demo's own idea of its framebuffer.
//   lecture_hall_test --bin-dir DIR (the demos' folder)
#include <gtest/gtest.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "image/image.hpp"
#include "process.hpp"
#include "ui/imgui_compat.hpp"

namespace fs = std::filesystem;

namespace {
std::string gBinDir;

void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// F12 writes a shot through a hidden temporary file, then renames it: a shot is complete once it
// has its name.
bool isFinishedShot(const fs::path& p) {
    const std::string name = p.filename().string();
    return !name.empty() && name.front() != '.' && p.extension() == ".png";
}

// The test's own output folder `name` (ms::test::outputDir), its files from an earlier run removed.
std::string emptyOutputDir(const std::string& name) {
    const std::string dir = ms::test::outputDir(name);
    for (const auto& f : fs::directory_iterator(dir)) fs::remove(f.path());
    return dir;
}

// The first finished shot in `dir`, waited for up to 10 s ("" if none came).
std::string waitShot(const std::string& dir) {
    for (int i = 0; i < 40; ++i, sleepMs(250))
        for (const auto& f : fs::directory_iterator(dir))
            if (isFinishedShot(f.path())) return f.path().string();
    return "";
}

// A demo running in the background, in its own folder (F12 writes there), killed at the end.
class Demo {
public:
    // `out`: a file in `dir` for what it prints on both streams (else the test's own output).
    Demo(const std::string& name, std::vector<std::string> args, const std::string& dir, const std::string& out = "") {
        args.insert(args.begin(), gBinDir + "/" + name);
        pid_ = fork();
        if (pid_ == 0) {
            if (::chdir(dir.c_str()) != 0) _exit(126);
            if (!out.empty() && (!std::freopen(out.c_str(), "w", stdout) || dup2(fileno(stdout), 2) < 0)) _exit(126);
            for (const char* v : {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"}) unsetenv(v);
            setenv("MATHSYNTH_GL_DEBUG", "1", 1);
            std::vector<char*> argv;
            for (auto& a : args) argv.push_back(a.data());
            argv.push_back(nullptr);
            execv(argv[0], argv.data());
            _exit(127);
        }
    }
    ~Demo() {
        if (pid_ > 0 && !exited_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
    }
    pid_t pid() const { return pid_; }
    // Waits for the process to end (e.g. after Esc); -1 on a timeout or a signal.
    int wait(int timeoutSec) {
        for (int i = 0; i <= timeoutSec * 20; ++i) {
            int status = 0;
            if (waitpid(pid_, &status, WNOHANG) == pid_) {
                exited_ = true;
                return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            }
            sleepMs(50);
        }
        return -1;
    }

private:
    pid_t pid_ = -1;
    bool exited_ = false;
};

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

// xdotool's answer, trimmed ("" on failure).
std::string xdotool(const std::vector<std::string>& args, int timeoutSec = 30) {
    std::vector<std::string> argv = {"xdotool"};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = ms::test::runProcess(argv, {}, timeoutSec);
    return r.exitCode == 0 ? trim(r.out) : "";
}

// The id of the visible window whose title starts with `title`, waited for.
std::string waitWindow(const std::string& title, int timeoutSec = 60) {
    for (int i = 0; i < timeoutSec * 4; ++i) {
        const std::string ids = xdotool({"search", "--onlyvisible", "--name", "^" + title}, 5);
        if (!ids.empty()) return ids.substr(0, ids.find('\n'));
        sleepMs(250);
    }
    return "";
}

// Keys go where the pointer is (no window manager under Xvfb): point at the window, then type.
void press(const std::string& window, const std::string& keys) {
    xdotool({"mousemove", "--window", window, "40", "40"});
    xdotool({"windowfocus", "--sync", window});
    xdotool({"key", "--delay", "80", keys});
    sleepMs(300);
}

struct Geometry {
    int x = -1, y = -1, w = -1, h = -1;
};
Geometry geometry(const std::string& window) {
    Geometry g;
    const std::string out = xdotool({"getwindowgeometry", "--shell", window});
    std::sscanf(out.c_str() + out.find("X="), "X=%d\nY=%d\nWIDTH=%d\nHEIGHT=%d", &g.x, &g.y, &g.w, &g.h);
    return g;
}

// What the screen shows in [x, x + w) x [y, y + h): the root window read back from the X server.
ms::image::Image screenRect(Display* d, int x0, int y0, int w, int h) {
    ms::image::Image img;
    XImage* x = XGetImage(d, DefaultRootWindow(d), x0, y0, unsigned(w), unsigned(h), AllPlanes, ZPixmap);
    if (!x) return img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * size_t(h) * 4);
    // 32-bit pixels are read from the image's rows directly: fast enough for ~20 reads a second.
    const bool direct = x->bits_per_pixel == 32 && x->byte_order == LSBFirst;
    for (int y = 0; y < h; ++y)
        for (int xx = 0; xx < w; ++xx) {
            const unsigned long p = direct ? *reinterpret_cast<const std::uint32_t*>(
                                                 x->data + size_t(y) * size_t(x->bytes_per_line) + size_t(xx) * 4)
                                           : XGetPixel(x, xx, y);
            std::uint8_t* o = &img.rgba[(size_t(y) * size_t(w) + size_t(xx)) * 4];
            o[0] = std::uint8_t((p & x->red_mask) >> 16);
            o[1] = std::uint8_t((p & x->green_mask) >> 8);
            o[2] = std::uint8_t(p & x->blue_mask);
            o[3] = 255;
        }
    XDestroyImage(x);
    return img;
}

// The whole screen.
ms::image::Image screen() {
    Display* d = XOpenDisplay(nullptr);
    if (!d) return {};
    XWindowAttributes a{};
    XGetWindowAttributes(d, DefaultRootWindow(d), &a);
    ms::image::Image img = screenRect(d, 0, 0, a.width, a.height);
    XCloseDisplay(d);
    return img;
}

// The screen once `done` holds for it, read again and again for up to `timeoutSec` (a software
// renderer on a loaded machine can take a while for a 1920x1080 frame); the last one otherwise.
ms::image::Image screenWhen(const std::function<bool(const ms::image::Image&)>& done, int timeoutSec = 20) {
    ms::image::Image s = screen();
    for (int i = 0; i < timeoutSec * 4 && !done(s); ++i) {
        sleepMs(250);
        s = screen();
    }
    return s;
}

// Pixels in [x0, x1) x [y0, y1) for which `test` holds.
long count(const ms::image::Image& img, int x0, int y0, int x1, int y1,
           const std::function<bool(const std::uint8_t*)>& test) {
    long n = 0;
    for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x)
            if (test(img.at(x, y))) ++n;
    return n;
}
bool notBlack(const std::uint8_t* p) { return p[0] > 8 || p[1] > 8 || p[2] > 8; }
bool light(const std::uint8_t* p) { return p[0] > 200 && p[1] > 200 && p[2] > 200; }

std::string saveShot(const ms::image::Image& img, const std::string& name) {
    const std::string path = ms::test::outputDir("lecture_hall") + "/" + name + ".png";
    ms::image::writePng(path, img);
    return path;
}

// Pixels where two pictures of one size differ by more than a little (sum over R, G, B > 24).
long differing(const ms::image::Image& a, const ms::image::Image& b) {
    long n = 0;
    for (size_t i = 0; i + 3 < std::min(a.rgba.size(), b.rgba.size()); i += 4) {
        int sum = 0;
        for (size_t c = 0; c < 3; ++c) sum += std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
        n += sum > 24 ? 1 : 0;
    }
    return n;
}

#define NEED_X()                                                                                   \
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: run under xvfb-run (apt-get install xvfb xauth)"; \
    if (!fs::exists("/usr/bin/xdotool")) GTEST_SKIP() << "xdotool is not installed (apt-get install xdotool)"

}  // namespace

// F11 makes the framebuffer take the screen's size (the PNG F12 writes is the framebuffer),
// and the picture covers the whole screen; F11 again gives the window back.
TEST(LectureHall, F11TogglesFullScreen) {
    NEED_X();
    const std::string dir = emptyOutputDir("lecture_hall/f11");
    Demo demo("homogeneous", {"--size", "960x540", "--window-pos", "50,40"}, dir);
    const std::string w = waitWindow("mathsynth 1.1");
    ASSERT_FALSE(w.empty()) << "no demo window appeared";
    press(w, "F11");
    press(w, "F12");
    const std::string shot = waitShot(dir);
    ASSERT_FALSE(shot.empty()) << "F12 wrote no screenshot in " << dir;
    const ms::image::Image fb = ms::image::readPng(shot);
    EXPECT_EQ(fb.width, 1920);
    EXPECT_EQ(fb.height, 1080);
    const ms::image::Image full =
        screenWhen([](const ms::image::Image& s) { return notBlack(s.at(1910, 1070)) && notBlack(s.at(5, 5)); });
    saveShot(full, "f11-fullscreen");
    // The Xvfb root is black: a full-screen demo leaves no black corner.
    EXPECT_TRUE(notBlack(full.at(1910, 1070)) && notBlack(full.at(5, 5))) << "the demo does not cover the screen";
    press(w, "F11");
    Geometry g = geometry(w);
    for (int i = 0; i < 40 && g.w != 960; ++i, sleepMs(250)) g = geometry(w);
    EXPECT_EQ(g.w, 960);
    EXPECT_EQ(g.h, 540);
    EXPECT_EQ(g.x, 50);
    EXPECT_EQ(g.y, 40);
    press(w, "Escape");
    EXPECT_EQ(demo.wait(30), 0);
}

TEST(LectureHall, FullscreenFlagStartsFullScreen) {
    NEED_X();
    const std::string dir = ms::test::outputDir("lecture_hall/fullscreen");
    const std::string png = dir + "/shot.png";
    fs::remove(png);
    const auto r =
        ms::test::runProcess({gBinDir + "/transforms", "--fullscreen", "--frames", "3", "--screenshot", png}, {}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ms::image::Image fb = ms::image::readPng(png);
    EXPECT_EQ(fb.width, 1920);
    EXPECT_EQ(fb.height, 1080);
}

// B blanks the screen to black, and back; '.' does the same (what clickers send).
TEST(LectureHall, BBlanksAndBack) {
    NEED_X();
    const std::string dir = ms::test::outputDir("lecture_hall/blank");
    Demo demo("lighting", {"--size", "1280x720", "--window-pos", "0,0"}, dir);
    const std::string w = waitWindow("mathsynth 3.1");
    ASSERT_FALSE(w.empty());
    press(w, "Home");
    const auto lit = [](const ms::image::Image& s) { return count(s, 0, 0, 1280, 720, notBlack); };
    const auto shown = [&](const ms::image::Image& s) { return lit(s) > 1280 * 720 / 2; };
    const auto black = [&](const ms::image::Image& s) { return lit(s) == 0; };
    const ms::image::Image before = screenWhen(shown);
    EXPECT_TRUE(shown(before)) << "the demo drew nothing: " << saveShot(before, "blank-before");
    press(w, "b");
    const ms::image::Image blank = screenWhen(black);
    EXPECT_TRUE(black(blank)) << lit(blank) << " pixels left on screen by B: " << saveShot(blank, "blank-on");
    press(w, "b");
    EXPECT_TRUE(shown(screenWhen(shown))) << "B again did not bring the picture back";
    press(w, "period");
    EXPECT_TRUE(black(screenWhen(black))) << "'.' did not blank";
    press(w, "period");
    EXPECT_TRUE(shown(screenWhen(shown))) << "'.' again did not bring the picture back";
}

// L shows the step's title and caption large over the scene: light text appears in the
// band at the bottom of the scene, and stays with the panel hidden (F1).
TEST(LectureHall, LectureCaptionShows) {
    NEED_X();
    const std::string dir = ms::test::outputDir("lecture_hall/lecture");
    // Right after the previous test's demo was killed, an X connection is now and then refused
    // ("Failed to open display"): a demo that exits before its window appears is started again.
    std::unique_ptr<Demo> demo;
    std::string w;
    for (int attempt = 0; attempt < 3 && w.empty(); ++attempt) {
        sleepMs(1000 * attempt);
        demo = std::make_unique<Demo>(
            "homogeneous", std::vector<std::string>{"--size", "1280x720", "--window-pos", "0,0", "--preset", "sum"},
            dir);
        for (int i = 0; i < 120 && w.empty() && demo->wait(0) == -1; ++i, sleepMs(250))
            w = waitWindow("mathsynth 1.1", 1);
    }
    ASSERT_FALSE(w.empty());
    // The band: the bottom fifth of the scene, right of the panel (430 px at scale 1).
    const auto band = [](const ms::image::Image& s, int x0) { return count(s, x0, 720 - 150, 1280, 720, light); };
    const ms::image::Image plain =
        screenWhen([](const ms::image::Image& s) { return count(s, 0, 0, 1280, 720, notBlack) > 1280 * 720 / 2; });
    const long before = band(plain, 440);
    press(w, "l");
    const ms::image::Image caption = screenWhen([&](const ms::image::Image& s) { return band(s, 440) > before + 500; });
    saveShot(caption, "lecture-on");
    EXPECT_GT(band(caption, 440), before + 500) << "no caption text in the band: " << saveShot(plain, "lecture-off");
    press(w, "F1");
    // Without the panel the scene and its band span the whole width: text now starts left of x = 440.
    const long leftBefore = count(plain, 0, 720 - 150, 440, 720, light);
    const auto left = [&](const ms::image::Image& s) { return count(s, 0, 720 - 150, 440, 720, light); };
    const ms::image::Image noPanel = screenWhen([&](const ms::image::Image& s) { return left(s) > leftBefore + 300; });
    saveShot(noPanel, "lecture-no-panel");
    EXPECT_GT(left(noPanel), leftBefore + 300) << "the caption went with the panel";
    EXPECT_GT(band(noPanel, 0), before + 500);
    press(w, "l");
    const long shownText = band(caption, 440);
    EXPECT_LT(band(screenWhen([&](const ms::image::Image& s) { return band(s, 440) < shownText - 500; }), 440),
              shownText - 500)
        << "L again did not hide the caption";
}

// Ctrl+PageDown replaces the program by the next chapter's (execv: the same process id),
// which opens where the window was, at its size; Ctrl+PageUp comes back.
TEST(LectureHall, ChapterSwitchReplacesTheProcess) {
    NEED_X();
    const std::string dir = ms::test::outputDir("lecture_hall/chapters");
    Demo demo("homogeneous", {"--size", "960x540", "--window-pos", "120,90"}, dir);
    const std::string w1 = waitWindow("mathsynth 1.1");
    ASSERT_FALSE(w1.empty());
    EXPECT_EQ(xdotool({"getwindowpid", w1}), std::to_string(demo.pid()));
    press(w1, "ctrl+Next");
    const std::string w2 = waitWindow("mathsynth 1.2");
    ASSERT_FALSE(w2.empty()) << "the next chapter's window did not appear";
    EXPECT_EQ(xdotool({"getwindowpid", w2}), std::to_string(demo.pid())) << "the process was not replaced";
    EXPECT_TRUE(waitWindow("mathsynth 1.1", 1).empty()) << "the first chapter's window is still open";
    const Geometry g = geometry(w2);
    EXPECT_EQ(g.x, 120);
    EXPECT_EQ(g.y, 90);
    EXPECT_EQ(g.w, 960);
    EXPECT_EQ(g.h, 540);
    press(w2, "ctrl+Prior");
    const std::string back = waitWindow("mathsynth 1.1");
    ASSERT_FALSE(back.empty()) << "Ctrl+PageUp did not come back";
    EXPECT_EQ(xdotool({"getwindowpid", back}), std::to_string(demo.pid()));
    press(back, "Escape");
    EXPECT_EQ(demo.wait(30), 0);
}

// Full screen and the language survive the switch.
TEST(LectureHall, ChapterSwitchKeepsFullScreenAndLanguage) {
    NEED_X();
    const std::string dir = ms::test::outputDir("lecture_hall/chapters-fs");
    Demo demo("rotations", {"--fullscreen", "--lang", "fr", "--lecture"}, dir);
    const std::string w = waitWindow("mathsynth 2");
    ASSERT_FALSE(w.empty());
    press(w, "ctrl+Next");
    const std::string next = waitWindow("mathsynth 3.1");
    ASSERT_FALSE(next.empty());
    const Geometry g = geometry(next);
    EXPECT_EQ(g.w, 1920);
    EXPECT_EQ(g.h, 1080);
    EXPECT_NE(xdotool({"getwindowname", next}).find("Calcul d'illumination"), std::string::npos)
        << "not in French: " << xdotool({"getwindowname", next});
}

// A shortcut keeps Ctrl as it was at its press. On a slow frame, Ctrl+PageDown's press and Ctrl's
// release (let go first) are read in one frame: ImGui's own Ctrl (1.87 on) is then already up,
// and the chapter switch was a preset step (Debian 13). Here GLFW's events themselves, in that
// order, into the app's key queue (a window of its own, never shown).
TEST(LectureHall, AShortcutKeepsCtrlAsItWasAtItsPress) {
    NEED_X();
    ASSERT_EQ(glfwInit(), GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(64, 64, "keys", nullptr, nullptr);
    ASSERT_NE(window, nullptr);
    {
        ms::ui::compat::ShortcutKeys keys(window);
        GLFWkeyfun queue = glfwSetKeyCallback(window, nullptr);  // the queue's callback, put back
        glfwSetKeyCallback(window, queue);
        ASSERT_NE(queue, nullptr);
        queue(window, GLFW_KEY_LEFT_CONTROL, 37, GLFW_PRESS, 0);
        queue(window, GLFW_KEY_PAGE_DOWN, 117, GLFW_PRESS, GLFW_MOD_CONTROL);
        queue(window, GLFW_KEY_LEFT_CONTROL, 37, GLFW_RELEASE, GLFW_MOD_CONTROL);
        queue(window, GLFW_KEY_PAGE_DOWN, 117, GLFW_RELEASE, 0);
        queue(window, GLFW_KEY_PAGE_UP, 112, GLFW_PRESS, 0);  // then a plain PageUp
        const auto pressed = keys.take({GLFW_KEY_PAGE_DOWN, GLFW_KEY_PAGE_UP});
        ASSERT_EQ(pressed.size(), 2u);
        EXPECT_EQ(pressed[0].key, GLFW_KEY_PAGE_DOWN);
        EXPECT_TRUE(pressed[0].ctrl) << "Ctrl+PageDown read without its Ctrl";
        EXPECT_EQ(pressed[1].key, GLFW_KEY_PAGE_UP);
        EXPECT_FALSE(pressed[1].ctrl);
        EXPECT_TRUE(keys.take({GLFW_KEY_PAGE_DOWN, GLFW_KEY_PAGE_UP}).empty()) << "a press taken twice";
    }
    glfwDestroyWindow(window);
    glfwTerminate();
}

// F3 cycles the theme (dark, light, contrast); the chapter switch keeps it; F12's PNG records it.
TEST(LectureHall, F3CyclesTheThemeAndTheChapterSwitchKeepsIt) {
    NEED_X();
    const std::string dir = emptyOutputDir("lecture_hall/theme");
    auto shotOf = [&](const std::string& prefix) {
        std::string shot;
        for (int i = 0; i < 40 && shot.empty(); ++i, sleepMs(250))
            for (const auto& f : fs::directory_iterator(dir))
                if (f.path().filename().string().rfind(prefix, 0) == 0) shot = f.path().string();
        std::string theme;
        if (!shot.empty())
            for (const auto& [k, v] : ms::image::readPngText(shot))
                if (k == "theme") theme = v;
        return theme;
    };
    Demo demo("homogeneous", {"--size", "640x360"}, dir);
    const std::string w = waitWindow("mathsynth 1.1");
    ASSERT_FALSE(w.empty());
    press(w, "F3");
    press(w, "F3");
    press(w, "F12");
    EXPECT_EQ(shotOf("homogeneous-"), "contrast");
    press(w, "ctrl+Next");
    const std::string next = waitWindow("mathsynth 1.2");
    ASSERT_FALSE(next.empty());
    press(next, "F12");
    EXPECT_EQ(shotOf("transforms-"), "contrast") << "the next chapter did not keep the theme";
    press(next, "Escape");
    EXPECT_EQ(demo.wait(30), 0);
}

// A monitor that does not exist: exit 2 and one line naming how many there are.
TEST(LectureHall, MonitorOutOfRange) {
    NEED_X();
    const auto r = ms::test::runProcess({gBinDir + "/homogeneous", "--monitor", "3"}, {}, 60);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("no monitor 3: this display has 1 monitor"), std::string::npos) << r.err;
}

// The chooser (`./run` with a display): six cards, each with the picture its demo rendered and
// its summary; pressing a chapter's number replaces the chooser by that demo (same process).
TEST(LectureHall, ChooserShowsTheChaptersAndOpensOne) {
    NEED_X();
    const std::string dir = ms::test::outputDir("lecture_hall/chooser");
    const std::string png = dir + "/chooser.png";
    fs::remove(png);
    const auto r =
        ms::test::runProcess({gBinDir + "/mathsynth", "--lang", "fr", "--screenshot", png, "--frames", "5"}, {}, 300);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // Each picture is the demo's own render, in the chooser's language (English with dot
    // decimals in the French chooser) and at the card's size on screen: a real image, not a flat
    // placeholder. The cache's file names carry the language and the size.
    const fs::path thumbs = fs::path(gBinDir).parent_path() / "thumbnails";
    auto picture = [&](const std::string& id, const std::string& lang) {
        fs::path newest;
        for (const auto& e : fs::directory_iterator(thumbs))
            if (e.path().filename().string().rfind(id + "." + lang + ".", 0) == 0 &&
                (newest.empty() || fs::last_write_time(e.path()) > fs::last_write_time(newest)))
                newest = e.path();
        return newest;
    };
    for (const char* id : {"homogeneous", "transforms", "projections", "rotations", "lighting", "shading"}) {
        const fs::path t = picture(id, "fr");
        ASSERT_FALSE(t.empty()) << "no French picture of " << id << " in " << thumbs;
        ms::image::PngHeader size;
        std::string language;
        for (const auto& [k, v] : ms::image::readPngText(t.string(), &size))
            if (k == "language") language = v;
        EXPECT_EQ(language, "fr") << t;
        // A third of the 1280-pixel window, less the margins: drawn 1:1, wider than the old 384.
        EXPECT_GT(size.width, 384) << t;
        EXPECT_LT(size.width, 1280 / 3) << t;
        EXPECT_NEAR(double(size.width) / size.height, 16.0 / 9.0, 0.02) << t;
        const ms::image::Image img = ms::image::readPng(t.string());
        const std::uint8_t* first = img.at(0, 0);
        EXPECT_GT(count(img, 0, 0, img.width, img.height,
                        [&](const std::uint8_t* p) { return std::memcmp(p, first, 3) != 0; }),
                  1000)
            << id << "'s picture is flat";
    }
    // The English chooser has pictures of its own, beside the French ones.
    const std::string pngEn = dir + "/chooser-en.png";
    ASSERT_EQ(
        ms::test::runProcess({gBinDir + "/mathsynth", "--lang", "en", "--screenshot", pngEn, "--frames", "2"}, {}, 300)
            .exitCode,
        0);
    EXPECT_FALSE(picture("lighting", "en").empty());
    EXPECT_FALSE(picture("lighting", "fr").empty()) << "the English pictures replaced the French ones";
    // --theme: the chooser's ground is the theme's (light: off-white), and a bad name is one line.
    const std::string pngLight = dir + "/chooser-light.png";
    ASSERT_EQ(ms::test::runProcess({gBinDir + "/mathsynth", "--lang", "en", "--theme", "light", "--screenshot",
                                    pngLight, "--frames", "2"},
                                   {}, 300)
                  .exitCode,
              0);
    const ms::image::Image light = ms::image::readPng(pngLight);
    ASSERT_GT(light.width, 10);
    const std::uint8_t* ground = light.at(4, light.height - 4);
    EXPECT_GT(int(ground[0]) + ground[1] + ground[2], 3 * 200) << "the light chooser's ground is not light";
    const auto bad = ms::test::runProcess({gBinDir + "/mathsynth", "--theme", "blue"}, {}, 30);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("allowed dark|light|contrast"), std::string::npos) << bad.err;
    // Two rows of three cards below the heading: every cell of the window shows something varied.
    const ms::image::Image shot = ms::image::readPng(png);
    ASSERT_EQ(shot.width, 1280);
    for (int row = 0; row < 2; ++row)
        for (int col = 0; col < 3; ++col) {
            const int x0 = col * shot.width / 3 + 20, y0 = 100 + row * 300;
            const std::uint8_t* bg = shot.at(x0, y0);
            EXPECT_GT(count(shot, x0, y0, x0 + 380, y0 + 200,
                            [&](const std::uint8_t* p) { return std::memcmp(p, bg, 3) != 0; }),
                      5000)
                << "card " << row * 3 + col + 1 << " is empty";
        }
    Demo chooser("mathsynth", {}, dir);
    const std::string w = waitWindow("mathsynth.*choose a chapter", 120);
    ASSERT_FALSE(w.empty()) << "no chooser window";
    press(w, "3");
    const std::string demo = waitWindow("mathsynth 1.3");
    ASSERT_FALSE(demo.empty()) << "key 3 did not open chapter 1.3";
    EXPECT_EQ(xdotool({"getwindowpid", demo}), std::to_string(chooser.pid()));
    press(demo, "Escape");
    EXPECT_EQ(chooser.wait(30), 0);
}

// Full screen at 1920x1080 the panel takes the automatic scale (capitals 2 % of 1080 px: 2.25);
// Ctrl+= and Ctrl+- step it by a quarter, live, Ctrl+0 gives the automatic one back. Each F12
// shot records the scale it was drawn at.
TEST(LectureHall, CtrlPlusMinusChangeTheScaleLive) {
    NEED_X();
    const std::string dir = emptyOutputDir("lecture_hall/scale");
    Demo demo("homogeneous", {"--fullscreen"}, dir);
    const std::string w = waitWindow("mathsynth 1.1");
    ASSERT_FALSE(w.empty()) << "no demo window appeared";
    std::set<std::string> seen;
    // F12, then the ui_scale the new shot's metadata records.
    auto shotScale = [&] {
        press(w, "F12");
        for (int i = 0; i < 40; ++i, sleepMs(250))
            for (const auto& f : fs::directory_iterator(dir))
                if (isFinishedShot(f.path()) && seen.insert(f.path().string()).second) {
                    for (const auto& [k, v] : ms::image::readPngText(f.path().string()))
                        if (k == "ui_scale") return v;
                    return std::string("no ui_scale in ") + f.path().string();
                }
        return std::string("no screenshot");
    };
    EXPECT_EQ(shotScale(), "2.25") << "full screen at 1080 px: the automatic scale";
    press(w, "ctrl+equal");
    EXPECT_EQ(shotScale(), "2.5");
    press(w, "ctrl+minus");
    press(w, "ctrl+minus");
    EXPECT_EQ(shotScale(), "2");
    press(w, "ctrl+0");
    EXPECT_EQ(shotScale(), "2.25") << "Ctrl+0: back to the automatic scale";
    press(w, "Escape");
    EXPECT_EQ(demo.wait(30), 0);
}

// The host (mathsynth --chapter ID): the chapter switch changes the demo inside the same X
// window. The window's area is read from the screen about 20 times a second from before
// Ctrl+PageDown until after the next chapter shows: no frame is black (what the Xvfb root shows
// when the window is gone), the window id and the process stay, and the new chapter did show.
TEST(LectureHall, HostedSwitchKeepsTheWindowWithNoBlackFrame) {
    NEED_X();
    const std::string dir = ms::test::outputDir("lecture_hall/hosted");
    Demo host("mathsynth", {"--chapter", "homogeneous", "--size", "960x540", "--window-pos", "100,80", "--verbose"},
              dir);
    const std::string w = waitWindow("mathsynth 1.1");
    ASSERT_FALSE(w.empty()) << "no hosted window";
    const Geometry g = geometry(w);
    ASSERT_EQ(g.w, 960);
    // The first picture drawn (a software renderer may take a moment).
    const auto dark = [](const ms::image::Image& s) {
        return count(s, 0, 0, s.width, s.height, [](const std::uint8_t* p) { return !notBlack(p); });
    };
    Display* d = XOpenDisplay(nullptr);
    ASSERT_NE(d, nullptr);
    for (int i = 0; i < 80 && dark(screenRect(d, g.x, g.y, g.w, g.h)) > long(g.w) * g.h / 2; ++i) sleepMs(250);
    const ms::image::Image before = screenRect(d, g.x, g.y, g.w, g.h);
    for (const char* keys : {"ctrl+Next", "ctrl+Prior"}) {
        const std::string title = std::string(keys) == "ctrl+Next" ? "mathsynth 1.2" : "mathsynth 1.1";
        std::vector<ms::image::Image> frames;
        std::vector<double> at;  // seconds since the capture began
        std::atomic<bool> stop{false};
        const auto t0 = std::chrono::steady_clock::now();
        std::thread capture([&] {
            Display* c = XOpenDisplay(nullptr);
            while (c && !stop) {
                const auto f0 = std::chrono::steady_clock::now();
                frames.push_back(screenRect(c, g.x, g.y, g.w, g.h));
                at.push_back(std::chrono::duration<double>(f0 - t0).count());
                std::this_thread::sleep_until(f0 + std::chrono::milliseconds(50));
            }
            if (c) XCloseDisplay(c);
        });
        sleepMs(300);
        press(w, keys);
        const std::string after = waitWindow(title, 30);
        sleepMs(1000);  // the new chapter's picture, captured for a second
        stop = true;
        capture.join();
        ASSERT_FALSE(after.empty()) << keys << " did not open " << title;
        EXPECT_EQ(after, w) << keys << ": a new window (" << after << ") instead of the same one (" << w << ")";
        EXPECT_EQ(xdotool({"getwindowpid", after}), std::to_string(host.pid()));
        const Geometry g2 = geometry(after);
        EXPECT_TRUE(g2.x == g.x && g2.y == g.y && g2.w == g.w && g2.h == g.h) << "the window moved or changed size";
        ASSERT_GE(frames.size(), 10u);
        const double rate = double(frames.size() - 1) / (at.back() - at.front());
        std::printf("%s: %zu frames in %.2f s (%.1f Hz)\n", keys, frames.size(), at.back() - at.front(), rate);
        long changed = 0;
        for (size_t i = 0; i < frames.size(); ++i) {
            const long black = dark(frames[i]);
            EXPECT_LT(black, long(g.w) * g.h / 2)
                << keys << ": frame " << i << " at " << at[i] << " s is black (" << black << " black pixels), saved as "
                << saveShot(frames[i], "hosted-black");
            changed = std::max(changed, differing(frames[i], before));
        }
        // The first, the middle and the last frame, to look at.
        const std::string stem = std::string("hosted-") + (std::string(keys) == "ctrl+Next" ? "next" : "prior");
        saveShot(frames.front(), stem + "-first");
        saveShot(frames[frames.size() / 2], stem + "-middle");
        saveShot(frames.back(), stem + "-last");
        if (std::string(keys) == "ctrl+Next")
            EXPECT_GT(changed, 20000) << "chapter 1.2 never showed in the captured frames";
    }
    XCloseDisplay(d);
    press(w, "Escape");
    EXPECT_EQ(host.wait(30), 0);
}

// On a software renderer the window shows, in most frames, the scene and the panel's changed parts
// alone (App::present): the screen keeps the rest of the column from the frames before. After
// seconds of an animation shown so, then still, the screen is the frame F12 writes, pixel for
// pixel (the demo's own frame: its back buffer, the column whole).
TEST(LectureHall, APanelShownInPartsIsTheWholeFrame) {
    NEED_X();
    const std::string dir = emptyOutputDir("lecture_hall/parts");
    Demo demo("rotations", {"--preset", "interpolate_all", "--set", "play=true", "--fullscreen", "--verbose"}, dir,
              "out.txt");
    const std::string w = waitWindow("mathsynth 2 ");
    ASSERT_FALSE(w.empty()) << "no demo window appeared";
    sleepMs(3000);     // t plays: its slider and number change in every frame
    press(w, "Home");  // back to the preset: t moves to 0.5 and stops
    ms::image::Image still = screen(), next;
    for (int i = 0; i < 60; ++i, still = next) {  // until two reads half a second apart agree
        sleepMs(500);
        next = screen();
        if (next.rgba == still.rgba) break;
    }
    press(w, "F12");
    const std::string shot = waitShot(dir);
    ASSERT_FALSE(shot.empty()) << "F12 wrote no screenshot in " << dir;
    const ms::image::Image frame = ms::image::readPng(shot);
    ASSERT_EQ(frame.width, still.width);
    ASSERT_EQ(frame.height, still.height);
    long wrong = 0;
    for (size_t i = 0; i < frame.rgba.size(); i += 4) wrong += std::memcmp(&frame.rgba[i], &still.rgba[i], 3) != 0;
    EXPECT_EQ(wrong, 0) << "the screen differs from the frame in " << wrong
                        << " pixels: " << saveShot(still, "parts-screen");
    press(w, "Escape");
    EXPECT_EQ(demo.wait(30), 0);
    // How it was shown: parts in most frames, or this test saw whole frames only.
    // (--verbose's first line, on stderr, says "backend window (frames shown in parts: ...)" where
    // the renderer can: Mesa 22's llvmpipe, as on Debian 12; elsewhere every frame is whole.)
    std::ifstream in(dir + "/out.txt");
    std::string line;
    long whole = -1, parts = -1;
    bool inParts = false;
    while (std::getline(in, line)) {
        inParts = inParts || line.find("backend window (frames shown in parts") != std::string::npos;
        if (line.find("frames shown whole") != std::string::npos)
            std::sscanf(line.c_str(), "rotations: %ld frames shown whole, %ld in parts", &whole, &parts);
    }
    std::printf("%ld frames shown whole, %ld in parts\n", whole, parts);
    EXPECT_GT(whole, 0);
    if (inParts)
        EXPECT_GT(parts, 10) << "no frame was shown in parts (" << whole << " whole)";
    else
        EXPECT_EQ(parts, 0) << "frames shown in parts where the renderer cannot";
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--bin-dir" && i + 1 < argc) gBinDir = argv[++i];
    return RUN_ALL_TESTS();
}
