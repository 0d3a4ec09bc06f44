// What the panel's cache (ui_layer.cpp) compares from frame to frame: the triangles it was drawn
// with, band by band of rows, and which columns of a band that changed must be drawn again.
// No GL and no ImGui here: the comparison alone, tested apart (tests/unit/test_panel_cache.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace ms::ui {

struct PanelTriangles {
    struct Triangle {
        std::uint64_t hash;  // its vertices, its command's clip rectangle and texture
        glm::ivec4 box;      // the pixels it may touch: columns x to z, rows y to w (top down), inclusive
    };
    std::vector<Triangle> triangles;           // in the order drawn
    std::vector<std::vector<unsigned>> bands;  // for each band of rows, those that may touch it, in order
    std::vector<std::uint64_t> hashes;         // for each band, a hash of its triangles (none: nothing cached)
    std::vector<size_t> starts;                // each group of lists' first triangle
};

// The columns [x, y) of band `band` whose pixels may differ between the frame drawn with `before`
// and the one drawn with `now`: those that the triangles not kept in place may touch (the old ones
// and the new ones). Kept: those both lists hold in the same order, in their longest common run
// (beginning, end and middle alike). Every other pixel of the band is drawn by the same triangles
// in the same order, so it is the same. Clamped to [0, width); empty (x >= y) where no changed
// triangle touches the column.
glm::ivec2 changedColumns(const PanelTriangles& before, const PanelTriangles& now, size_t band, int width);

}  // namespace ms::ui
