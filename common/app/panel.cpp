// What the panel draws: the status strip, the title line with its language switch, presets,
// the live mathematics and the parameters; and lecture mode's captions.
#include <algorithm>
#include <cfloat>
#include <string>

#include <imgui.h>
#include <imgui_internal.h>  // ImGuiContext::LogBuffer: the text ImGui logged while drawing the panel

#include "app/app.hpp"
#include "ui/theme_style.hpp"
#include "ui/widgets.hpp"

using ms::i18n::format;
using ms::i18n::tr;

namespace ms {

void App::drawPanel() {
    const ImGuiViewport* view = ImGui::GetMainViewport();
    const float s = ImGui::GetIO().DisplayFramebufferScale.x;
    // What changes every frame (clock, frame time) lives in a small status strip
    // below the panel, so that the panel itself is redrawn only when it changes.
    const ImGuiStyle& style = ImGui::GetStyle();
    const int statusLines = lastShot_.empty() ? 2 : 3;
    const float statusHeight = statusLines * ImGui::GetTextLineHeightWithSpacing() + 2.0f * style.WindowPadding.y;
    constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings |
                                        ImGuiWindowFlags_NoBackground;
    ImGui::SetNextWindowPos(ImVec2(view->Pos.x, view->Pos.y + view->Size.y - statusHeight));
    ImGui::SetNextWindowSize(ImVec2(panelWidth_ / s, statusHeight));
    ImGui::Begin("mathsynth-status", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs);
    if (fixedClock_) ImGui::TextDisabled("%s", format(_("t = {1} s (fixed clock) · frame time hidden"), {ui::num(float(clock_))}).c_str());
    else
        ImGui::TextDisabled("%s", format(_("{1} ms / frame · {2} FPS"),
                                         {ui::num(float(smoothedFrameMs_)), ui::num(smoothedFrameMs_ > 0 ? float(1000.0 / smoothedFrameMs_) : 0.0f, 0)})
                                      .c_str());
    ImGui::TextDisabled("%s", _("PgUp/PgDn presets · Home reset · F12 screenshot"));  // same text on every backend: goldens compare across them
    if (!lastShot_.empty()) ImGui::TextDisabled("%s", format(_("screenshot: {1}"), {lastShot_}).c_str());
    ImGui::End();

    ImGui::SetNextWindowPos(view->Pos);
    ImGui::SetNextWindowSize(ImVec2(panelWidth_ / s, view->Size.y - statusHeight));
    ImGui::Begin("mathsynth", nullptr,
                 kFixed);
    // --report's panel_text: every string this window draws (headings, formulas, labels, values),
    // as ImGui's own log records it. Depth 0: no tree node is opened for the log, so the text is
    // the panel's as drawn; ImGui::End() ends the log, so it is read just before.
    const bool capture = !opt_.report.empty();
    if (capture) ImGui::LogToBuffer(0);
    ImGui::TextColored(ui::imColour(ui::currentTheme().accent), "%s  %s", info_.chapter, tr(info_.title));
    if (context_->isWindow()) languageSwitch();  // a control: offscreen images (goldens, docs) have no use for it
    ui::note(tr(info_.summary));
    if (context_->isWindow()) chapterMenu();  // a window only, like the language switch
    if (!shaders_->error().empty()) ui::warning(std::string(_("Shader error (last good program kept):")) + "\n" + shaders_->error());
    if (exercise_) exercise_->drawPanel();

    // Presets: the lecture's steps.
    const auto& presets = params_.presets();
    if (!presets.empty()) {
        ImGui::Separator();
        const char* current = preset_ >= 0 ? tr(presets[size_t(preset_)].title.c_str()) : _("(no preset)");
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::BeginCombo("##preset", current)) {
            for (int i = 0; i < int(presets.size()); ++i)
                if (ImGui::Selectable(tr(presets[size_t(i)].title.c_str()), i == preset_)) goToPreset(i);
            ImGui::EndCombo();
        }
        if (ImGui::Button((std::string(_("◀ Prev")) + "##prev").c_str())) goToPreset(preset_ < 0 ? -1 : preset_ - 1);
        ImGui::SameLine();
        if (ImGui::Button((std::string(_("Next ▶")) + "##next").c_str())) goToPreset(preset_ + 1);
        ImGui::SameLine();
        if (ImGui::Button((std::string(_("Reset")) + "##reset").c_str())) resetToPreset();
        ImGui::SameLine();
        ImGui::TextDisabled("%d / %d", preset_ + 1, int(presets.size()));
    }
    // The live mathematics first: it is what the lecture points at; the sliders follow.
    // "##id" keeps each header's open/closed state when the language changes.
    if (ImGui::CollapsingHeader((std::string(_("Mathematics")) + "##math").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) demo_->drawUi();
    if (ImGui::CollapsingHeader((std::string(_("Parameters")) + "##params").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
        for (const auto& p : params_.all())
            if (!p->isHidden() && p->groupName() != "Camera") p->drawWidget();
        ImGui::PopItemWidth();
    }
    if (ImGui::CollapsingHeader((std::string(_("Camera")) + "##camera").c_str())) {
        ImGui::PushItemWidth(-ImGui::GetFontSize() * 7.0f);
        for (const auto& p : params_.all())
            if (p->groupName() == "Camera") p->drawWidget();
        ImGui::PopItemWidth();
        ui::note(_("Drag: orbit · right-drag: pan · wheel: zoom"));
    }
    if (capture) panelText_ = ImGui::GetCurrentContext()->LogBuffer.c_str();
    ImGui::End();
}

// FR | EN on the title line, right-aligned: the language changes live, the next
// frame draws every string (panel, presets, window title) in it.
void App::languageSwitch() {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float w = ImGui::CalcTextSize("FR").x + ImGui::CalcTextSize("EN").x + 4.0f * style.FramePadding.x + style.ItemSpacing.x;
    const float x = ImGui::GetWindowContentRegionMax().x - w;
    ImGui::SameLine();
    if (ImGui::GetCursorPosX() > x) ImGui::NewLine();  // a long title: the switch goes below it
    ImGui::SetCursorPosX(x);
    for (const i18n::Language lang : {i18n::Language::French, i18n::Language::English}) {
        const bool on = i18n::current() == lang;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, style.Colors[ImGuiCol_ButtonActive]);
        if (ImGui::SmallButton(lang == i18n::Language::French ? "FR" : "EN")) setLanguage(lang);
        if (on) ImGui::PopStyleColor();
        if (lang == i18n::Language::French) ImGui::SameLine();
    }
}

// Lecture mode: the step's title and caption, large, in a band at the bottom of the scene, with
// the step number ("3 / 7"); before the first step, the chapter's title and summary.
void App::drawLecture() {
    ImFont* font = ui_->captionFont();
    if (!font) return;
    const float s = ImGui::GetIO().DisplayFramebufferScale.x;
    const ImGuiViewport* view = ImGui::GetMainViewport();
    const float left = view->Pos.x + panelWidth_ / s, width = view->Size.x - panelWidth_ / s;
    const float titleSize = ui::UiLayer::kCaptionFontPx * ui_->scale(), captionSize = 0.8f * titleSize;
    const float margin = 0.5f * titleSize, pad = 0.45f * titleSize;
    const auto& presets = params_.presets();
    const Preset* step = preset_ >= 0 ? &presets[size_t(preset_)] : nullptr;
    const std::string title = step ? tr(step->title) : std::string(info_.chapter) + "  " + tr(info_.title);
    const std::string caption = step ? (step->caption.empty() ? "" : tr(step->caption)) : tr(info_.summary);
    const std::string number = (step ? std::to_string(preset_ + 1) : std::string("–")) + " / " + std::to_string(presets.size());
    const float numberWidth = font->CalcTextSizeA(titleSize, FLT_MAX, 0.0f, number.c_str()).x;
    const float wrap = std::max(40.0f, width - 2.0f * (margin + pad));
    const ImVec2 titleExtent = font->CalcTextSizeA(titleSize, FLT_MAX, wrap - numberWidth - pad, title.c_str());
    const ImVec2 captionExtent = caption.empty() ? ImVec2(0, 0) : font->CalcTextSizeA(captionSize, FLT_MAX, wrap, caption.c_str());
    const float height = titleExtent.y + (caption.empty() ? 0.0f : 0.35f * titleSize + captionExtent.y) + 2.0f * pad;
    const ImVec2 a(left + margin, view->Pos.y + view->Size.y - margin - height);
    const ImVec2 b(left + width - margin, view->Pos.y + view->Size.y - margin);
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const theme::Theme& theme = ui::currentTheme();
    draw->AddRectFilled(a, b, ui::imColour32(glm::vec3(theme.captionBox), theme.captionBox.a), 0.25f * titleSize);
    const ImVec2 text(a.x + pad, a.y + pad);
    draw->AddText(font, titleSize, text, ui::imColour32(theme.accent), title.c_str(), nullptr, wrap - numberWidth - pad);
    draw->AddText(font, titleSize, ImVec2(b.x - pad - numberWidth, text.y), ui::imColour32(theme.textDisabled), number.c_str());
    if (!caption.empty())
        draw->AddText(font, captionSize, ImVec2(text.x, text.y + titleExtent.y + 0.35f * titleSize), ui::imColour32(theme.text),
                      caption.c_str(), nullptr, wrap);
}

void App::setTheme(theme::Id id) {
    theme_ = id;
    ui_->setTheme(theme::get(id));
    gizmos_->setTheme(theme::get(id));
}

void App::setLanguage(i18n::Language lang) {
    i18n::select(lang);
    context_->setTitle(windowTitle());
}

}  // namespace ms
