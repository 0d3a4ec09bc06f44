// The themes (core/theme.hpp) checked with the colour science they are built on (core/colour.hpp),
// itself checked against published values: WCAG 2.x contrast, CIELAB, Machado et al. 2009.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/colour.hpp"
#include "core/theme.hpp"

using namespace ms;
using colour::Deficiency;

namespace {

const theme::Id kThemes[] = {theme::Id::Dark, theme::Id::Light, theme::Id::Contrast};
const Deficiency kDeficiencies[] = {Deficiency::Protanopia, Deficiency::Deuteranopia, Deficiency::Tritanopia};
const char* kDeficiencyNames[] = {"protanopia", "deuteranopia", "tritanopia"};

constexpr double kAaa = 7.0;          // WCAG 2.x level AAA for body text
constexpr double kAxesApart = 30.0;   // ΔE*ab between two axes as a dichromat sees them
constexpr double kWashedOut = 1.6;    // an axis against the background on a projector at +45 %

glm::vec3 grey(float v) { return glm::vec3(v); }

}  // namespace

// Published values: black on white 21:1; #777 on white 4.48:1 and #595959 7.00:1 (WebAIM's checker).
TEST(Colour, ContrastRatioMatchesWcagExamples) {
    EXPECT_NEAR(colour::contrastRatio(grey(0.0f), grey(1.0f)), 21.0, 1e-6);
    EXPECT_NEAR(colour::contrastRatio(grey(0x77 / 255.0f), grey(1.0f)), 4.48, 0.01);
    EXPECT_NEAR(colour::contrastRatio(grey(1.0f), grey(0x59 / 255.0f)), 7.00, 0.01);  // symmetric
    EXPECT_NEAR(colour::relativeLuminance({1.0f, 0.0f, 0.0f}), 0.2126, 1e-6);
    EXPECT_NEAR(colour::relativeLuminance({0.0f, 1.0f, 0.0f}), 0.7152, 1e-6);
    // ImGui's default dark style: TextDisabled (0.5) on WindowBg (0.06) is below AAA; Text (1.0) is not.
    EXPECT_LT(colour::contrastRatio(grey(0.5f), grey(0.06f)), kAaa);
    EXPECT_GT(colour::contrastRatio(grey(1.0f), grey(0.06f)), kAaa);
}

// sRGB red, green, white in CIELAB (D65): Bruce Lindbloom's calculator.
TEST(Colour, LabMatchesPublishedValues) {
    const glm::vec3 red = colour::toLab({1.0f, 0.0f, 0.0f}), green = colour::toLab({0.0f, 1.0f, 0.0f}),
                    white = colour::toLab(grey(1.0f));
    EXPECT_NEAR(red.x, 53.24f, 0.05f);
    EXPECT_NEAR(red.y, 80.09f, 0.1f);
    EXPECT_NEAR(red.z, 67.20f, 0.1f);
    EXPECT_NEAR(green.x, 87.73f, 0.05f);
    EXPECT_NEAR(green.y, -86.18f, 0.1f);
    EXPECT_NEAR(green.z, 83.18f, 0.1f);
    EXPECT_NEAR(white.x, 100.0f, 0.01f);
    EXPECT_NEAR(white.y, 0.0f, 0.02f);
    EXPECT_NEAR(white.z, 0.0f, 0.02f);
}

// A primary in, the matrix's column out (linear light): the paper's severity-1.0 numbers.
TEST(Colour, DichromacyIsMachadoMatrix) {
    auto linear = [](const glm::vec3& srgb) { return colour::toLinear(srgb); };
    const glm::vec3 redForDeuteranope = linear(colour::simulate({1.0f, 0.0f, 0.0f}, Deficiency::Deuteranopia));
    EXPECT_NEAR(redForDeuteranope.r, 0.367322f, 1e-4f);
    EXPECT_NEAR(redForDeuteranope.g, 0.280085f, 1e-4f);
    EXPECT_NEAR(redForDeuteranope.b, 0.0f, 1e-4f);  // -0.011820 clamped
    const glm::vec3 greenForProtanope = linear(colour::simulate({0.0f, 1.0f, 0.0f}, Deficiency::Protanopia));
    EXPECT_NEAR(greenForProtanope.r, 1.0f, 1e-4f);  // 1.052583 clamped
    EXPECT_NEAR(greenForProtanope.g, 0.786281f, 1e-4f);
    const glm::vec3 blueForTritanope = linear(colour::simulate({0.0f, 0.0f, 1.0f}, Deficiency::Tritanopia));
    EXPECT_NEAR(blueForTritanope.b, 0.303900f, 1e-4f);
    EXPECT_NEAR(blueForTritanope.g, 0.147602f, 1e-4f);
    // White stays white for every deficiency (each row sums to 1).
    for (Deficiency d : kDeficiencies) EXPECT_NEAR(colour::simulate(grey(1.0f), d).g, 1.0f, 1e-3f);
}

TEST(Colour, WithContrastReachesTheRatioAndKeepsWhatPasses) {
    const glm::vec3 yellow(1.0f, 0.85f, 0.2f);
    EXPECT_EQ(colour::withContrast(yellow, grey(0.1f), 4.5), yellow);
    const glm::vec3 darker = colour::withContrast(yellow, grey(0.95f), 4.5);
    EXPECT_GE(colour::contrastRatio(darker, grey(0.95f)), 4.5);
    EXPECT_LT(colour::contrastRatio(darker, grey(0.95f)), 4.6);  // no further than it must
    EXPECT_GT(darker.r, darker.b);                               // still a yellow-brown
}

// Every text colour the panel draws, on every surface it is drawn on, at least 7:1.
TEST(Theme, PanelTextIsAtLeast7To1) {
    for (theme::Id id : kThemes) {
        const theme::Theme& t = theme::get(id);
        struct Named { const char* name; glm::vec3 c; };
        const std::vector<Named> texts = {{"text", t.text},
                                          {"textSecondary", t.textSecondary},
                                          {"textDisabled", t.textDisabled},
                                          {"heading", t.heading},
                                          {"accent", t.accent},
                                          {"warning", t.warning}};
        // The status line, notes, headings and the title are drawn on the panel; menus on the popup.
        for (const Named& fg : texts)
            for (const Named& bg : {Named{"panelBg", t.panelBg}, Named{"popupBg", t.popupBg}})
                EXPECT_GE(colour::contrastRatio(fg.c, bg.c), kAaa) << t.code << ": " << fg.name << " on " << bg.name;
        // Labels, values and buttons' text on every widget state; a slider's value over its grab; a
        // changed slider's frame through its whole fade.
        std::vector<Named> widgets = {
            {"frameBg", t.frameBg},      {"frameBgHovered", t.frameBgHovered}, {"frameBgActive", t.frameBgActive},
            {"button", t.button},        {"buttonHovered", t.buttonHovered},   {"buttonActive", t.buttonActive},
            {"header", t.header},        {"headerHovered", t.headerHovered},   {"headerActive", t.headerActive},
            {"sliderGrab", t.sliderGrab}};
        for (float f = 0.0f; f <= 1.0f; f += 0.125f)
            widgets.push_back({"changedFrameBg (fading)", glm::mix(t.frameBg, t.changedFrameBg, f)});
        for (const Named& bg : widgets)
            EXPECT_GE(colour::contrastRatio(t.text, bg.c), kAaa) << t.code << ": text on " << bg.name;
        // The lecture caption's box over any scene: over black and over white.
        for (const glm::vec3& under : {grey(0.0f), grey(1.0f), t.sceneBg}) {
            const glm::vec3 box = colour::over(t.captionBox, under);
            EXPECT_GE(colour::contrastRatio(t.text, box), kAaa) << t.code << ": caption text on its box";
            EXPECT_GE(colour::contrastRatio(t.accent, box), kAaa) << t.code << ": caption title on its box";
        }
    }
}

// i, j, k apart for everyone: pairwise ΔE*ab after each dichromat simulation, and each axis
// apart from the scene's background. The old red / green / blue fails it (a deuteranope's olive).
TEST(Theme, AxesStayApartForColourBlindViewers) {
    auto minPairDeltaE = [](const glm::vec3 axis[3], Deficiency d) {
        glm::vec3 s[3];
        for (int a = 0; a < 3; ++a) s[a] = colour::simulate(axis[a], d);
        return std::min({colour::deltaE(s[0], s[1]), colour::deltaE(s[0], s[2]), colour::deltaE(s[1], s[2])});
    };
    const glm::vec3 oldAxes[3] = {{0.95f, 0.3f, 0.3f}, {0.35f, 0.9f, 0.35f}, {0.35f, 0.55f, 1.0f}};
    EXPECT_LT(minPairDeltaE(oldAxes, Deficiency::Deuteranopia), kAxesApart)
        << "the check would not catch red against green";
    for (theme::Id id : kThemes) {
        const theme::Theme& t = theme::get(id);
        for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b) EXPECT_GE(colour::deltaE(t.axis[a], t.axis[b]), kAxesApart) << t.code;
        for (int i = 0; i < 3; ++i) {
            const Deficiency d = kDeficiencies[i];
            EXPECT_GE(minPairDeltaE(t.axis, d), kAxesApart) << t.code << " under " << kDeficiencyNames[i];
            for (int a = 0; a < 3; ++a)
                EXPECT_GE(colour::deltaE(colour::simulate(t.axis[a], d), colour::simulate(t.sceneBg, d)), kAxesApart)
                    << t.code << ": axis " << a << " against the background under " << kDeficiencyNames[i];
        }
    }
}

// A washed-out projector (+45 % of white on every pixel): no axis fades into the background, and
// they stay apart. The old blue k (and red i) fall below it.
TEST(Theme, AxesSurviveAWashedOutProjector) {
    auto washedContrast = [](const glm::vec3& c, const glm::vec3& bg) {
        return colour::contrastRatio(colour::washOut(c, 0.45f), colour::washOut(bg, 0.45f));
    };
    EXPECT_LT(washedContrast({0.35f, 0.55f, 1.0f}, theme::get(theme::Id::Dark).sceneBg), kWashedOut) << "the old k";
    for (theme::Id id : kThemes) {
        const theme::Theme& t = theme::get(id);
        for (int a = 0; a < 3; ++a)
            EXPECT_GE(washedContrast(t.axis[a], t.sceneBg), kWashedOut) << t.code << ": axis " << a;
        for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b)
                EXPECT_GE(colour::deltaE(colour::washOut(t.axis[a], 0.45f), colour::washOut(t.axis[b], 0.45f)), 25.0)
                    << t.code;
    }
}

// Scene labels: the label's colour kept at 4.5:1 on its box, whatever a demo chose.
TEST(Theme, LabelColoursAreReadableOnTheirBox) {
    const glm::vec3 demoColours[] = {
        grey(1.0f), {1.0f, 0.85f, 0.2f}, {0.95f, 0.4f, 0.9f}, {0.3f, 0.5f, 1.0f}, grey(0.0f)};
    for (theme::Id id : kThemes) {
        const theme::Theme& t = theme::get(id);
        const glm::vec3 box = colour::over(t.labelBox, t.sceneBg);
        for (const glm::vec3& c : demoColours)
            EXPECT_GE(colour::contrastRatio(colour::withContrast(c, box, 4.5), box), 4.5) << t.code;
    }
}

TEST(Theme, NamesParseAndF3Cycles) {
    for (theme::Id id : kThemes) {
        EXPECT_EQ(theme::parse(theme::get(id).code), id);
        EXPECT_EQ(theme::get(id).id, id);
    }
    EXPECT_FALSE(theme::parse("Dark"));
    EXPECT_FALSE(theme::parse(""));
    EXPECT_FALSE(theme::parse("blue"));
    EXPECT_EQ(theme::next(theme::next(theme::next(theme::Id::Dark))), theme::Id::Dark);
    EXPECT_NE(theme::next(theme::Id::Dark), theme::next(theme::next(theme::Id::Dark)));
    EXPECT_EQ(std::string(theme::kAllowed), "dark|light|contrast");
}
