// mathsynth — the chooser: the six chapters, each with its picture (rendered by the demo
// itself, offscreen, at first run) and its one-line summary. A click, or the chapter's
// number key, replaces this program by the demo (execv), as the demos' chapter menu does.
//   mathsynth [--lang fr|en] [--fullscreen] [--monitor N] [--screenshot PATH.png --frames N]
#include <sys/stat.h>
#include <sys/wait.h>
#include <spawn.h>
#include <unistd.h>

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
#include "app/number.hpp"
#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "image/image.hpp"
#include "platform/context.hpp"
#include "ui/font_file.hpp"
#include "core/language.hpp"
#include "ui/ui_layer.hpp"
#include "core/config.hpp"

extern char** environ;

namespace fs = std::filesystem;
using ms::i18n::format;
using ms::i18n::tr;

namespace {

constexpr int kThumbW = 384, kThumbH = 216;

struct ChooserOptions {
    std::string lang, screenshot;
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
        else if (a == "--fullscreen") o.fullscreen = true;
        else if (a == "--monitor") o.monitor = integer(1, 64, _("a monitor number from 1 (the primary) up"));
        else if (a == "--frames") o.frames = integer(1, 1000000, _("an integer from 1 to 1000000"));
        else if (a == "--screenshot") o.screenshot = next();
        else if (a == "--help" || a == "-h") {
            std::printf("%s\n", _("usage: mathsynth [--lang fr|en] [--fullscreen] [--monitor N] [--screenshot PATH.png --frames N]\n"
                                  "Opens the chooser: click a chapter, or press its number (1-6); Esc quits."));
            std::exit(0);
        } else throw ms::UsageError(format(_("unknown argument '{1}'; see --help"), {a}));
    }
    if (!o.screenshot.empty() && o.frames == 0) o.frames = 5;
    return o;
}

// The chapter's picture: its default state, no panel, rendered by the demo itself into the
// build tree the first time (or again when the demo binary is newer than the picture).
std::string thumbnail(const ms::ChapterInfo& c) {
    const std::string bin = ms::chapterBinary(c.id);
    const fs::path png = fs::path(MATHSYNTH_THUMBNAIL_DIR) / (std::string(c.id) + ".png");
    std::error_code ec;
    if (bin.empty()) return "";
    if (fs::exists(png, ec) && fs::last_write_time(png, ec) >= fs::last_write_time(bin, ec)) return png.string();
    fs::create_directories(png.parent_path(), ec);
    const std::string size = std::to_string(kThumbW) + "x" + std::to_string(kThumbH);
    std::vector<std::string> args = {bin, "--offscreen", "--no-ui", "--size", size, "--screenshot", png.string()};
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t quiet;
    posix_spawn_file_actions_init(&quiet);
    posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);  // "wrote ...": not the chooser's news
    pid_t pid = 0;
    int status = 0;
    const bool ok = posix_spawn(&pid, bin.c_str(), &quiet, nullptr, argv.data(), environ) == 0 && waitpid(pid, &status, 0) == pid &&
                    WIFEXITED(status) && WEXITSTATUS(status) == 0;
    posix_spawn_file_actions_destroy(&quiet);
    if (!ok) {
        std::fprintf(stderr, "mathsynth: %s\n", format(_("note: {1} could not render its picture; its card has none"), {c.id}).c_str());
        return "";
    }
    return png.string();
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

int run(const ChooserOptions& opt) {
    const auto& all = ms::chapters();
    std::vector<std::string> pictures;
    for (const auto& c : all) pictures.push_back(thumbnail(c));

    const std::string fontFile = std::getenv("MATHSYNTH_FONT") && *std::getenv("MATHSYNTH_FONT") ? std::getenv("MATHSYNTH_FONT") : MATHSYNTH_FONT_FILE;
    ms::ui::readFontFile(fontFile);
    auto context = ms::createWindowContext(_("mathsynth — choose a chapter"), {1280, 720}, true, false,
                                           ms::WindowPlacement{opt.fullscreen, opt.monitor, std::nullopt});
    ms::gl::loadFunctions(context->procAddress());
    std::optional<ms::ExecRequest> chosen;
    {
        ms::ui::UiLayer ui(context->nativeWindow(), context->contentScale(), fontFile, true);
        std::vector<GLuint> textures;
        for (const auto& p : pictures) textures.push_back(p.empty() ? 0 : upload(ms::image::readPng(p)));
        auto open = [&](size_t i) {
            if (i >= all.size() || ms::chapterBinary(all[i].id).empty()) return;
            chosen = ms::ExecRequest{ms::chapterBinary(all[i].id), {"--lang", ms::i18n::code(ms::i18n::current())}};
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
            for (const auto [key, ctrl] : ui.takeShortcutKeys({GLFW_KEY_1, GLFW_KEY_2, GLFW_KEY_3, GLFW_KEY_4, GLFW_KEY_5, GLFW_KEY_6,
                                                      GLFW_KEY_F11, GLFW_KEY_ESCAPE})) {
                (void)ctrl;
                if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(static_cast<GLFWwindow*>(context->nativeWindow()), GLFW_TRUE);
                else if (key == GLFW_KEY_F11) context->setFullscreen(!context->fullscreen());
                else open(size_t(key - GLFW_KEY_1));
            }
            const ImGuiViewport* view = ImGui::GetMainViewport();
            ImGui::SetNextWindowPos(view->Pos);
            ImGui::SetNextWindowSize(view->Size);
            ImGui::Begin("chooser", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
            if (ImFont* big = ui.captionFont()) ImGui::PushFont(big);
            ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.45f, 1.0f), "%s", _("Mathematics for image synthesis"));
            if (ui.captionFont()) ImGui::PopFont();
            ImGui::TextDisabled("%s", _("Choose a chapter: click it, or press its number. Esc quits; in a demo, Ctrl+PageDown / Ctrl+PageUp go to the next / previous chapter."));
            ImGui::Spacing();
            const float gap = ImGui::GetStyle().ItemSpacing.x;
            const float cardW = (ImGui::GetContentRegionAvail().x - 2.0f * gap) / 3.0f;
            const float imgW = cardW - 2.0f * ImGui::GetStyle().FramePadding.x, imgH = imgW * float(kThumbH) / float(kThumbW);
            for (size_t i = 0; i < all.size(); ++i) {
                if (i % 3 != 0) ImGui::SameLine();
                ImGui::BeginGroup();
                ImGui::PushID(int(i));
                const bool clicked = textures[i] ? ImGui::ImageButton(reinterpret_cast<ImTextureID>(std::uintptr_t(textures[i])), ImVec2(imgW, imgH))
                                                 : ImGui::Button(all[i].id, ImVec2(cardW, imgH));
                if (clicked) open(i);
                ImGui::PopID();
                ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + cardW);
                ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.45f, 1.0f), "%zu.  %s  %s", i + 1, all[i].chapter, tr(all[i].title));
                ImGui::TextWrapped("%s", tr(all[i].summary));
                ImGui::PopTextWrapPos();
                ImGui::EndGroup();
            }
            ImGui::End();
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, fb.x, fb.y);
            glClearColor(0.11f, 0.12f, 0.14f, 1.0f);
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
        if (!textures.empty()) glDeleteTextures(GLsizei(textures.size()), textures.data());
    }
    context.reset();
    if (!chosen) return 0;
    std::fflush(stdout);
    throw ms::RuntimeError(format(_("cannot start {1}: {2}"), {chosen->path, ms::execNow(*chosen)}));
}

}  // namespace

int main(int argc, char** argv) {
    try {
        std::string lang;
        for (int i = 1; i + 1 < argc; ++i)
            if (std::string(argv[i]) == "--lang") lang = argv[i + 1];
        const auto chosen = ms::i18n::parse(lang);
        const char* localeDir = std::getenv("MATHSYNTH_LOCALE_DIR");
        ms::i18n::init(chosen.value_or(ms::i18n::fromEnvironment()), localeDir && *localeDir ? localeDir : MATHSYNTH_LOCALE_DIR);
        if (!lang.empty() && !chosen) throw ms::UsageError(format(_("unknown language '{1}' for --lang: allowed fr|en"), {lang}));
        return run(parse(argc, argv));
    } catch (const ms::UsageError& e) {
        std::fprintf(stderr, "mathsynth: %s\n", format(_("error: {1}"), {e.what()}).c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mathsynth: %s\n", format(_("error: {1}"), {e.what()}).c_str());
        return 1;
    }
}
