// Keys and mouse in a window: the lecture's shortcuts (presets, chapters, blank screen,
// screenshots, recording), then orbit, pan, zoom and click in the scene area.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

#include <imgui.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.hpp"
#include "app/preset_file.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace fs = std::filesystem;

namespace ms {

void App::handleInput() {
    ImGuiIO& io = ImGui::GetIO();
    // GLFW's own key state: ImGui's modifier flags can lag a fast Ctrl+key by a frame; the key queue
    // also records Ctrl at the press (a quick Ctrl+PageDown is released before the frame reads it).
    auto* window = static_cast<GLFWwindow*>(context_->nativeWindow());
    auto ctrlDown = [&] {
        return io.KeyCtrl || glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
               glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    };
    const auto keys = ui_->takeShortcutKeys(
        {GLFW_KEY_PAGE_DOWN, GLFW_KEY_PAGE_UP, GLFW_KEY_HOME,   GLFW_KEY_F1,          GLFW_KEY_F2,     GLFW_KEY_F3,
         GLFW_KEY_F9,        GLFW_KEY_F11,     GLFW_KEY_F12,    GLFW_KEY_B,           GLFW_KEY_PERIOD, GLFW_KEY_L,
         GLFW_KEY_ESCAPE,    GLFW_KEY_S,       GLFW_KEY_ENTER,  GLFW_KEY_KP_ENTER,    GLFW_KEY_EQUAL,  GLFW_KEY_MINUS,
         GLFW_KEY_0,         GLFW_KEY_6,       GLFW_KEY_KP_ADD, GLFW_KEY_KP_SUBTRACT, GLFW_KEY_KP_0});
    // Ctrl+- on a French (AZERTY) keyboard is the key a US one calls 6 (where ImGui does not
    // translate keys by the layout, as 1.86 does not): its printed name says which it is.
    auto printsMinus = [](int key) {
        const char* name = glfwGetKeyName(key, 0);
        return name && std::string(name) == "-";
    };
    const int chapter = chapterIndex(info_.id);
    for (const auto [key, ctrlAtPress] : keys) {
        const bool ctrl = ctrlAtPress || ctrlDown();
        // The save popup's Enter and Esc come through the app's key queue: on an ImGui without
        // an input queue (1.86), a press and release within one frame never reach ImGui.
        if (savePopupShown_ && (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER)) saveKey_ = GLFW_KEY_ENTER;
        if (savePopupShown_ && key == GLFW_KEY_ESCAPE) saveKey_ = GLFW_KEY_ESCAPE;
        if (savePopupShown_ || io.WantCaptureKeyboard) continue;  // typing into a widget
        // While the screen is black only the keys that bring it back work (slide software's B).
        if (blank_ && key != GLFW_KEY_B && key != GLFW_KEY_PERIOD && key != GLFW_KEY_ESCAPE) continue;
        switch (key) {
            case GLFW_KEY_PAGE_DOWN:
                if (ctrl) switchChapter(chapter + 1);
                else goToPreset(preset_ + 1);
                break;
            case GLFW_KEY_PAGE_UP:
                if (ctrl) switchChapter(chapter - 1);
                else goToPreset(preset_ < 0 ? -1 : preset_ - 1);
                break;
            case GLFW_KEY_F3: setTheme(theme::next(theme_)); break;
            case GLFW_KEY_F11: context_->setFullscreen(!context_->fullscreen()); break;
            case GLFW_KEY_B:
            case GLFW_KEY_PERIOD: blank_ = !blank_; break;
            case GLFW_KEY_L: lecture_ = !lecture_; break;
            case GLFW_KEY_HOME: resetToPreset(); break;
            case GLFW_KEY_F1: showPanel_ = !showPanel_; break;
            case GLFW_KEY_F2: setLanguage(i18n::french() ? i18n::Language::English : i18n::Language::French); break;
            case GLFW_KEY_F12: {
                char stamp[64];
                const std::time_t now = std::time(nullptr);
                std::strftime(stamp, sizeof stamp, "-%Y%m%d-%H%M%S", std::localtime(&now));
                try {
                    // Two shots in one second: the second is ID-...-2.png, the first stays.
                    const std::string path = saveNewScreenshot(std::string(info_.id) + stamp);
                    lastShot_ = fs::absolute(path).string();
                    std::printf("%s: %s\n", info_.id, i18n::format(_("wrote {1}"), {lastShot_}).c_str());
                } catch (const RuntimeError& e) {
                    std::fprintf(stderr, "%s: %s\n", info_.id,
                                 i18n::format(_("error: {1}"), {e.what()}).c_str());  // the lecture goes on
                }
                std::fflush(stdout);
                break;
            }
            case GLFW_KEY_F9: {
                if (recorder_) {
                    stopRecording();
                    break;
                }
                // An mp4 when ffmpeg is there, else PNG frames: F9 always records something,
                // under a name nothing has yet (F9 twice in one second: ID-...-2.mp4).
                char stamp[64];
                const std::time_t now = std::time(nullptr);
                std::strftime(stamp, sizeof stamp, "-%Y%m%d-%H%M%S", std::localtime(&now));
                const bool clip = !findInPath("ffmpeg").empty() && !findInPath("ffprobe").empty();
                std::string path;
                std::error_code ec;
                for (int i = 1; path.empty() || fs::exists(fs::path(path), ec); ++i)
                    path = numberedName(std::string(info_.id) + stamp, clip ? ".mp4" : "/", i);
                try {
                    startRecording(path);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "%s: %s\n", info_.id, i18n::format(_("error: {1}"), {e.what()}).c_str());
                }
                break;
            }
            case GLFW_KEY_S:
                if (ctrl) {
                    openSavePopup_ = true;
                    const std::string next = nextPresetName(params_.presets());
                    std::snprintf(saveName_, sizeof saveName_, "%s", next.c_str());
                    saveError_.clear();
                }
                break;
            case GLFW_KEY_EQUAL:
            case GLFW_KEY_KP_ADD:
                if (ctrl) stepUiScale(+1);
                break;
            case GLFW_KEY_MINUS:
            case GLFW_KEY_KP_SUBTRACT:
            case GLFW_KEY_6:
                if (ctrl && (key != GLFW_KEY_6 || printsMinus(key))) stepUiScale(-1);
                break;
            case GLFW_KEY_0:
            case GLFW_KEY_KP_0:
                if (ctrl) stepUiScale(0);
                break;
            case GLFW_KEY_ESCAPE:
                glfwSetWindowShouldClose(static_cast<GLFWwindow*>(context_->nativeWindow()), GLFW_TRUE);
                break;
            default: break;
        }
    }
    // Mouse in the scene area: orbit, pan, zoom, click.
    const glm::vec2 scale(io.DisplayFramebufferScale.x, io.DisplayFramebufferScale.y);
    const glm::vec2 mouse = glm::vec2(io.MousePos.x, io.MousePos.y) * scale;
    const glm::ivec4& vp = frame_.viewport;
    const bool inScene = mouse.x >= vp.x && mouse.x < vp.x + vp.z && mouse.y >= 0 && mouse.y < vp.w;
    if (io.WantCaptureMouse && !dragging_) return;
    if (demo_->probeState_.spec.followCursor && !dragging_ && demo_->probeState_.available)
        moveProbe(glm::ivec2(mouse));
    if (ImGui::IsMouseClicked(0) && inScene) {
        dragging_ = true;
        pressPos_ = mouse;
    }
    if (dragging_ && ImGui::IsMouseDown(0)) demo_->camera.orbit(glm::vec2(io.MouseDelta.x, io.MouseDelta.y));
    if (dragging_ && ImGui::IsMouseReleased(0)) {
        dragging_ = false;
        if (glm::length(mouse - pressPos_) < 4.0f) click(glm::ivec2(mouse));
    }
    if (inScene && ImGui::IsMouseDown(1)) demo_->camera.pan(glm::vec2(io.MouseDelta.x, io.MouseDelta.y), float(vp.w));
    if (inScene && io.MouseWheel != 0.0f) demo_->camera.zoom(io.MouseWheel);
}

// A click (or the cursor, ProbeSpec::followCursor) on the probed pane moves the probe there
// and switches it on; a click also goes to the demo.
void App::moveProbe(glm::ivec2 pixel) {
    ProbeState& probe = demo_->probeState_;
    const Pane pane = demo_->probePane(frame_);
    if (!probe.wanted || !pane.contains(pixel)) return;
    probe.at = pane.fractionOf(pixel);
    probe.on = true;
}

void App::click(glm::ivec2 pixel) {
    moveProbe(pixel);
    demo_->onClick(pixel, frame_);
}

}  // namespace ms
