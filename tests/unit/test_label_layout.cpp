// The scene's labels never cover one another (after an orbit, the points k·A of
// homogeneous line up on one line of sight and their labels piled up on one pixel).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ui/label_layout.hpp"

using ms::ui::LabelBox;
using ms::ui::placeLabels;

namespace {

const glm::vec4 kViewport(0.0f, 0.0f, 1280.0f, 720.0f);

// Written out here, not taken from the code under test: two boxes overlap when their
// interiors share a point (boxes that only touch are apart).
bool overlap(glm::vec2 a, glm::vec2 aSize, glm::vec2 b, glm::vec2 bSize) {
    const bool apartX = a.x + aSize.x <= b.x || b.x + bSize.x <= a.x;
    const bool apartY = a.y + aSize.y <= b.y || b.y + bSize.y <= a.y;
    return !(apartX || apartY);
}

void expectNoOverlap(const std::vector<LabelBox>& labels, const std::vector<glm::vec2>& at) {
    ASSERT_EQ(at.size(), labels.size());
    for (size_t i = 0; i < labels.size(); ++i)
        for (size_t j = i + 1; j < labels.size(); ++j)
            if (labels[i].clip == labels[j].clip)
                EXPECT_FALSE(overlap(at[i], labels[i].size, at[j], labels[j].size))
                    << "labels " << i << " at (" << at[i].x << ", " << at[i].y << ") and " << j << " at (" << at[j].x
                    << ", " << at[j].y << ") overlap";
}

}  // namespace

TEST(LabelLayout, CoincidentPointsGetLabelsThatDoNotOverlap) {
    // Twelve labels of different widths on one pixel ("A", "2A", "3A", ... "k·A (1,00 ; 2,00)").
    std::vector<LabelBox> labels;
    for (int i = 0; i < 12; ++i) labels.push_back({{640.0f, 360.0f}, {20.0f + 17.0f * float(i % 5), 18.0f}, kViewport});
    const std::vector<glm::vec2> at = placeLabels(labels);
    expectNoOverlap(labels, at);
    // The first keeps its place, centred on its point; the others stay near it (within a few rows).
    EXPECT_FLOAT_EQ(at[0].x, 640.0f - 10.0f);
    EXPECT_FLOAT_EQ(at[0].y, 360.0f - 9.0f);
    for (size_t i = 0; i < at.size(); ++i) {
        EXPECT_LT(std::abs(at[i].y + 9.0f - 360.0f), 6.0f * 19.0f) << i;
        EXPECT_LT(std::abs(at[i].x - 640.0f), 3.0f * 110.0f) << i;
    }
    // Deterministic: the same labels, the same places (the goldens stay stable).
    EXPECT_EQ(placeLabels(labels), at);
}

TEST(LabelLayout, PointsInALineAndLabelsApartStayWhereTheyAre) {
    // Points that line up, a few pixels apart (the homogeneous orbit), then one far away.
    std::vector<LabelBox> labels;
    for (int i = 0; i < 6; ++i)
        labels.push_back({{400.0f + 3.0f * float(i), 300.0f + 2.0f * float(i)}, {90.0f, 18.0f}, kViewport});
    labels.push_back({{1000.0f, 600.0f}, {90.0f, 18.0f}, kViewport});
    const std::vector<glm::vec2> at = placeLabels(labels);
    expectNoOverlap(labels, at);
    EXPECT_EQ(at.back(), glm::vec2(1000.0f - 45.0f, 600.0f - 9.0f)) << "a label with room moved";
}

TEST(LabelLayout, ViewportsDoNotPushEachOther) {
    // The same spot in two panels (lighting's four views, shading's three): each keeps its place.
    const glm::vec4 left(0.0f, 0.0f, 640.0f, 720.0f), right(640.0f, 0.0f, 640.0f, 720.0f);
    const std::vector<LabelBox> labels = {{{320.0f, 100.0f}, {60.0f, 18.0f}, left},
                                          {{320.0f, 100.0f}, {60.0f, 18.0f}, right}};
    const std::vector<glm::vec2> at = placeLabels(labels);
    EXPECT_EQ(at[0], at[1]);
}

TEST(LabelLayout, ANudgedLabelStaysInsideItsViewport) {
    // Two labels at the top edge: the second goes below the first, not above it out of the picture.
    const std::vector<LabelBox> labels = {{{300.0f, 10.0f}, {80.0f, 18.0f}, kViewport},
                                          {{300.0f, 10.0f}, {80.0f, 18.0f}, kViewport}};
    const std::vector<glm::vec2> at = placeLabels(labels);
    expectNoOverlap(labels, at);
    EXPECT_GE(at[1].y, 0.0f);
    EXPECT_GT(at[1].y, at[0].y);
}

TEST(LabelLayout, ManyLabelsOnOnePointStillNeverOverlap) {
    // Far more than a few rings' worth: the search goes on until each has a free spot.
    std::vector<LabelBox> labels;
    for (int i = 0; i < 80; ++i)
        labels.push_back({{640.0f, 360.0f}, {30.0f + float(i % 7) * 11.0f, 14.0f + float(i % 3) * 4.0f}, kViewport});
    expectNoOverlap(labels, placeLabels(labels));
}

TEST(LabelLayout, TheHigherPriorityKeepsItsPlace) {
    // An axis letter queued first (priority -1) and a point's label on it: the letter moves.
    const std::vector<LabelBox> labels = {{{400.0f, 200.0f}, {14.0f, 18.0f}, kViewport, -1},
                                          {{405.0f, 205.0f}, {120.0f, 18.0f}, kViewport, 0}};
    const std::vector<glm::vec2> at = placeLabels(labels);
    expectNoOverlap(labels, at);
    EXPECT_EQ(at[1], glm::vec2(405.0f - 60.0f, 205.0f - 9.0f)) << "the point's label moved for an axis letter";
}
