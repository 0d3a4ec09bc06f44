// Where the scene's labels go on screen so that none covers another: points that line up
// after an orbit (k·A on one line of sight, homogeneous) project to one pixel, and their
// labels would pile up there. Greedy and deterministic (the goldens stay stable): labels are
// placed by priority, then in the order they were queued (the first keeps its place), each at the
// first spot near its anchor that overlaps nothing placed before it in the same viewport.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace ms::ui {

struct LabelBox {
    glm::vec2 anchor;  // where the label is centred when nothing is in the way (pixels, top-left origin)
    glm::vec2 size;    // the whole box drawn, background included
    glm::vec4 clip;    // its viewport (x, y, w, h): labels collide only with labels of the same one
    int priority = 0;  // placed first when higher (gl::ScreenLabel::priority)
};

// The top-left corner of each label's box, in the order given. Labels are placed by priority,
// then in the order given. The candidates are the centred spot, then rings around it in steps
// of half the label's own size plus `gap` (above, below, right, left, the diagonals; nearest ring
// first); a spot inside the viewport is preferred over one that sticks out, when one is found
// within two rings of the first free spot. Boxes that only
// touch do not overlap. Never two overlapping boxes of one viewport: the search goes on until a
// free spot (rings beyond every placed box are free).
std::vector<glm::vec2> placeLabels(const std::vector<LabelBox>& labels, float gap = 1.0f);

// Whether two boxes (top-left corner, size) share interior pixels.
bool boxesOverlap(glm::vec2 aMin, glm::vec2 aSize, glm::vec2 bMin, glm::vec2 bSize);

}  // namespace ms::ui
