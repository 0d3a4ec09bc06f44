// mathsynth — the chooser: the six chapters, each with its picture (rendered by the demo
// itself, offscreen, in the chooser's language and at the card's size) and its one-line
// summary. A click, or the chapter's number key, replaces the chooser by the host (execv of
// this program with --chapter ID): the six chapters in one window, the chapter switch changing
// the demo in place (hosted.cpp).
//   mathsynth [--lang fr|en] [--theme dark|light|contrast] [--fullscreen] [--monitor N]
//   [--screenshot PATH.png --frames N]
//   mathsynth --chapter ID [--then ID] [a demo's options]
#include <sys/stat.h>
#include <sys/wait.h>
#include <spawn.h>
#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <imgui.h>
#include <optional>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/chapters.hpp"
#include "core/errors.hpp"
#include "core/number.hpp"
#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "image/image.hpp"
#include "platform/context.hpp"
#include "ui/font_file.hpp"
#include "core/language.hpp"
#include "ui/ui_layer.hpp"
#include "core/config.hpp"
#include "core/theme.hpp"
#include "ui/theme_style.hpp"
#include "ui/ui_scale.hpp"
#include "core/read_file.hpp"

extern char** environ;

namespace fs = std::filesystem;
using ms::i18n::format;
using ms::i18n::tr;

namespace {

constexpr int kThumbW = 16, kThumbH = 9;  // the pictures' aspect ratio

struct ChooserOptions {
    std::string lang, screenshot;
    std::string theme = "dark";  // --theme: the chooser's, its pictures' and the chapter it opens
    bool fullscreen = false;
    int monitor = 0, frames = 0;
};

ChooserOptions parse(int argc, char** argv) {
    ChooserOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) throw ms::UsageError(format(_("{1} needs a value; see --help"), {a}));
            return argv[++i];
        };
        auto integer = [&](int lo, int hi, const char* allowed) {
            const std::string v = next();
            long long n = 0;
            ms::num::throwIfRefused(ms::num::readInteger(v, lo, hi, n), v, a, allowed);
            return int(n);
        };
        if (a == "--lang") o.lang = next();
        else if (a == "--theme") {
            o.theme = next();
            if (!ms::theme::parse(o.theme))
                throw ms::UsageError(format(_("unknown theme '{1}' for --theme: allowed {2}"),
                                            {ms::excerpt(o.theme), ms::theme::kAllowed}));
        }
        else if (a == "--fullscreen") o.fullscreen = true;
        else if (a == "--monitor") o.monitor = integer(1, 64, _("a monitor number from 1 (the primary) up"));
        else if (a == "--frames") o.frames = integer(1, 1000000, _("an integer from 1 to 1000000"));
        else if (a == "--screenshot") o.screenshot = next();
        else if (a == "--help" || a == "-h") {
            std::printf("%s\n", _("usage: mathsynth [--lang fr|en] [--theme dark|light|contrast] [--fullscreen] "
                                  "[--monitor N] [--screenshot PATH.png --frames N]\n"
                                  "Opens the chooser: click a chapter, or press its number (1-6); Esc quits."));
            std::printf(
                "%s\n",
                _("mathsynth --chapter ID [a demo's options]: the host, the six chapters in one window (what a click\n"
                  "opens): the chapter switch changes the demo in place, with no black gap; ID is homogeneous,\n"
                  "transforms, projections, rotations, lighting or shading; the options are the demos' (see\n"
                  "mathsynth --chapter ID --help)."));
            std::exit(0);
        } else throw ms::UsageError(format(_("unknown argument '{1}'; see --help"), {a}));
    }
    if (!o.screenshot.empty() && o.frames == 0) o.frames = 5;
    return o;
}

// 64-bit FNV-1a of the demo binary's bytes, as 16 hex digits: the pictures' cache key. A rebuilt
// demo draws its picture again; a timestamp could say "newer" of a binary that is not the one drawn.
std::string binaryKey(const std::string& bin) {
    const std::string bytes = ms::readRegularFile(bin, _("demo program"), std::uint64_t(1) << 30);
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

GLuint upload(const ms::image::Image& img) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    return tex;
}

// The chapters' pictures: each its demo's default state without the panel, rendered by the demo
// itself offscreen, in the chooser's language (decimal commas, French labels) and at the size of
// the card's picture in framebuffer pixels (drawn 1:1, sharp full screen). Cached in the build tree
// as thumbnails/ID.LANG.WxH.KEY.png, KEY the demo binary's content (binaryKey); the pictures of
// an older binary are removed when its new ones are drawn.
class Thumbnails {
public:
    Thumbnails(const std::vector<ms::ChapterInfo>& chapters, std::string theme)
        : chapters_(chapters), theme_(std::move(theme)), textures_(chapters.size(), 0) {}
    ~Thumbnails() { release(); }
    Thumbnails(const Thumbnails&) = delete;
    Thumbnails& operator=(const Thumbnails&) = delete;

    // The pictures for cards of `sizePx`: at once when none is loaded, else once a new size has
    // held for 0.4 s (a window being resized renders once, at its last size).
    void fit(glm::ivec2 sizePx, double nowSec) {
        sizePx = glm::clamp(sizePx, glm::ivec2(64), glm::ivec2(4096));
        if (sizePx == loaded_) return;
        if (loaded_ != glm::ivec2(0)) {
            if (sizePx != pending_) {
                pending_ = sizePx;
                since_ = nowSec;
                return;
            }
            if (nowSec - since_ < 0.4) return;
        }
        load(sizePx);
    }
    GLuint texture(size_t i) const { return textures_[i]; }

    // The cache file of chapter `id` in `lang` at `sizePx` for the binary of key `key`.
    static fs::path file(const std::string& id, const std::string& lang, glm::ivec2 sizePx, const std::string& key) {
        return fs::path(ms::config::thumbnailDir()) /
               (id + "." + lang + "." + std::to_string(sizePx.x) + "x" + std::to_string(sizePx.y) + "." + key + ".png");
    }

private:
    void release() {
        for (GLuint& t : textures_)
            if (t) glDeleteTextures(1, &t), t = 0;
    }

    // Every missing picture rendered at once (one process each, in parallel), then all uploaded.
    void load(glm::ivec2 sizePx) {
        const std::string lang = ms::i18n::code(ms::i18n::current());
        std::error_code ec;
        fs::create_directories(ms::config::thumbnailDir(), ec);
        std::vector<std::string> pngs(chapters_.size()), keys(chapters_.size());
        std::vector<pid_t> renders(chapters_.size(), 0);
        for (size_t i = 0; i < chapters_.size(); ++i) {
            const std::string bin = ms::chapterBinary(chapters_[i].id);
            if (bin.empty()) continue;
            try {
                keys[i] = binaryKey(bin);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "mathsynth: %s\n", e.what());
                continue;
            }
            pngs[i] = file(chapters_[i].id, lang + "." + theme_, sizePx, keys[i]).string();
            if (fs::is_regular_file(pngs[i], ec)) continue;
            const std::string size = std::to_string(sizePx.x) + "x" + std::to_string(sizePx.y);
            std::vector<std::string> args = {bin,    "--offscreen", "--no-ui", "--lang",       lang,   "--theme",
                                             theme_, "--size",      size,      "--screenshot", pngs[i]};
            std::vector<char*> argv;
            for (auto& a : args) argv.push_back(a.data());
            argv.push_back(nullptr);
            posix_spawn_file_actions_t quiet;
            posix_spawn_file_actions_init(&quiet);
            posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY,
                                             0);  // "wrote ...": not the chooser's news
            if (posix_spawn(&renders[i], bin.c_str(), &quiet, nullptr, argv.data(), environ) != 0) renders[i] = -1;
            posix_spawn_file_actions_destroy(&quiet);
        }
        release();
        for (size_t i = 0; i < chapters_.size(); ++i) {
            if (pngs[i].empty()) continue;
            if (renders[i] != 0) {
                int status = 0;
                const bool ok = renders[i] > 0 && waitpid(renders[i], &status, 0) == renders[i] && WIFEXITED(status) &&
                                WEXITSTATUS(status) == 0;
                if (!ok) {
                    std::fprintf(
                        stderr, "mathsynth: %s\n",
                        format(_("note: {1} could not render its picture; its card has none"), {chapters_[i].id})
                            .c_str());
                    continue;
                }
                removeStale(chapters_[i].id, keys[i]);
            }
            try {
                textures_[i] = upload(ms::image::readPng(pngs[i]));
            } catch (const std::exception& e) {
                std::fprintf(stderr, "mathsynth: %s\n", e.what());
            }
        }
        loaded_ = pending_ = sizePx;
    }

    // The pictures of `id` drawn by another binary than the one of key `key` (and the single
    // ID.png of the chooser before pictures had a language and a size): ours, and out of date.
    static void removeStale(const std::string& id, const std::string& key) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(ms::config::thumbnailDir(), ec)) {
            const std::string name = entry.path().filename().string();
            const bool ours = name == id + ".png" || (name.rfind(id + ".", 0) == 0 && name.size() > 4 &&
                                                      name.compare(name.size() - 4, 4, ".png") == 0);
            if (ours && name.find("." + key + ".png") == std::string::npos) fs::remove(entry.path(), ec);
        }
    }

    const std::vector<ms::ChapterInfo>& chapters_;
    const std::string theme_;  // the pictures are drawn in the chooser's theme (their file names carry it)
    std::vector<GLuint> textures_;
    glm::ivec2 loaded_{0}, pending_{0};
    double since_ = 0.0;
};

int run(const ChooserOptions& opt) {
    const auto& all = ms::chapters();

    const std::string fontFile = std::getenv("MATHSYNTH_FONT") && *std::getenv("MATHSYNTH_FONT")
                                     ? std::getenv("MATHSYNTH_FONT")
                                     : MATHSYNTH_FONT_FILE;
    ms::ui::readFontFile(fontFile);
    auto context = ms::createWindowContext(_("mathsynth — choose a chapter"), {1280, 720}, true, false,
                                           ms::WindowPlacement{opt.fullscreen, opt.monitor, std::nullopt});
    ms::gl::loadFunctions(context->procAddress());
    std::optional<ms::ExecRequest> chosen;
    {
        // Full screen (a projector), the demos' automatic scale: capitals 2 % of the screen's height.
        const float scale = opt.fullscreen ? ms::ui::autoUiScale(context->screenHeight(),
                                                                 ms::ui::capHeightPerPx(ms::ui::readFontFile(fontFile)))
                                           : context->contentScale();
        ms::ui::UiLayer ui(context->nativeWindow(), scale, fontFile, true);
        ui.setTheme(ms::theme::get(*ms::theme::parse(opt.theme)));
        const ms::theme::Theme& theme = ms::ui::currentTheme();
        Thumbnails thumbnails(all, opt.theme);
        auto open = [&](size_t i) {
            // This program again, as the host of every chapter (mathsynth --chapter ID).
            const std::string self = ms::chapterBinary("mathsynth");
            if (i >= all.size() || self.empty()) return;
            chosen = ms::ExecRequest{
                self, {"--chapter", all[i].id, "--lang", ms::i18n::code(ms::i18n::current()), "--theme", opt.theme}};
            if (context->fullscreen()) chosen->args.push_back("--fullscreen");
            if (context->fullscreen() && context->monitorNumber() > 0)
                chosen->args.insert(chosen->args.end(), {"--monitor", std::to_string(context->monitorNumber())});
        };
        int frames = 0;
        while (!context->shouldClose() && !chosen) {
            if (opt.frames > 0) context->pollEvents();
            else context->waitEvents(0.5);
            const glm::ivec2 fb = context->framebufferSize();
            ui.newFrame(1.0f / 60.0f, fb);
            for (const auto [key, ctrl] :
                 ui.takeShortcutKeys({GLFW_KEY_1, GLFW_KEY_2, GLFW_KEY_3, GLFW_KEY_4, GLFW_KEY_5, GLFW_KEY_6,
                                      GLFW_KEY_F11, GLFW_KEY_ESCAPE})) {
                (void)ctrl;
                if (key == GLFW_KEY_ESCAPE)
                    glfwSetWindowShouldClose(static_cast<GLFWwindow*>(context->nativeWindow()), GLFW_TRUE);
                else if (key == GLFW_KEY_F11) context->setFullscreen(!context->fullscreen());
                else open(size_t(key - GLFW_KEY_1));
            }
            const ImGuiViewport* view = ImGui::GetMainViewport();
            ImGui::SetNextWindowPos(view->Pos);
            ImGui::SetNextWindowSize(view->Size);
            ImGui::Begin("chooser", nullptr,
                         ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
            if (ImFont* big = ui.captionFont()) ImGui::PushFont(big);
            ImGui::TextColored(ms::ui::imColour(theme.accent), "%s", _("Mathematics for image synthesis"));
            if (ui.captionFont()) ImGui::PopFont();
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
            ImGui::TextWrapped("%s", _("Choose a chapter: click it, or press its number. Esc quits; in a demo, "
                                       "Ctrl+PageDown / Ctrl+PageUp go to the next / previous chapter."));
            ImGui::PopStyleColor();
            ImGui::Spacing();
            const float gap = ImGui::GetStyle().ItemSpacing.x;
            const float cardW = (ImGui::GetContentRegionAvail().x - 2.0f * gap) / 3.0f;
            float imgW = cardW - 2.0f * ImGui::GetStyle().FramePadding.x, imgH = imgW * float(kThumbH) / float(kThumbW);
            // Two rows of cards, each a picture and about four lines of text, fit the window's
            // height (large text full screen): the pictures shrink rather than the text being cut.
            const float textBlock =
                4.0f * ImGui::GetTextLineHeightWithSpacing() + 2.0f * ImGui::GetStyle().ItemSpacing.y;
            const float fitH =
                (ImGui::GetContentRegionAvail().y - 2.0f * textBlock) / 2.0f - 2.0f * ImGui::GetStyle().FramePadding.y;
            if (fitH > 16.0f && fitH < imgH) imgH = fitH, imgW = imgH * float(kThumbW) / float(kThumbH);
            const ImVec2 toPx = ImGui::GetIO().DisplayFramebufferScale;
            thumbnails.fit({int(std::lround(imgW * toPx.x)), int(std::lround(imgH * toPx.y))}, glfwGetTime());
            for (size_t i = 0; i < all.size(); ++i) {
                if (i % 3 != 0) ImGui::SameLine();
                ImGui::BeginGroup();
                // Every card cardW wide, its picture centred: the grid stays a grid whatever the text.
                const float x0 = ImGui::GetCursorPosX();
                ImGui::Dummy(ImVec2(cardW, 0.0f));
                ImGui::SetCursorPosX(x0 +
                                     std::max(0.0f, (cardW - imgW - 2.0f * ImGui::GetStyle().FramePadding.x) * 0.5f));
                ImGui::PushID(int(i));
                const GLuint picture = thumbnails.texture(i);
                const bool clicked =
                    picture
                        ? ImGui::ImageButton(reinterpret_cast<ImTextureID>(std::uintptr_t(picture)), ImVec2(imgW, imgH))
                        : ImGui::Button(all[i].id, ImVec2(cardW, imgH));
                if (clicked) open(i);
                ImGui::PopID();
                ImGui::SetCursorPosX(x0);
                ImGui::PushTextWrapPos(x0 + cardW);
                ImGui::TextColored(ms::ui::imColour(theme.accent), "%zu.  %s  %s", i + 1, all[i].chapter,
                                   tr(all[i].title));
                ImGui::TextWrapped("%s", tr(all[i].summary));
                ImGui::PopTextWrapPos();
                ImGui::EndGroup();
            }
            ImGui::End();
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, fb.x, fb.y);
            glClearColor(theme.panelBg.r, theme.panelBg.g, theme.panelBg.b, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            ui.render(true);
            ++frames;
            if (opt.frames > 0 && frames >= opt.frames) {
                if (!opt.screenshot.empty()) {
                    ms::image::Image img;
                    img.width = fb.x;
                    img.height = fb.y;
                    img.rgba = ms::gl::readPixelsTopDown(fb);
                    for (size_t k = 3; k < img.rgba.size(); k += 4) img.rgba[k] = 255;
                    ms::image::writePng(opt.screenshot, img, {{"Software", "mathsynth chooser"}});
                    std::printf("mathsynth: %s\n", format(_("wrote {1}"), {opt.screenshot}).c_str());
                }
                break;
            }
            context->swapBuffers();
        }
    }
    context.reset();
    if (!chosen) return 0;
    std::fflush(stdout);
    throw ms::RuntimeError(format(_("cannot start {1}: {2}"), {chosen->path, ms::execNow(*chosen)}));
}

}  // namespace

int runHostedChapters(int argc, char** argv);  // chooser/hosted.cpp

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--chapter") return runHostedChapters(argc, argv);
    try {
        std::string lang;
        for (int i = 1; i + 1 < argc; ++i)
            if (std::string(argv[i]) == "--lang") lang = argv[i + 1];
        const auto chosen = ms::i18n::parse(lang);
        const char* localeDir = std::getenv("MATHSYNTH_LOCALE_DIR");
        ms::i18n::init(chosen.value_or(ms::i18n::fromEnvironment()),
                       localeDir && *localeDir ? localeDir : MATHSYNTH_LOCALE_DIR);
        if (!lang.empty() && !chosen)
            throw ms::UsageError(format(_("unknown language '{1}' for --lang: allowed fr|en"), {lang}));
        return run(parse(argc, argv));
    } catch (const ms::UsageError& e) {
        std::fprintf(stderr, "mathsynth: %s\n", format(_("error: {1}"), {e.what()}).c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mathsynth: %s\n", format(_("error: {1}"), {e.what()}).c_str());
        return 1;
    }
}
