#include "ui/label_layout.hpp"

#include <algorithm>
#include <cmath>

namespace ms::ui {

bool boxesOverlap(glm::vec2 aMin, glm::vec2 aSize, glm::vec2 bMin, glm::vec2 bSize) {
    return aMin.x < bMin.x + bSize.x && bMin.x < aMin.x + aSize.x && aMin.y < bMin.y + bSize.y &&
           bMin.y < aMin.y + aSize.y;
}

namespace {

struct Placed {
    glm::vec2 min, size;
    glm::vec4 clip;
};

bool inside(glm::vec2 min, glm::vec2 size, const glm::vec4& clip) {
    return min.x >= clip.x && min.y >= clip.y && min.x + size.x <= clip.x + clip.z && min.y + size.y <= clip.y + clip.w;
}

// Ring r's offsets, in steps of half the label's size: above and below first (a column of labels
// reads as a list), then right and left, then the diagonals.
constexpr glm::ivec2 kDirections[] = {{0, -1}, {0, 1}, {1, 0}, {-1, 0}, {1, -1}, {-1, -1}, {1, 1}, {-1, 1}};

}  // namespace

std::vector<glm::vec2> placeLabels(const std::vector<LabelBox>& labels, float gap) {
    std::vector<size_t> order(labels.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return labels[a].priority > labels[b].priority; });
    std::vector<Placed> placed;
    std::vector<glm::vec2> out(labels.size());
    placed.reserve(labels.size());
    for (const size_t index : order) {
        const LabelBox& l = labels[index];
        const glm::vec2 size = glm::max(l.size, glm::vec2(0.0f));
        const glm::vec2 centred = l.anchor - 0.5f * size;
        const glm::vec2 step = glm::max(0.5f * (size + gap), glm::vec2(1.0f));
        auto free = [&](glm::vec2 min) {
            for (const Placed& p : placed)
                if (p.clip == l.clip && boxesOverlap(min, size, p.min, p.size)) return false;
            return true;
        };
        // From this ring on, the spot straight above clears every placed box: the search ends there.
        float reach = 0.0f;
        for (const Placed& p : placed)
            if (p.clip == l.clip) reach = std::max(reach, std::fabs(p.min.y - centred.y) + p.size.y + size.y);
        const int lastRing = int(std::ceil(reach / step.y)) + 1;
        const bool wantsInside = inside(centred, size, l.clip);
        glm::vec2 chosen = centred - glm::vec2(0.0f, float(lastRing) * step.y);
        int firstFreeRing = -1;
        for (int r = 0; r <= lastRing && (firstFreeRing < 0 || r <= firstFreeRing + 2); ++r) {
            bool done = false;
            for (int k = 0; k < (r == 0 ? 1 : 8) && !done; ++k) {
                const glm::vec2 min = centred + glm::vec2(kDirections[k]) * float(r) * step;
                if (!free(min)) continue;
                if (firstFreeRing < 0) firstFreeRing = r, chosen = min;
                if (!wantsInside || inside(min, size, l.clip)) chosen = min, done = true;
            }
            if (done) break;
        }
        placed.push_back({chosen, size, l.clip});
        out[index] = chosen;
    }
    return out;
}

}  // namespace ms::ui
