// Parameters, the model: each declared once (type, range, default, modifiers), set by name,
// reset, and the presets that set several at once. Their text is param_text.cpp, their
// widgets param_widgets.cpp.
#include "app/params.hpp"

#include <algorithm>
#include <cstdio>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"

namespace ms {

using i18n::tr;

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
        case ParamType::Enum:
            *static_cast<int*>(target_) = std::clamp(int(std::lround(v.x)), 0, int(choices_.size()) - 1);
            break;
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
    throw UsageError(
        i18n::format(_("unknown parameter '{1}' (did you mean '{2}'?); see --list-params"), {excerpt(name), near}));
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
                throw UsageError(
                    i18n::format(_("parameter '{1}' given twice (--set {2} and --set {3}): allowed once per run"),
                                 {name, earlier, a}));
        setAssignment(a);
        seen.push_back(a);
    }
}

void Params::setAll(const PresetValues& values) {
    std::vector<std::pair<Param*, std::string>> before;  // every parameter named, found first
    for (const auto& [name, value] : values) before.emplace_back(&get(name), get(name).valueString());
    try {
        for (size_t i = 0; i < values.size(); ++i) before[i].first->setFromString(values[i].second);
    } catch (...) {
        for (auto it = before.rbegin(); it != before.rend(); ++it) it->first->restoreFromString(it->second);
        throw;
    }
}

void Params::resetAll() {
    for (auto& p : params_) p->reset();
    recordBaseline();
}

void Params::recordBaseline() {
    baseline_.clear();
    for (const auto& p : params_) baseline_.push_back(p->valueString());
}

PresetValues Params::changedSincePreset() const {
    PresetValues out;
    for (size_t i = 0; i < params_.size(); ++i) {
        const Param& p = *params_[i];
        const std::string value = p.valueString();
        const std::string& base = i < baseline_.size() ? baseline_[i] : p.defaultString();
        if (!p.following() && value != base) out.emplace_back(p.name(), value);
    }
    return out;
}

void Params::addPreset(std::string name, std::string title, PresetValues values) {
    addPreset(std::move(name), std::move(title), std::move(values), "");
}

void Params::addPreset(std::string name, std::string title, PresetValues values, std::string caption) {
    presets_.push_back({std::move(name), std::move(title), std::move(values), std::move(caption)});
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

void Params::applyPreset(const std::string& name) {
    const int i = presetIndex(name);
    if (i < 0) {
        std::vector<std::string> names;
        for (const auto& p : presets_) names.push_back(p.name);
        const std::string near = closestOf(name, names);
        if (near.empty())
            throw UsageError(i18n::format(_("unknown preset '{1}'; see --list-presets"), {excerpt(name)}));
        throw UsageError(
            i18n::format(_("unknown preset '{1}' (did you mean '{2}'?); see --list-presets"), {excerpt(name), near}));
    }
    resetAll();
    for (const auto& [k, v] : presets_[size_t(i)].values) set(k, v);
    recordBaseline();
}

}  // namespace ms
