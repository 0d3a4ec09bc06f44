// mathsynth 1.2 — Transformations, the step list: the panel's list S1..Sn that builds M, the
// slide's symbolic matrix of each kind of step.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "core/language.hpp"
#include "transforms.hpp"
#include "ui/widgets.hpp"

using namespace ms;

namespace ms::transforms {

namespace {
const char* const kAddLabels[] = {"", "+ T", "+ R_i", "+ R_j", "+ R_k", "+ H"};
// The slide's symbolic matrices, row by row.
const char* const kSymT[16] = {"1", "0", "0", "t_x", "0", "1", "0", "t_y", "0", "0", "1", "t_z", "0", "0", "0", "1"};
const char* const kSymRi[16] = {"1", "0", "0", "0", "0", "cos α", "−sin α", "0", "0", "sin α", "cos α", "0", "0", "0", "0", "1"};
const char* const kSymRj[16] = {"cos β", "0", "sin β", "0", "0", "1", "0", "0", "−sin β", "0", "cos β", "0", "0", "0", "0", "1"};
const char* const kSymRk[16] = {"cos γ", "−sin γ", "0", "0", "sin γ", "cos γ", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1"};
const char* const kSymH[16] = {"h_x", "0", "0", "0", "0", "h_y", "0", "0", "0", "0", "h_z", "0", "0", "0", "0", "1"};
const char* const* const kSymbolic[] = {nullptr, kSymT, kSymRi, kSymRj, kSymRk, kSymH};
// Slide "Les rotations": « Matrice de la forme » M = [R₃ₓ₃ 0₃ₓ₁; 0₁ₓ₃ 1].
const char* const kSymRotationBlock[4] = {"R₃ₓ₃", "0₃ₓ₁", "0₁ₓ₃", "1"};
}  // namespace

void drawSlideMatricesHeading(bool rotationUsed) {
    ui::heading(_("The seed's matrices (slides 1.2)"));
    ui::note(_("In 3D space the matrices are of size 4 × 4 (slide « Appliquer une transformation », remark)."));
    if (!rotationUsed) return;
    ui::note(_("A rotation: a matrix of the form"));
    ui::matrixSymbolic("M", kSymRotationBlock, 2, 2);
}

const char* const* symbolicMatrix(int kind) { return kSymbolic[kind]; }

Slots compacted(const Slots& slots) {
    Slots packed{};
    size_t n = 0;
    for (int s : slots)
        if (s > kEmpty && s < kSlotCount) packed[n++] = s;
    return packed;
}

bool drawStepList(Slots& slots, const std::vector<math::Step>& steps, int kindsUsed) {
    const Slots before = slots;
    int count = 0;
    while (count < kMaxSteps && slots[size_t(count)] != kEmpty) ++count;
    for (int i = 0; i < count; ++i) {
        ImGui::PushID(i);
        ImGui::Text("S%d = %s", i + 1, math::stepSymbol(steps[size_t(i)]).c_str());
        ImGui::SameLine(ImGui::GetFontSize() * 7.0f);
        if (ImGui::ArrowButton("up", ImGuiDir_Up) && i > 0) std::swap(slots[size_t(i)], slots[size_t(i - 1)]);
        ImGui::SameLine();
        if (ImGui::ArrowButton("down", ImGuiDir_Down) && i + 1 < count) std::swap(slots[size_t(i)], slots[size_t(i + 1)]);
        ImGui::SameLine();
        if (ImGui::SmallButton("×")) slots[size_t(i)] = kEmpty;
        ImGui::PopID();
    }
    if (count == 0) ui::note(_("No step: M = I, the identity."));
    if (int(steps.size()) > kindsUsed) ui::note(_("Steps of one kind share one set of sliders."));
    if (count < kMaxSteps)
        for (int kind = kSlotT; kind < kSlotCount; ++kind) {
            if (kind > kSlotT) ImGui::SameLine();
            if (ImGui::SmallButton(kAddLabels[kind])) slots[size_t(count)] = kind;
        }
    return slots != before;
}

}  // namespace ms::transforms
