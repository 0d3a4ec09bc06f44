// Parameters as text: a value read from --set, a preset or a screenshot's metadata (with the
// one-line refusal naming what is allowed), written back exactly, and the names a typo is
// closest to. The model is params.cpp, the widgets param_widgets.cpp.
#include "app/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/number.hpp"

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
                fail(near.empty() ? std::string(_("unknown choice"))
                                  : i18n::format(_("unknown choice (did you mean '{1}'?)"), {near}));
            }
            *static_cast<int*>(target_) = int(it - choices_.begin());
            return;
        }
        case ParamType::Color:
        case ParamType::Vec3:
        case ParamType::Vec4: {
            const int n = componentsOf(type_);
            const auto parts = split(text, ',');
            if (int(parts.size()) != n)
                fail(i18n::format(_("expected {1} comma-separated numbers"), {std::to_string(n)}));
            glm::vec4 v(0.0f);
            for (int i = 0; i < n; ++i)
                check(num::readFloat(parts[size_t(i)], min_, max_, v[i]),
                      i18n::format(_("component {1} "), {std::to_string(i + 1)}));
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

}  // namespace ms
