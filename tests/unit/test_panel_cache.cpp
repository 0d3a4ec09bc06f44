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

TEST(PanelCache, TrianglesKeptInPlaceBetweenChangedOnesDoNotCount) {
    // A value's first digits (20-30, 40-50) are drawn between the grab and its last digit, and stay:
    // only the grab (100-110, then 104-114) and the last digit (140-150, then 140-151) changed.
    const T first{11, 20, 30}, second{12, 40, 50};
    const glm::ivec2 c = changedColumns(band({frame, grabA, first, second, digitA, label}),
                                        band({frame, grabB, first, second, digitB, label}), 0, kWidth);
    EXPECT_EQ(c, glm::ivec2(100, 152));
    // The same digits, one of them now missing: its columns count, the kept ones still do not.
    EXPECT_EQ(changedColumns(band({grabA, first, second, digitA}), band({grabA, second, digitA}), 0, kWidth),
              glm::ivec2(20, 31));
}

TEST(PanelCache, AnInsertedOrARemovedTriangleChangesItsColumns) {
    EXPECT_EQ(changedColumns(band({frame, label}), band({frame, other, label}), 0, kWidth), glm::ivec2(200, 221));
    EXPECT_EQ(changedColumns(band({frame, other, label}), band({frame, label}), 0, kWidth), glm::ivec2(200, 221));
    // At the end, and at the beginning.
    EXPECT_EQ(changedColumns(band({frame}), band({frame, label}), 0, kWidth), glm::ivec2(320, 331));
    EXPECT_EQ(changedColumns(band({label}), band({frame, label}), 0, kWidth), glm::ivec2(10, 301));
    EXPECT_EQ(changedColumns(band({}), band({other}), 0, kWidth), glm::ivec2(200, 221));
}

TEST(PanelCache, TheSameTrianglesInAnotherOrderChangeWhereTheyOverlap) {
    // Blended, B over A is not A over B where both touch a pixel (columns 140 to 150 here). One of
    // the two stays in place, the other is drawn again, old place and new: either covers the overlap.
    const T a{13, 100, 150}, b{14, 140, 200};
    const glm::ivec2 c = changedColumns(band({frame, a, b, label}), band({frame, b, a, label}), 0, kWidth);
    EXPECT_TRUE(c == glm::ivec2(100, 151) || c == glm::ivec2(140, 201)) << c.x << " to " << c.y;
}

TEST(PanelCache, ARepeatedTriangleIsMatchedInOrder) {
    // Two alike digits ("11"), one triangle between them removed: only its columns change.
    const T one{8, 400, 409};
    EXPECT_EQ(changedColumns(band({one, other, one}), band({one, one}), 0, kWidth), glm::ivec2(200, 221));
}

TEST(PanelCache, AMiddleTooLongToCompareStillCoversWhatChanged) {
    // 300 triangles, each one column wide, the first and the last replaced: too many pairs to compare
    // one by one, so more columns may count, never fewer than the two changed ones.
    PanelTriangles before, now;
    for (PanelTriangles* p : {&before, &now}) {
        p->bands.resize(1);
        p->hashes.assign(1, 0);
        for (int i = 0; i < 300; ++i) {
            const bool replaced = p == &now && (i == 0 || i == 299);
            p->bands[0].push_back(unsigned(p->triangles.size()));
            p->triangles.push_back({std::uint64_t(replaced ? 5000 + i : 1000 + i), glm::ivec4(i, 0, i, 15)});
        }
    }
    const glm::ivec2 c = changedColumns(before, now, 0, kWidth);
    EXPECT_LE(c.x, 0);
    EXPECT_GE(c.y, 300);
}

TEST(PanelCache, ColumnsAreClampedToTheColumn) {
    const T wide{9, -3, 700}, outside{10, 600, 640};
    EXPECT_EQ(changedColumns(band({frame}), band({frame, wide}), 0, kWidth), glm::ivec2(0, kWidth));
    EXPECT_TRUE(empty(changedColumns(band({frame}), band({frame, outside}), 0, kWidth)));
}

}  // namespace
