#include "gl/overlay.hpp"

#include <algorithm>
#include <type_traits>

namespace ms::gl {

glm::vec2 placeText(const OverlayText& t, glm::vec2 textSize, float fontSize, glm::vec2 density) {
    const glm::vec2 base = t.at / density;
    float x = base.x;
    if (t.align == OverlayText::Align::Centre)
        x = base.x - 0.5f * textSize.x;
    else if (t.align == OverlayText::Align::Right)
        x = base.x - textSize.x;
    x += t.offset.x;
    float y = t.valign == OverlayText::VAlign::Bottom ? base.y - textSize.y : base.y;
    y += t.offset.y;
    if (t.row != 0) y += float(t.row) * fontSize;
    if (t.within.z > 0 && !t.wrap) {
        // Kept in its rectangle across: its left edge no further left than the margin, its
        // right edge no further right (the left edge wins in a rectangle narrower than the text).
        const float lo = float(t.within.x) / density.x + t.margin;
        const float hi = float(t.within.x + t.within.z) / density.x - textSize.x - t.margin;
        x = std::min(std::max(x, lo), hi);
        x = std::max(x, lo);
    }
    return {x, y};
}

float wrapWidth(const OverlayText& t, glm::vec2 density) {
    return t.wrap && t.within.z > 0 ? std::max(1.0f, float(t.within.z) / density.x - 2.0f * t.margin) : 0.0f;
}

namespace {
const char* alignName(OverlayText::Align a) {
    switch (a) {
        case OverlayText::Align::Left: return "left";
        case OverlayText::Align::Centre: return "centre";
        case OverlayText::Align::Right: return "right";
    }
    return "left";
}
}  // namespace

json::Value overlayJson(const Overlay& overlay) {
    json::Value out = json::Value::array();
    for (const OverlayShape& shape : overlay.shapes()) {
        json::Value& v = out.push(json::Value::object());
        std::visit(
            [&v](const auto& s) {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, OverlayText>) {
                    v["shape"] = "text";
                    v["at"] = s.at;
                    v["offset"] = s.offset;
                    v["row"] = s.row;
                    v["align"] = alignName(s.align);
                    v["valign"] = s.valign == OverlayText::VAlign::Top ? "top" : "bottom";
                    v["text"] = s.text;
                    v["color"] = s.color;
                    v["box"] = s.box;
                    v["size"] = s.size;
                    if (s.within.z > 0) {
                        v["within"] = glm::vec4(s.within);
                        v["margin"] = s.margin;
                        v["wrap"] = s.wrap;
                    }
                } else if constexpr (std::is_same_v<T, OverlayLine>) {
                    v["shape"] = "line";
                    v["from"] = s.from;
                    v["to"] = s.to;
                    v["color"] = s.color;
                    v["width"] = s.width;
                } else {
                    v["shape"] = "circle";
                    v["at"] = s.at;
                    v["radius"] = s.radius;
                    v["color"] = s.color;
                    v["width"] = s.width;
                    v["segments"] = s.segments;
                }
            },
            shape);
    }
    return out;
}

}  // namespace ms::gl
