// The numbers of ui/widgets.hpp as text (num, tuple, list, degrees): no ImGui, so that the
// record's text is the same wherever it is drawn (the ImGui panel, --report, the browser).
#include <cmath>

#include <glm/glm.hpp>

#include "core/language.hpp"
#include "core/number.hpp"
#include "ui/widgets.hpp"

namespace ms::ui {

std::string num(float v, int decimals) {
    if (std::isnan(v)) return _("undefined");
    if (std::isinf(v)) return v > 0 ? "+∞" : "−∞";
    return ms::num::displayReal(double(v), decimals);  // French 0,25; never "-0.00"
}

// Entries with a decimal comma need " ; " between them; integers keep the slides' ", ".
std::string tupleSeparator(int decimals) { return decimals > 0 ? i18n::listSeparator() : ", "; }

std::string tuple(const glm::vec3& v, int d) {
    const std::string sep = tupleSeparator(d);
    return "(" + num(v.x, d) + sep + num(v.y, d) + sep + num(v.z, d) + ")";
}

std::string tuple(const glm::vec4& v, int d) {
    const std::string sep = tupleSeparator(d);
    return "(" + num(v.x, d) + sep + num(v.y, d) + sep + num(v.z, d) + sep + num(v.w, d) + ")";
}

std::string list(std::initializer_list<std::string> items) {
    std::string s;
    for (const auto& item : items) s += (s.empty() ? "" : i18n::listSeparator()) + item;
    return "(" + s + ")";
}

std::string degrees(float rad, int decimals) { return num(glm::degrees(rad), decimals) + "°"; }
std::string degrees(const glm::vec3& rad, int decimals) {
    return list({degrees(rad.x, decimals), degrees(rad.y, decimals), degrees(rad.z, decimals)});
}

}  // namespace ms::ui
