// The scene overlay (gl/overlay.hpp): where a text goes, worked out by hand from its anchor,
// alignment, offset and rectangle; the list as the browser reads it, in the order queued.
#include <gtest/gtest.h>

#include "gl/overlay.hpp"

using ms::gl::Overlay;
using ms::gl::OverlayText;
using Align = OverlayText::Align;
using VAlign = OverlayText::VAlign;

namespace {
constexpr glm::vec2 kOnePerUi{1.0f, 1.0f};  // framebuffer pixels per UI pixel
constexpr glm::vec2 kTextSize{50.0f, 17.0f};
constexpr float kFont = 17.0f;
}  // namespace

TEST(Overlay, TextIsPlacedFromItsAnchorAlignmentAndOffset) {
    // Left, top: the anchor plus the offset.
    EXPECT_EQ(ms::gl::placeText({.at = {100, 50}, .offset = {6, 4}}, kTextSize, kFont, kOnePerUi), glm::vec2(106, 54));
    // Right, bottom: the text ends at the anchor, above it, then the offset.
    EXPECT_EQ(ms::gl::placeText({.at = {400, 200}, .offset = {-6, -2}, .align = Align::Right, .valign = VAlign::Bottom},
                                kTextSize, kFont, kOnePerUi),
              glm::vec2(400 - 50 - 6, 200 - 17 - 2));
    // Centred across; a second row one font size lower.
    EXPECT_EQ(ms::gl::placeText({.at = {100, 50}, .row = 1, .align = Align::Centre}, kTextSize, kFont, kOnePerUi),
              glm::vec2(75, 67));
}

TEST(Overlay, PositionsAreFramebufferPixelsAndLengthsUiPixels) {
    // Two framebuffer pixels per UI pixel (HiDPI): the anchor halves, the offset does not.
    EXPECT_EQ(ms::gl::placeText({.at = {200, 100}, .offset = {6, 4}}, kTextSize, kFont, {2.0f, 2.0f}),
              glm::vec2(106, 54));
    const OverlayText wrapped{.at = {0, 0}, .within = {0, 0, 300, 100}, .margin = 10, .wrap = true};
    EXPECT_EQ(ms::gl::wrapWidth(wrapped, kOnePerUi), 280.0f);                     // 300 less two margins
    EXPECT_EQ(ms::gl::wrapWidth(wrapped, {2.0f, 2.0f}), 130.0f);                  // 150 UI pixels less two margins
    EXPECT_EQ(ms::gl::wrapWidth({.within = {0, 0, 300, 100}}, kOnePerUi), 0.0f);  // not wrapped
}

TEST(Overlay, TextIsKeptInsideItsRectangleAcross) {
    const glm::ivec4 view{200, 0, 300, 100};  // x from 200 to 500
    auto placedX = [&](float atX, glm::ivec4 within) {
        return ms::gl::placeText({.at = {atX, 50}, .align = Align::Centre, .within = within, .margin = 4}, {100, 17},
                                 kFont, kOnePerUi)
            .x;
    };
    EXPECT_EQ(placedX(350, view), 300.0f);               // inside: centred on its anchor
    EXPECT_EQ(placedX(210, view), 204.0f);               // would start left of the view: the margin
    EXPECT_EQ(placedX(490, view), 500 - 100 - 4.0f);     // would end right of it: ends at the margin
    EXPECT_EQ(placedX(350, {200, 0, 50, 100}), 204.0f);  // a view narrower than the text: its left edge wins
    // A wrapped text is wrapped at the rectangle, not moved.
    EXPECT_EQ(ms::gl::placeText({.at = {210, 50}, .align = Align::Centre, .within = view, .margin = 4, .wrap = true},
                                {100, 17}, kFont, kOnePerUi)
                  .x,
              160.0f);
}

TEST(Overlay, JsonKeepsTheOrderQueued) {
    Overlay o;
    o.text({.at = {10, 20}, .text = "outside view", .box = {0, 0, 0, 0.5f}});
    o.line({0, 0}, {0, 100}, {1, 1, 1, 1}, 2.0f);
    o.circle({50, 60}, 7.0f, {1, 0.5f, 0, 1}, 2.0f, 20);
    // Written out by hand: a text without a rectangle has no within/margin/wrap.
    EXPECT_EQ(
        ms::gl::overlayJson(o).dump(),
        "[\n  {\n    \"shape\": \"text\",\n    \"at\": [10, 20],\n    \"offset\": [0, 0],\n    \"row\": 0,\n"
        "    \"align\": \"left\",\n    \"valign\": \"top\",\n    \"text\": \"outside view\",\n"
        "    \"color\": [1, 1, 1, 1],\n    \"box\": [0, 0, 0, 0.5],\n    \"size\": 1\n  },\n"
        "  {\n    \"shape\": \"line\",\n    \"from\": [0, 0],\n    \"to\": [0, 100],\n    \"color\": [1, 1, 1, 1],\n"
        "    \"width\": 2\n  },\n"
        "  {\n    \"shape\": \"circle\",\n    \"at\": [50, 60],\n    \"radius\": 7,\n    \"color\": [1, 0.5, 0, 1],\n"
        "    \"width\": 2,\n    \"segments\": 20\n  }\n]");
    o.clear();
    EXPECT_TRUE(o.empty());
}
