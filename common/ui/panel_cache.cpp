#include "ui/panel_cache.hpp"

#include <algorithm>

namespace ms::ui {

namespace {
// The largest middle (old triangles × new ones) compared triangle by triangle; past it, every
// triangle of the middle counts as changed (what the columns were before the comparison).
constexpr size_t kMaxCells = 1 << 14;
}  // namespace

// Past the common beginning and end, the two middles are compared as sequences: the longest run of
// triangles both hold in the same order (a longest common subsequence, by dynamic programming) is
// kept in place, and only the others, old and new, may change a pixel. A pixel that none of those
// touches is touched, in both frames, by the same kept triangles in the same order: it is the same.
glm::ivec2 changedColumns(const PanelTriangles& before, const PanelTriangles& now, size_t band, int width) {
    const std::vector<unsigned>&o = before.bands[band], &n = now.bands[band];
    auto same = [&](size_t i, size_t j) { return before.triangles[o[i]].hash == now.triangles[n[j]].hash; };
    size_t start = 0, endO = o.size(), endN = n.size();
    while (start < endO && start < endN && same(start, start)) ++start;
    while (endO > start && endN > start && same(endO - 1, endN - 1)) --endO, --endN;
    const size_t rows = endO - start, cols = endN - start;
    int left = width, right = 0;
    auto cover = [&](const PanelTriangles::Triangle& t) {
        left = std::min(left, t.box.x);
        right = std::max(right, t.box.z + 1);
    };
    auto coverOld = [&](size_t i) { cover(before.triangles[o[start + i]]); };
    auto coverNew = [&](size_t j) { cover(now.triangles[n[start + j]]); };
    size_t i = 0, j = 0;  // the old and the new triangles of the middle passed so far
    if (rows > 0 && cols > 0 && rows * cols <= kMaxCells) {
        // length[r][c]: the longest common subsequence of old [start + r, endO) and new [start + c, endN).
        thread_local std::vector<unsigned short> length;  // kept from call to call: no allocation a frame
        length.assign((rows + 1) * (cols + 1), 0);
        auto at = [&](size_t r, size_t c) -> unsigned short& { return length[r * (cols + 1) + c]; };
        for (size_t r = rows; r-- > 0;)
            for (size_t c = cols; c-- > 0;)
                at(r, c) = same(start + r, start + c) ? at(r + 1, c + 1) + 1 : std::max(at(r + 1, c), at(r, c + 1));
        // Along one longest common subsequence: a pair alike is kept, a triangle passed over changed.
        while (i < rows && j < cols) {
            if (same(start + i, start + j)) {
                ++i;
                ++j;
            } else if (at(i + 1, j) >= at(i, j + 1)) {
                coverOld(i++);
            } else {
                coverNew(j++);
            }
        }
    }
    for (; i < rows; ++i) coverOld(i);  // the rest (all of a middle too long to compare)
    for (; j < cols; ++j) coverNew(j);
    return {std::max(0, left), std::min(width, right)};
}

}  // namespace ms::ui
