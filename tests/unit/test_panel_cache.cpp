// The panel cache's comparison (ui/panel_cache.hpp): which columns of a band of rows must be drawn
// again when its triangles change. Each expected range is worked out by hand from the boxes below:
// a box's columns x to z (inclusive) are the columns [x, z + 1).
#include <gtest/gtest.h>

#include <initializer_list>
#include <utility>

#include "ui/panel_cache.hpp"

namespace {

using ms::ui::changedColumns;
using ms::ui::PanelTriangles;

// A triangle: its hash (what it is) and the columns it may touch (rows 0 to 15, band 0).
struct T {
    std::uint64_t hash;
    int left, right;
};

// One band holding `triangles` in this order (a second band, empty, to show bands are apart).
PanelTriangles band(std::initializer_list<T> triangles) {
    PanelTriangles p;
    p.bands.resize(2);
    for (const T& t : triangles) {
        p.bands[0].push_back(unsigned(p.triangles.size()));
        p.triangles.push_back({t.hash, glm::ivec4(t.left, 0, t.right, 15)});
    }
    p.hashes.assign(2, 0);
    return p;
}

constexpr int kWidth = 500;
// The slider's frame, its grab (at two places), the digits of its value, its label.
const T frame{1, 10, 300}, grabA{2, 100, 110}, grabB{3, 104, 114}, digitA{4, 140, 150}, digitB{5, 140, 151},
    label{6, 320, 330}, other{7, 200, 220};

bool empty(glm::ivec2 c) { return c.x >= c.y; }

TEST(PanelCache, TheSameTrianglesChangeNoColumn) {
    const PanelTriangles a = band({frame, grabA, digitA, label}), b = band({frame, grabA, digitA, label});
    EXPECT_TRUE(empty(changedColumns(a, b, 0, kWidth)));
    EXPECT_TRUE(empty(changedColumns(a, b, 1, kWidth)));  // the empty band
}

TEST(PanelCache, AMovedTriangleChangesItsOldAndItsNewColumns) {
    // The grab moves from 100-110 to 104-114: the columns it left must be drawn again too.
    const glm::ivec2 c = changedColumns(band({frame, grabA, label}), band({frame, grabB, label}), 0, kWidth);
    EXPECT_EQ(c, glm::ivec2(100, 115));
}

TEST(PanelCache, OnlyTheTrianglesBetweenTheCommonBeginningAndEndCount) {
    // The frame (first) and the label (last) are the same: the grab and the digit changed.
    const glm::ivec2 c =
        changedColumns(band({frame, grabA, digitA, label}), band({frame, grabB, digitB, label}), 0, kWidth);
    EXPECT_EQ(c, glm::ivec2(100, 152));
}

TEST(PanelCache, AnInsertedOrARemovedTriangleChangesItsColumns) {
    EXPECT_EQ(changedColumns(band({frame, label}), band({frame, other, label}), 0, kWidth), glm::ivec2(200, 221));
    EXPECT_EQ(changedColumns(band({frame, other, label}), band({frame, label}), 0, kWidth), glm::ivec2(200, 221));
    // At the end, and at the beginning.
    EXPECT_EQ(changedColumns(band({frame}), band({frame, label}), 0, kWidth), glm::ivec2(320, 331));
    EXPECT_EQ(changedColumns(band({label}), band({frame, label}), 0, kWidth), glm::ivec2(10, 301));
    EXPECT_EQ(changedColumns(band({}), band({other}), 0, kWidth), glm::ivec2(200, 221));
}

TEST(PanelCache, TheSameTrianglesInAnotherOrderChangeTheirColumns) {
    // Blended, B over A is not A over B: both are drawn again where they may overlap.
    const glm::ivec2 c =
        changedColumns(band({frame, grabA, other, label}), band({frame, other, grabA, label}), 0, kWidth);
    EXPECT_EQ(c, glm::ivec2(100, 221));
}

TEST(PanelCache, ARepeatedTriangleIsMatchedInOrder) {
    // Two alike digits ("11"), one triangle between them removed: only its columns change.
    const T one{8, 400, 409};
    EXPECT_EQ(changedColumns(band({one, other, one}), band({one, one}), 0, kWidth), glm::ivec2(200, 221));
}

TEST(PanelCache, ColumnsAreClampedToTheColumn) {
    const T wide{9, -3, 700}, outside{10, 600, 640};
    EXPECT_EQ(changedColumns(band({frame}), band({frame, wide}), 0, kWidth), glm::ivec2(0, kWidth));
    EXPECT_TRUE(empty(changedColumns(band({frame}), band({frame, outside}), 0, kWidth)));
}

}  // namespace
