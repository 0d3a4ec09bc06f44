// A parameter's ImGui widget: sliders, checkbox, combo, colour, with the label placed where it
// is never clipped and French numbers written with their decimal comma. The model is
// params.cpp, the text param_text.cpp.
#include "app/params.hpp"

#include <cstdio>
#include <imgui.h>
#include <imgui_internal.h>
#include <string>

#include "core/language.hpp"
#include "core/number.hpp"
#include "ui/theme_style.hpp"
#include "ui/widgets.hpp"

namespace ms {

using i18n::tr;

namespace {

// ImGui prints a slider's value with the C library's '.', and LC_NUMERIC stays "C".
// In French the value is printed here (num::displayFormatted: its decimal comma, no negative
// zero), and handed to ImGui as a literal format ("%" escaped); typing a value (Ctrl+click) is
// off then, since ImGui would read the comma back with the C library. In English ImGui prints
// it, except a value that would read "-0.000": that one is handed over as the literal "0.000".
std::string literalFormat(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '%') out += '%';
        out += c;
    }
    return out;
}
std::string frenchLiteral(const char* format, float v) {
    return literalFormat(num::displayFormatted(format, double(v)));
}
std::string englishFormat(const char* format, float v) {
    char plain[96];
    std::snprintf(plain, sizeof plain, format, double(v));
    const std::string shown = num::displayFormatted(format, double(v));
    return shown == plain ? std::string(format) : literalFormat(shown);
}

// The end of a multi-field widget's group: its label after the fields, as ImGui's own
// SliderFloat3 and ColorEdit3 place it (the text before any "##").
void endGroupWithLabel(const char* label) {
    const char* end = ImGui::FindRenderedTextEnd(label);
    if (label != end) {
        ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
        ImGui::TextEx(label, end);
    }
    ImGui::EndGroup();
}

// SliderFloat, SliderFloat3, SliderFloat4 in English; the same layout, one slider per
// component (as ImGui's SliderScalarN lays them out), in French or where a negative zero is
// written as 0.
bool sliderFloats(const char* label, float* v, int n, float min, float max, const char* format) {
    constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;
    const bool french = i18n::french();
    bool printedByImGui = !french;
    for (int i = 0; i < n && printedByImGui; ++i) printedByImGui = englishFormat(format, v[i]) == format;
    if (printedByImGui) {
        if (n == 1) return ImGui::SliderFloat(label, v, min, max, format, kClamp);
        if (n == 3) return ImGui::SliderFloat3(label, v, min, max, format, kClamp);
        return ImGui::SliderFloat4(label, v, min, max, format, kClamp);
    }
    if (n == 1) {
        const std::string shown = french ? frenchLiteral(format, *v) : englishFormat(format, *v);
        return ImGui::SliderFloat(label, v, min, max, shown.c_str(),
                                  french ? kClamp | ImGuiSliderFlags_NoInput : kClamp);
    }
    bool changed = false;
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::BeginGroup();
    ImGui::PushID(label);
    ImGui::PushMultiItemsWidths(n, ImGui::CalcItemWidth());
    for (int i = 0; i < n; ++i) {
        ImGui::PushID(i);
        if (i > 0) ImGui::SameLine(0.0f, style.ItemInnerSpacing.x);
        const std::string shown = french ? frenchLiteral(format, v[i]) : englishFormat(format, v[i]);
        changed |=
            ImGui::SliderFloat("", &v[i], min, max, shown.c_str(), french ? kClamp | ImGuiSliderFlags_NoInput : kClamp);
        ImGui::PopID();
        ImGui::PopItemWidth();
    }
    ImGui::PopID();
    endGroupWithLabel(label);
    return changed;
}

// A colour field's text: "R:0.250" as ImGui writes it in English; "V : 0,300" in French (rouge,
// vert, bleu: the channels' letters come from the catalog, as the panel's "pour R, V, B").
std::string colourFieldText(int channel, float v) {
    // TRANSLATORS: the initials of the three colour channels, one letter each (red, green, blue).
    std::string letters = _("RGB");
    if (letters.size() != 3) letters = "RGB";
    return std::string(1, letters[size_t(channel)]) + (i18n::french() ? "\u202F: " : ":") +
           num::displayFormatted("%.3f", double(v));
}

// ImGui's ColorEdit3 in English. In French its fields would write "R:0.250" with the C
// library's '.', so the same layout is drawn with drag fields of our own (colourFieldText) and the
// swatch, which opens ImGui's picker without its number fields, tooltip or English captions.
bool colourEdit(const char* label, float* rgb) {
    if (!i18n::french()) return ImGui::ColorEdit3(label, rgb, ImGuiColorEditFlags_Float);
    const ImGuiStyle& style = ImGui::GetStyle();
    const float square = ImGui::GetFrameHeight();
    bool changed = false;
    ImGui::BeginGroup();
    ImGui::PushID(label);
    ImGui::PushMultiItemsWidths(3, std::max(1.0f, ImGui::CalcItemWidth() - square - style.ItemInnerSpacing.x));
    for (int i = 0; i < 3; ++i) {
        ImGui::PushID(i);
        if (i > 0) ImGui::SameLine(0.0f, style.ItemInnerSpacing.x);
        const std::string shown = literalFormat(colourFieldText(i, rgb[i]));
        // A drag field, as ColorEdit3's (one step a 1/255), that cannot be typed into (see frenchLiteral).
        changed |= ImGui::DragFloat("", &rgb[i], 1.0f / 255.0f, 0.0f, 1.0f, shown.c_str(),
                                    ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoInput);
        ImGui::PopID();
        ImGui::PopItemWidth();
    }
    ImGui::SameLine(0.0f, style.ItemInnerSpacing.x);
    if (ImGui::ColorButton("##swatch", ImVec4(rgb[0], rgb[1], rgb[2], 1.0f), ImGuiColorEditFlags_NoTooltip,
                           ImVec2(square, square)))
        ImGui::OpenPopup("picker");
    if (ImGui::BeginPopup("picker")) {
        ImGui::SetNextItemWidth(square * 12.0f);
        changed |= ImGui::ColorPicker3("##picker", rgb,
                                       ImGuiColorEditFlags_Float | ImGuiColorEditFlags_NoInputs |
                                           ImGuiColorEditFlags_NoSidePreview | ImGuiColorEditFlags_NoLabel |
                                           ImGuiColorEditFlags_NoOptions);
        ImGui::EndPopup();
    }
    ImGui::PopID();
    endGroupWithLabel(label);
    return changed;
}

}  // namespace

bool Param::drawWidget() {
    // The label above the widget where it would be clipped beside it (a long French label, a high UI scale).
    const std::string label = tr(displayLabel()) + (unit_.empty() ? "" : " (" + tr(unit_) + ")");
    const std::string id = type_ == ParamType::Bool ? std::string() : ui::fieldLabel(label, name_);
    const char* f = format_.empty() ? "%.3f" : format_.c_str();
    bool changed = false;
    if (highlight_ > 0.0f) {
        // Changed by the last preset step: the frame takes the theme's accent, fading out (the
        // text on it stays 7:1 all the way: both ends are, and the theme test checks them).
        const theme::Theme& t = ui::currentTheme();
        ImGui::PushStyleColor(ImGuiCol_FrameBg, ui::imColour(glm::mix(t.frameBg, t.changedFrameBg, highlight_)));
    }
    switch (type_) {
        case ParamType::Float:
            changed = sliderFloats(id.c_str(), static_cast<float*>(target_), 1, min_, max_, f);
            break;
        case ParamType::Int:
            changed = ImGui::SliderInt(id.c_str(), static_cast<int*>(target_), int(min_), int(max_), "%d",
                                       ImGuiSliderFlags_AlwaysClamp);
            break;
        case ParamType::Bool: changed = ui::checkbox(label, name_, static_cast<bool*>(target_)); break;
        case ParamType::Enum: {
            int* v = static_cast<int*>(target_);
            // A choice is --set syntax (ASCII, the same in every language); shown translated
            // (the demo marks its choices with N_()).
            if (ImGui::BeginCombo(id.c_str(), tr(choices_[size_t(*v)]).c_str())) {
                for (int i = 0; i < int(choices_.size()); ++i)
                    if (ImGui::Selectable((tr(choices_[size_t(i)]) + "##" + choices_[size_t(i)]).c_str(), i == *v)) {
                        *v = i;
                        changed = true;
                    }
                ImGui::EndCombo();
            }
            break;
        }
        case ParamType::Color:
            changed = colourEdit(id.c_str(), &static_cast<glm::vec3*>(target_)->x);
            break;
        case ParamType::Vec3:
            changed = sliderFloats(id.c_str(), &static_cast<glm::vec3*>(target_)->x, 3, min_, max_, f);
            break;
        case ParamType::Vec4:
            changed = sliderFloats(id.c_str(), &static_cast<glm::vec4*>(target_)->x, 4, min_, max_, f);
            break;
    }
    if (highlight_ > 0.0f) ImGui::PopStyleColor();
    active_ = ImGui::IsItemActive();
    if (!help_.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(help_).c_str());
    if (changed) written(), notify();
    return changed;
}

}  // namespace ms
