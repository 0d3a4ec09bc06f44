// What the panel draws: the status strip, the title line with its language switch, presets,
// the live mathematics and the parameters; and lecture mode's captions.
#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_internal.h>  // ImGuiContext::LogBuffer: the text ImGui logged while drawing the panel

#include "app/app.hpp"
#include "ui/theme_style.hpp"
#include "ui/ui_scale.hpp"
#include "ui/widgets.hpp"

using ms::i18n::format;
using ms::i18n::tr;

namespace ms {

void App::drawPanel() {
    const ImGuiViewport* view = ImGui::GetMainViewport();
    const float s = ImGui::GetIO().DisplayFramebufferScale.x;
    // What changes often (the clock, the frame time, written twice a second) lives in a small
    // status strip below the panel, its own window: both are the UI layer's cached column, each
    // part of it drawn again only where its triangles change (ui_layer.cpp).
    // Its lines wrap when the panel is narrow (a high UI scale): each is measured before the strip is placed.
    const ImGuiStyle& style = ImGui::GetStyle();
    std::vector<std::string> status;
    if (fixedClock_)
        status.push_back(format(_("t = {1} s (fixed clock) · frame time hidden"), {ui::num(float(clock_))}));
    else if (const double ms = frameReadout_.shownMs(); ms > 0.0)
        status.push_back(format(_("{1} ms / frame · {2} FPS"), {ui::num(float(ms)), ui::num(float(1000.0 / ms), 0)}));
    else  // the first frame: no frame time yet
        status.push_back(format(_("{1} ms / frame · {2} FPS"), {"–", "–"}));
    status.push_back(_(
        "PgUp/PgDn presets · Home reset · F12 screenshot"));  // same text on every backend: goldens compare across them
    if (!lastShot_.empty()) status.push_back(format(_("screenshot: {1}"), {lastShot_}));
    const float statusWidth = panelWidth_ / s - 2.0f * style.WindowPadding.x;
    float statusHeight = 2.0f * style.WindowPadding.y;
    for (const std::string& line : status) statusHeight += ui::wrappedHeight(line, statusWidth) + style.ItemSpacing.y;
    constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                        ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                        ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;
    ImGui::SetNextWindowPos(ImVec2(view->Pos.x, view->Pos.y + view->Size.y - statusHeight));
    ImGui::SetNextWindowSize(ImVec2(panelWidth_ / s, statusHeight));
    ImGui::Begin("mathsynth-status", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs);
    for (const std::string& line : status) ui::muted(line);
    panelOverflowPx_ = itemsPastRightEdge() * s;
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
    if (!shaders_->error().empty())
        ui::warning(std::string(_("Shader error (last good program kept):")) + "\n" + shaders_->error());
    if (exercise_) exercise_->drawPanel();

    // Presets: the lecture's steps.
    const auto& presets = params_.presets();
    if (!presets.empty()) {
        ImGui::Separator();
        const char* current = preset_ >= 0 ? tr(presets[size_t(preset_)].title.c_str()) : _("(no preset)");
        // A title longer than the combo's preview is written whole, wrapped, above a combo that is
        // only its arrow (beside the buttons): a step's title is never cut.
        const float preview = ImGui::GetContentRegionAvail().x - ImGui::GetFrameHeight() - 2.0f * style.FramePadding.x;
        const bool wrapTitle = ImGui::CalcTextSize(current).x > preview;
        if (wrapTitle) ui::formula(current);
        else ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::BeginCombo("##preset", current, wrapTitle ? ImGuiComboFlags_NoPreview : ImGuiComboFlags_None)) {
            for (int i = 0; i < int(presets.size()); ++i)
                if (ImGui::Selectable(tr(presets[size_t(i)].title.c_str()), i == preset_)) goToPreset(i);
            ImGui::EndCombo();
        }
        const std::string prev = std::string(_("◀ Prev")) + "##prev", next = std::string(_("Next ▶")) + "##next",
                          reset = std::string(_("Reset")) + "##reset";
        if (wrapTitle) ui::sameLineIfFits(ui::buttonWidth(prev.c_str()));
        if (ImGui::Button(prev.c_str())) goToPreset(preset_ < 0 ? -1 : preset_ - 1);
        ui::sameLineIfFits(ui::buttonWidth(next.c_str()));
        if (ImGui::Button(next.c_str())) goToPreset(preset_ + 1);
        ui::sameLineIfFits(ui::buttonWidth(reset.c_str()));
        if (ImGui::Button(reset.c_str())) resetToPreset();
        const std::string count = std::to_string(preset_ + 1) + " / " + std::to_string(presets.size());
        ui::sameLineIfFits(ImGui::CalcTextSize(count.c_str()).x);
        ImGui::TextDisabled("%s", count.c_str());
    }
    // The live mathematics first: it is what the lecture points at; the sliders follow.
    // "##id" keeps each header's open/closed state when the language changes.
    if (ImGui::CollapsingHeader((std::string(_("Mathematics")) + "##math").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        describeDemo();
        if (const panel::Action used = panel::drawRecord(record_); !used.empty()) {
            try {
                applyAction(used);
            } catch (const UsageError& e) {  // a demo's action naming what is not there: said, and survived
                showError(e.what());
            }
        }
    }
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
    panelOverflowPx_ = std::max(panelOverflowPx_, itemsPastRightEdge() * s);
    ImGui::End();
}

// How far, in ImGui units, the current window's items reach past its right edge this frame: 0
// when every label, matrix and line fits (ImGui grows CursorMaxPos with each item it lays out).
float App::itemsPastRightEdge() {
    const ImGuiWindow* w = ImGui::GetCurrentWindow();
    return std::max(0.0f, w->DC.CursorMaxPos.x - w->WorkRect.Max.x);
}

float App::wantedUiScale() const {
    if (opt_.uiScale > 0.0f) return opt_.uiScale;
    if (!context_->isWindow()) return lecture_ ? ui::autoUiScale(context_->screenHeight(), capPerPx_) : 1.0f;
    return context_->fullscreen() || lecture_ ? ui::autoUiScale(context_->screenHeight(), capPerPx_)
                                              : context_->contentScale();
}

void App::applyUiScale() {
    const float wanted = wantedUiScale();
    if (wanted == uiScale_) return;
    ui_->setScale(wanted);
    uiScale_ = wanted;
    if (opt_.verbose) std::fprintf(stderr, "%s: UI scale %g\n", info_.id, double(wanted));
}

// Ctrl+= / Ctrl+- choose a scale (kept by a chapter switch, as --ui-scale is); Ctrl+0 goes back
// to the automatic one. The fonts are built again at the next frame, at the new size.
void App::stepUiScale(int direction) {
    opt_.uiScale = direction == 0 ? 0.0f : ui::steppedUiScale(uiScale_, direction);
}

// FR | EN on the title line, right-aligned: the language changes live, the next
// frame draws every string (panel, presets, window title) in it.
void App::languageSwitch() {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float w =
        ImGui::CalcTextSize("FR").x + ImGui::CalcTextSize("EN").x + 4.0f * style.FramePadding.x + style.ItemSpacing.x;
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
    const auto& presets = params_.presets();
    const Preset* step = preset_ >= 0 ? &presets[size_t(preset_)] : nullptr;
    const std::string title = step ? tr(step->title) : std::string(info_.chapter) + "  " + tr(info_.title);
    const std::string caption = step ? (step->caption.empty() ? "" : tr(step->caption)) : tr(info_.summary);
    const std::string number =
        (step ? std::to_string(preset_ + 1) : std::string("–")) + " / " + std::to_string(presets.size());
    // The band takes at most a third of the scene's height: past it (a high UI scale, a long
    // caption) its font is made smaller, down to the size that still gives capitals 2 % of the height.
    const float minTitleSize = ui::kMinCapFraction * view->Size.y / std::max(0.3f, capPerPx_ * 0.8f);
    float titleSize = ui::UiLayer::kCaptionFontPx * ui_->scale(), captionSize = 0, margin = 0, pad = 0, numberWidth = 0,
          wrap = 0, height = 0;
    ImVec2 titleExtent, captionExtent;
    for (;;) {
        captionSize = 0.8f * titleSize;
        margin = 0.5f * titleSize, pad = 0.45f * titleSize;
        numberWidth = font->CalcTextSizeA(titleSize, FLT_MAX, 0.0f, number.c_str()).x;
        wrap = std::max(40.0f, width - 2.0f * (margin + pad));
        titleExtent = font->CalcTextSizeA(titleSize, FLT_MAX, wrap - numberWidth - pad, title.c_str());
        captionExtent =
            caption.empty() ? ImVec2(0, 0) : font->CalcTextSizeA(captionSize, FLT_MAX, wrap, caption.c_str());
        height = titleExtent.y + (caption.empty() ? 0.0f : 0.35f * titleSize + captionExtent.y) + 2.0f * pad;
        if (height <= view->Size.y / 3.0f || titleSize * 0.9f < minTitleSize) break;
        titleSize *= 0.9f;
    }
    const ImVec2 a(left + margin, view->Pos.y + view->Size.y - margin - height);
    const ImVec2 b(left + width - margin, view->Pos.y + view->Size.y - margin);
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const theme::Theme& theme = ui::currentTheme();
    draw->AddRectFilled(a, b, ui::imColour32(glm::vec3(theme.captionBox), theme.captionBox.a), 0.25f * titleSize);
    const ImVec2 text(a.x + pad, a.y + pad);
    draw->AddText(font, titleSize, text, ui::imColour32(theme.accent), title.c_str(), nullptr,
                  wrap - numberWidth - pad);
    draw->AddText(font, titleSize, ImVec2(b.x - pad - numberWidth, text.y), ui::imColour32(theme.textDisabled),
                  number.c_str());
    if (!caption.empty())
        draw->AddText(font, captionSize, ImVec2(text.x, text.y + titleExtent.y + 0.35f * titleSize),
                      ui::imColour32(theme.text), caption.c_str(), nullptr, wrap);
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
