#include "app/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <imgui.h>
#include <imgui_internal.h>
#include <sstream>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"
#include "app/number.hpp"
#include "ui/theme_style.hpp"
#include "ui/widgets.hpp"

namespace ms {

using i18n::tr;

int editDistance(const std::string& a, const std::string& b) {
    std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = int(j);
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = int(i);
        for (size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string closestOf(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    int bestD = 1 << 30;
    // A clear abbreviation ("ortho" for "orthographic") is a suggestion too.
    if (word.size() >= 3)
        for (const auto& c : candidates)
            if (c.rfind(word, 0) == 0) return c;
    for (const auto& c : candidates) {
        const int d = editDistance(word, c);
        if (d < bestD) {
            bestD = d;
            best = c;
        }
    }
    // Only suggest what is plausibly a typo.
    return bestD <= std::max<int>(2, int(word.size()) / 3) ? best : "";
}

namespace {

// The shortest decimal that reads back as the same float ("0.1", not "0.100000001"): a
// value written into a screenshot or a presets file comes back exactly (--from, Ctrl+S).
std::string fmt(float v) {
    char buf[32];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(v));
        if (std::strtof(buf, nullptr) == v) break;
    }
    return buf;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, sep)) parts.push_back(item);
    if (!s.empty() && s.back() == sep) parts.emplace_back();
    return parts;
}

int componentsOf(ParamType t) {
    switch (t) {
        case ParamType::Color:
        case ParamType::Vec3: return 3;
        case ParamType::Vec4: return 4;
        default: return 1;
    }
}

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
std::string frenchLiteral(const char* format, float v) { return literalFormat(num::displayFormatted(format, double(v))); }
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
        return ImGui::SliderFloat(label, v, min, max, shown.c_str(), french ? kClamp | ImGuiSliderFlags_NoInput : kClamp);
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
        changed |= ImGui::SliderFloat("", &v[i], min, max, shown.c_str(), french ? kClamp | ImGuiSliderFlags_NoInput : kClamp);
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
    return std::string(1, letters[size_t(channel)]) + (i18n::french() ? "\u202F: " : ":") + num::displayFormatted("%.3f", double(v));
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
        changed |= ImGui::DragFloat("", &rgb[i], 1.0f / 255.0f, 0.0f, 1.0f, shown.c_str(), ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoInput);
        ImGui::PopID();
        ImGui::PopItemWidth();
    }
    ImGui::SameLine(0.0f, style.ItemInnerSpacing.x);
    if (ImGui::ColorButton("##swatch", ImVec4(rgb[0], rgb[1], rgb[2], 1.0f), ImGuiColorEditFlags_NoTooltip, ImVec2(square, square)))
        ImGui::OpenPopup("picker");
    if (ImGui::BeginPopup("picker")) {
        ImGui::SetNextItemWidth(square * 12.0f);
        changed |= ImGui::ColorPicker3("##picker", rgb, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoSidePreview |
                                                            ImGuiColorEditFlags_NoLabel | ImGuiColorEditFlags_NoOptions);
        ImGui::EndPopup();
    }
    ImGui::PopID();
    endGroupWithLabel(label);
    return changed;
}

}  // namespace

std::string Param::rangeString() const {
    switch (type_) {
        case ParamType::Bool: return "true|false";
        case ParamType::Enum: {
            std::string s;
            for (size_t i = 0; i < choices_.size(); ++i) {
                if (i) s += '|';
                s += choices_[i];
            }
            return i18n::format(_("one of {1}"), {s});
        }
        case ParamType::Int: return "[" + std::to_string(int(min_)) + ", " + std::to_string(int(max_)) + "]";
        case ParamType::Color: return _("r,g,b each in [0, 1]");
        case ParamType::Vec3:
        case ParamType::Vec4: {
            const std::string range = "[" + fmt(min_) + ", " + fmt(max_) + "]";
            if (!components_.empty()) return i18n::format(_("{1} each in {2}"), {i18n::tr(components_), range});
            return i18n::format(type_ == ParamType::Vec3 ? _("x,y,z each in {1}") : _("x,y,z,w each in {1}"), {range});
        }
        case ParamType::Float: return "[" + fmt(min_) + ", " + fmt(max_) + "]";
    }
    return "";
}

void Param::setFromString(const std::string& text) {
    assign(text);
    notify();
}

void Param::assign(const std::string& text) {
    written();
    auto fail = [&](const std::string& why) {
        throw UsageError(num::badValueMessage(text, i18n::format(_("parameter '{1}'"), {name_}), why, rangeString()));
    };
    auto check = [&](num::Refusal r, const std::string& prefix = "") {
        if (r != num::Refusal::None) fail(prefix + num::refusalReason(r));
    };
    switch (type_) {
        case ParamType::Float: {
            float v = 0.0f;
            check(num::readFloat(text, min_, max_, v));
            *static_cast<float*>(target_) = v;
            return;
        }
        case ParamType::Int: {
            long long v = 0;  // range-checked as 64 bits before it becomes an int
            check(num::readInteger(text, (long long)(min_), (long long)(max_), v));
            *static_cast<int*>(target_) = int(v);
            return;
        }
        case ParamType::Bool: {
            bool v;
            if (text == "true" || text == "1" || text == "on" || text == "yes") v = true;
            else if (text == "false" || text == "0" || text == "off" || text == "no") v = false;
            else fail(_("not a boolean"));
            *static_cast<bool*>(target_) = v;
            return;
        }
        case ParamType::Enum: {
            const auto it = std::find(choices_.begin(), choices_.end(), text);
            if (it == choices_.end()) {
                const std::string near = closestOf(text, choices_);
                fail(near.empty() ? std::string(_("unknown choice")) : i18n::format(_("unknown choice (did you mean '{1}'?)"), {near}));
            }
            *static_cast<int*>(target_) = int(it - choices_.begin());
            return;
        }
        case ParamType::Color:
        case ParamType::Vec3:
        case ParamType::Vec4: {
            const int n = componentsOf(type_);
            const auto parts = split(text, ',');
            if (int(parts.size()) != n) fail(i18n::format(_("expected {1} comma-separated numbers"), {std::to_string(n)}));
            glm::vec4 v(0.0f);
            for (int i = 0; i < n; ++i)
                check(num::readFloat(parts[size_t(i)], min_, max_, v[i]), i18n::format(_("component {1} "), {std::to_string(i + 1)}));
            if (n == 3) *static_cast<glm::vec3*>(target_) = glm::vec3(v);
            else *static_cast<glm::vec4*>(target_) = v;
            return;
        }
    }
}

std::string Param::valueString() const {
    switch (type_) {
        case ParamType::Float: return fmt(*static_cast<float*>(target_));
        case ParamType::Int: return std::to_string(*static_cast<int*>(target_));
        case ParamType::Bool: return *static_cast<bool*>(target_) ? "true" : "false";
        case ParamType::Enum: {
            const int i = *static_cast<int*>(target_);
            return i >= 0 && i < int(choices_.size()) ? choices_[size_t(i)] : "?";
        }
        case ParamType::Color:
        case ParamType::Vec3: {
            const auto& v = *static_cast<glm::vec3*>(target_);
            return fmt(v.x) + "," + fmt(v.y) + "," + fmt(v.z);
        }
        case ParamType::Vec4: {
            const auto& v = *static_cast<glm::vec4*>(target_);
            return fmt(v.x) + "," + fmt(v.y) + "," + fmt(v.z) + "," + fmt(v.w);
        }
    }
    return "";
}

std::string Param::defaultString() const {
    switch (type_) {
        case ParamType::Float: return fmt(def_.x);
        case ParamType::Int: return std::to_string(int(def_.x));
        case ParamType::Bool: return def_.x != 0.0f ? "true" : "false";
        case ParamType::Enum: return choices_[size_t(def_.x)];
        case ParamType::Color:
        case ParamType::Vec3: return fmt(def_.x) + "," + fmt(def_.y) + "," + fmt(def_.z);
        case ParamType::Vec4: return fmt(def_.x) + "," + fmt(def_.y) + "," + fmt(def_.z) + "," + fmt(def_.w);
    }
    return "";
}

int Param::componentCount() const { return componentsOf(type_); }

glm::vec4 Param::components() const {
    switch (type_) {
        case ParamType::Float: return glm::vec4(*static_cast<float*>(target_), 0.0f, 0.0f, 0.0f);
        case ParamType::Int:
        case ParamType::Enum: return glm::vec4(float(*static_cast<int*>(target_)), 0.0f, 0.0f, 0.0f);
        case ParamType::Bool: return glm::vec4(*static_cast<bool*>(target_) ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f);
        case ParamType::Color:
        case ParamType::Vec3: return glm::vec4(*static_cast<glm::vec3*>(target_), 0.0f);
        case ParamType::Vec4: return *static_cast<glm::vec4*>(target_);
    }
    return glm::vec4(0.0f);
}

void Param::setComponents(const glm::vec4& v) {
    written();
    const glm::vec4 c = glm::clamp(v, glm::vec4(min_), glm::vec4(max_));
    switch (type_) {
        case ParamType::Float: *static_cast<float*>(target_) = c.x; break;
        case ParamType::Int: *static_cast<int*>(target_) = int(std::lround(c.x)); break;
        case ParamType::Enum: *static_cast<int*>(target_) = std::clamp(int(std::lround(v.x)), 0, int(choices_.size()) - 1); break;
        case ParamType::Bool: *static_cast<bool*>(target_) = v.x != 0.0f; break;
        case ParamType::Color:
        case ParamType::Vec3: *static_cast<glm::vec3*>(target_) = glm::vec3(c); break;
        case ParamType::Vec4: *static_cast<glm::vec4*>(target_) = c; break;
    }
}

void Param::reset() {
    written();
    switch (type_) {
        case ParamType::Float: *static_cast<float*>(target_) = def_.x; break;
        case ParamType::Int:
        case ParamType::Enum: *static_cast<int*>(target_) = int(def_.x); break;
        case ParamType::Bool: *static_cast<bool*>(target_) = def_.x != 0.0f; break;
        case ParamType::Color:
        case ParamType::Vec3: *static_cast<glm::vec3*>(target_) = glm::vec3(def_); break;
        case ParamType::Vec4: *static_cast<glm::vec4*>(target_) = def_; break;
    }
}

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
            changed = ImGui::SliderInt(id.c_str(), static_cast<int*>(target_), int(min_), int(max_), "%d", ImGuiSliderFlags_AlwaysClamp);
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

Param& Params::add(const std::string& name, ParamType type, void* target) {
    if (find(name)) throw RuntimeError(i18n::format(_("parameter '{1}' declared twice"), {name}));
    auto p = std::make_unique<Param>();
    p->name_ = name;
    p->type_ = type;
    p->target_ = target;
    p->writes_ = &writes_;
    params_.push_back(std::move(p));
    return *params_.back();
}

Param& Params::addFloat(const std::string& name, float* v, float def, float min, float max) {
    Param& p = add(name, ParamType::Float, v);
    p.def_.x = def;
    p.min_ = min;
    p.max_ = max;
    p.reset();
    return p;
}

Param& Params::addInt(const std::string& name, int* v, int def, int min, int max) {
    Param& p = add(name, ParamType::Int, v);
    p.def_.x = float(def);
    p.min_ = float(min);
    p.max_ = float(max);
    p.reset();
    return p;
}

Param& Params::addBool(const std::string& name, bool* v, bool def) {
    Param& p = add(name, ParamType::Bool, v);
    p.def_.x = def ? 1.0f : 0.0f;
    p.reset();
    return p;
}

Param& Params::addEnum(const std::string& name, int* v, std::vector<std::string> choices, int def) {
    Param& p = add(name, ParamType::Enum, v);
    p.choices_ = std::move(choices);
    p.def_.x = float(def);
    p.reset();
    return p;
}

Param& Params::addColor(const std::string& name, glm::vec3* v, const glm::vec3& def) {
    Param& p = add(name, ParamType::Color, v);
    p.def_ = glm::vec4(def, 0.0f);
    p.min_ = 0.0f;
    p.max_ = 1.0f;
    p.reset();
    return p;
}

Param& Params::addVec3(const std::string& name, glm::vec3* v, const glm::vec3& def, float min, float max) {
    Param& p = add(name, ParamType::Vec3, v);
    p.def_ = glm::vec4(def, 0.0f);
    p.min_ = min;
    p.max_ = max;
    p.reset();
    return p;
}

Param& Params::addVec4(const std::string& name, glm::vec4* v, const glm::vec4& def, float min, float max) {
    Param& p = add(name, ParamType::Vec4, v);
    p.def_ = def;
    p.min_ = min;
    p.max_ = max;
    p.reset();
    return p;
}

const Param* Params::find(const std::string& name) const {
    for (const auto& p : params_)
        if (p->name() == name) return p.get();
    return nullptr;
}

std::string Params::closest(const std::string& name) const {
    std::vector<std::string> names;
    for (const auto& p : params_) names.push_back(p->name());
    return closestOf(name, names);
}

Param& Params::get(const std::string& name) {
    if (const Param* p = find(name)) return const_cast<Param&>(*p);
    const std::string near = closest(name);
    if (near.empty()) throw UsageError(i18n::format(_("unknown parameter '{1}'; see --list-params"), {excerpt(name)}));
    throw UsageError(i18n::format(_("unknown parameter '{1}' (did you mean '{2}'?); see --list-params"), {excerpt(name), near}));
}

void Params::setAssignment(const std::string& a) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
        throw UsageError(i18n::format(_("--set expects NAME=VALUE, got '{1}'; see --list-params"), {excerpt(a)}));
    set(a.substr(0, eq), a.substr(eq + 1));
}

void Params::setAssignments(const std::vector<std::string>& assignments) {
    std::vector<std::string> seen;
    for (const auto& a : assignments) {
        const std::string name = a.substr(0, a.find('='));
        for (const auto& earlier : seen)
            if (earlier.substr(0, earlier.find('=')) == name && find(name))
                throw UsageError(i18n::format(_("parameter '{1}' given twice (--set {2} and --set {3}): allowed once per run"),
                                              {name, earlier, a}));
        setAssignment(a);
        seen.push_back(a);
    }
}

void Params::resetAll() {
    for (auto& p : params_) p->reset();
}

void Params::addPreset(std::string name, std::string title, PresetValues values) {
    addPreset(std::move(name), std::move(title), std::move(values), "");
}

void Params::addPreset(std::string name, std::string title, PresetValues values, std::string caption) {
    presets_.push_back({std::move(name), std::move(title), std::move(values), std::move(caption)});
}

PresetValues combine(PresetValues base, const PresetValues& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

int Params::presetIndex(const std::string& name) const {
    for (size_t i = 0; i < presets_.size(); ++i)
        if (presets_[i].name == name) return int(i);
    // Preset names are kebab-case; rotations' were snake_case (interpolate_all), and a lecture's
    // notes, a teacher's file or a screenshot's metadata (--from) may still say so.
    if (name.find('_') == std::string::npos) return -1;
    std::string kebab = name;
    std::replace(kebab.begin(), kebab.end(), '_', '-');
    for (size_t i = 0; i < presets_.size(); ++i)
        if (presets_[i].name == kebab) return int(i);
    return -1;
}

void Params::caption(const std::string& name, std::string text) {
    const int i = presetIndex(name);
    if (i < 0) throw RuntimeError(i18n::format(_("caption for unknown preset '{1}'"), {name}));
    presets_[size_t(i)].caption = std::move(text);
}

void Params::applyPreset(const std::string& name) {
    const int i = presetIndex(name);
    if (i < 0) {
        std::vector<std::string> names;
        for (const auto& p : presets_) names.push_back(p.name);
        const std::string near = closestOf(name, names);
        if (near.empty()) throw UsageError(i18n::format(_("unknown preset '{1}'; see --list-presets"), {excerpt(name)}));
        throw UsageError(i18n::format(_("unknown preset '{1}' (did you mean '{2}'?); see --list-presets"), {excerpt(name), near}));
    }
    resetAll();
    for (const auto& [k, v] : presets_[size_t(i)].values) set(k, v);
}

}  // namespace ms
