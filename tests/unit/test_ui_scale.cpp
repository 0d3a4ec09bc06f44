// The automatic UI scale (ui/ui_scale.hpp): panel capitals at least 2 % of the screen's height,
// in quarter steps, from the font's own capital height; and Ctrl+= / Ctrl+-'s steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <imgui.h>

#include "test_config.hpp"
#include "font_mutants.hpp"
#include "ui/font_file.hpp"
#include "ui/ui_scale.hpp"

using ms::ui::autoUiScale;
using ms::ui::steppedUiScale;

namespace {
// The capital E's height as stb_truetype rasterises it (through an ImGui atlas, the way the panel
// loads its font), for the font loaded `sizePx` high: an oracle independent of the outline
// header that the code under test reads.
float rasterisedCapPx(const std::vector<unsigned char>& font, float sizePx) {
    static const ImWchar kE[] = {'E', 'E', 0};
    ImGui::CreateContext();
    void* data = IM_ALLOC(font.size());
    std::memcpy(data, font.data(), font.size());
    ImFontConfig cfg;
    cfg.OversampleV = 1;
    ImFont* f = ImGui::GetIO().Fonts->AddFontFromMemoryTTF(data, int(font.size()), sizePx, &cfg, kE);
    float h = 0.0f;
    if (f && ImGui::GetIO().Fonts->Build())
        if (const ImFontGlyph* g = f->FindGlyphNoFallback('E')) h = g->Y1 - g->Y0;
    ImGui::DestroyContext();
    return h;
}
}  // namespace

TEST(UiScale, CapitalHeightOfTheFont) {
    const std::vector<unsigned char> font = ms::test::readBytes(MATHSYNTH_FONT_FILE);
    const float cap = ms::ui::capHeightPerPx(font);
    // DejaVu Sans's metrics: capitals 1493 font units high, ascender 1901, descender -483.
    EXPECT_NEAR(cap, 1493.0f / 2384.0f, 1e-4f);
    // Rasterised 400 px high, the E's bitmap box is its outline's height within a pixel or two.
    EXPECT_NEAR(rasterisedCapPx(font, 400.0f), 400.0f * cap, 2.0f);
    EXPECT_EQ(ms::ui::capHeightPerPx({1, 2, 3}), 0.0f) << "not a font: no capital height";
}

// Closed form: the scale s wants 16 px * s * cap >= 0.02 * H, rounded up to a quarter.
TEST(UiScale, AutomaticFromTheScreenHeight) {
    const float cap = 1493.0f / 2384.0f;  // 10.02 px capitals at scale 1
    EXPECT_FLOAT_EQ(autoUiScale(1080, cap), 2.25f);  // 21.6 / 10.02 = 2.156: capitals 22.5 px
    EXPECT_FLOAT_EQ(autoUiScale(720, cap), 1.5f);    // 14.4 / 10.02 = 1.437
    EXPECT_FLOAT_EQ(autoUiScale(768, cap), 1.75f);   // 15.36 / 10.02 = 1.533
    EXPECT_FLOAT_EQ(autoUiScale(1200, cap), 2.5f);   // 24 / 10.02 = 2.395
    EXPECT_FLOAT_EQ(autoUiScale(480, cap), 1.0f);    // 0.96: never below 1
    EXPECT_FLOAT_EQ(autoUiScale(2160, cap), 4.0f);   // 4.31: --ui-scale's upper end
    EXPECT_FLOAT_EQ(autoUiScale(0, cap), 1.0f);      // no screen known
    EXPECT_FLOAT_EQ(autoUiScale(1080, 0.0f), 1.0f);  // no font metrics
    // Every height: capitals reach 2 % (unless the scale is at its top), and a quarter less would not.
    for (int h = 200; h <= 4000; h += 7) {
        const float s = autoUiScale(h, cap), capPx = 16.0f * s * cap, need = 0.02f * float(h);
        EXPECT_EQ(std::fmod(s, 0.25f), 0.0f) << h;
        if (s < 4.0f) EXPECT_GE(capPx, need - 1e-3f) << "screen " << h << " px: scale " << s;
        if (s > 1.0f)
            EXPECT_LT(16.0f * (s - 0.25f) * cap, need)
                << "screen " << h << " px: scale " << s << " is not the smallest";
    }
}

TEST(UiScale, CtrlPlusMinusSteps) {
    EXPECT_FLOAT_EQ(steppedUiScale(1.0f, +1), 1.25f);
    EXPECT_FLOAT_EQ(steppedUiScale(2.25f, -1), 2.0f);
    EXPECT_FLOAT_EQ(steppedUiScale(1.1f, +1), 1.25f);  // a content scale between quarters: to the next quarter
    EXPECT_FLOAT_EQ(steppedUiScale(1.1f, -1), 1.0f);
    EXPECT_FLOAT_EQ(steppedUiScale(4.0f, +1), 4.0f);  // the ends of --ui-scale's range hold
    EXPECT_FLOAT_EQ(steppedUiScale(0.5f, -1), 0.5f);
}
