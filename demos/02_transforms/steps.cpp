// mathsynth 1.2 — Transformations, the panel record's step list S1..Sn that builds M, and the
// slide's symbolic matrix of each kind of step.
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "core/language.hpp"
#include "transforms.hpp"

using namespace ms;

namespace ms::transforms {

namespace {
const char* const kAddLabels[] = {"", "+ T", "+ R_i", "+ R_j", "+ R_k", "+ H"};
// The slide's symbolic matrices, row by row.
const char* const kSymT[16] = {"1", "0", "0", "t_x", "0", "1", "0", "t_y", "0", "0", "1", "t_z", "0", "0", "0", "1"};
const char* const kSymRi[16] = {"1", "0",     "0",      "0",  //
                                "0", "cos α", "−sin α", "0",  //
                                "0", "sin α", "cos α",  "0",  //
                                "0", "0",     "0",      "1"};
const char* const kSymRj[16] = {"cos β",  "0", "sin β", "0",  //
                                "0",      "1", "0",     "0",  //
                                "−sin β", "0", "cos β", "0",  //
                                "0",      "0", "0",     "1"};
const char* const kSymRk[16] = {"cos γ", "−sin γ", "0", "0",  //
                                "sin γ", "cos γ",  "0", "0",  //
                                "0",     "0",      "1", "0",  //
                                "0",     "0",      "0", "1"};
const char* const kSymH[16] = {"h_x", "0", "0", "0", "0", "h_y", "0", "0", "0", "0", "h_z", "0", "0", "0", "0", "1"};
const char* const* const kSymbolic[] = {nullptr, kSymT, kSymRi, kSymRj, kSymRk, kSymH};
// Slide "Les rotations": « Matrice de la forme » M = [R₃ₓ₃ 0₃ₓ₁; 0₁ₓ₃ 1].
const char* const kSymRotationBlock[4] = {"R₃ₓ₃", "0₃ₓ₁", "0₁ₓ₃", "1"};
}  // namespace

void describeSlideMatrices(panel::Record& r, const State& d) {
    if (d.steps.empty()) return;
    r.heading("slide_matrices", _("The seed's matrices (slides 1.2)"));
    r.note("slide_size",
           _("In 3D space the matrices are of size 4 × 4 (slide « Appliquer une transformation », remark)."));
    if (d.used[kSlotRi] || d.used[kSlotRj] || d.used[kSlotRk]) {
        r.note("slide_rotation_form", _("A rotation: a matrix of the form"));
        const std::vector<std::string> block(std::begin(kSymRotationBlock), std::end(kSymRotationBlock));
        r.symbolicMatrix("slide_rotation_block", "M", block, 2, 2);
    }
    for (int kind = kSlotT; kind < kSlotCount; ++kind) {
        if (!d.used[size_t(kind)]) continue;
        const std::string key = "slide_" + kSlotNames[size_t(kind)];
        const std::string& symbol = d.kindSymbols[size_t(kind)];
        r.symbolicMatrix(key, symbol, {kSymbolic[kind], kSymbolic[kind] + 16}, 4, 4);
        // Today's numbers beside the symbols when the panel is wide enough, else below them.
        r.matrix(key + "_numbers", symbol, d.kindMatrices[size_t(kind)], 0, 2, false);
        r.beside();
    }
}

Slots compacted(const Slots& slots) {
    Slots packed{};
    size_t n = 0;
    for (int s : slots)
        if (s > kEmpty && s < kSlotCount) packed[n++] = s;
    return packed;
}

namespace {
// "step3": the parameter of slot i (0-based).
std::string slotParam(int i) { return "step" + std::to_string(i + 1); }
// Slots i and j swapped; nothing when j is off the list (S1's ↑, Sn's ↓ do nothing).
panel::Action swapping(const Slots& slots, int i, int j, int count) {
    if (j < 0 || j >= count) return {};
    return panel::Action::setting({{slotParam(i), kSlotNames[size_t(slots[size_t(j)])]},
                                   {slotParam(j), kSlotNames[size_t(slots[size_t(i)])]}});
}
// Slot i removed: the later steps move up, the last slot in use becomes "-".
panel::Action removing(const Slots& slots, int i, int count) {
    std::vector<std::pair<std::string, std::string>> set;
    for (int k = i; k < count; ++k)
        set.emplace_back(slotParam(k), kSlotNames[size_t(k + 1 < count ? slots[size_t(k + 1)] : kEmpty)]);
    return panel::Action::setting(std::move(set));
}
}  // namespace

void describeStepList(panel::Record& r, const Slots& slots, const State& d) {
    json::Value steps = json::Value::array();
    for (size_t i = 0; i < d.steps.size(); ++i) {
        json::Value& step = steps.push(json::Value::object());
        step["symbol"] = d.symbols[i];
        step["matrix"] = d.stepMatrices[i];
    }
    r.value("steps", std::move(steps));
    const int count = int(d.steps.size());  // slots 0..count-1 in use (compacted)
    for (int i = 0; i < count; ++i) {
        using panel::ButtonStyle;
        r.buttons("step_" + std::to_string(i + 1), "S" + std::to_string(i + 1) + " = " + d.symbols[size_t(i)],
                  {{"↑", swapping(slots, i, i - 1, count), ButtonStyle::Up},
                   {"↓", swapping(slots, i, i + 1, count), ButtonStyle::Down},
                   {"×", removing(slots, i, count), ButtonStyle::Small}},
                  7.0f);
    }
    if (count == 0) r.note("no_step", _("No step: M = I, the identity."));
    if (count > d.kindsUsed) r.note("shared_sliders", _("Steps of one kind share one set of sliders."));
    if (count < kMaxSteps) {
        std::vector<panel::Button> add;
        for (int kind = kSlotT; kind < kSlotCount; ++kind)
            add.push_back({kAddLabels[kind], panel::Action::setting({{slotParam(count), kSlotNames[size_t(kind)]}})});
        r.buttons("add_step", "", std::move(add));
    }
}

}  // namespace ms::transforms
