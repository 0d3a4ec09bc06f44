// mathsynth 2 — Rotations, "Les rotations : synthèse": the slide's table (ambiguity,
// linearity, continuity, compactness of Euler, axis-angle, quaternion, matrix), each cell a
// button that opens the preset demonstrating it.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "core/language.hpp"
#include "rotations.hpp"
#include "ui/widgets.hpp"

namespace ms::rotations {

namespace {
// The synthesis table: rows, columns, the seed's answers, and the preset behind each cell.
const char* kTableRow[] = {"Non-ambigüité", "Linéarité", "Continuité", "Compacité"};
const char* kTableCol[] = {"Euler", "Axe-angle", "Quaternions", "Matrice"};
const char* kTableCell[4][4] = {{"Non", "Non", "Non", "Oui"}, {"Oui", "Non", "Non", "Oui"},
                                {"Non", "Non", "Oui", "Non"}, {"3", "3 (4)", "4", "9"}};
const char* kCellPreset[4][4] = {
    {"two-euler-triplets", "axis-angle-half-turn", "q-and-minus-q", "matrix-one-rotation"},
    {"euler-one-axis", "axis-angle-composition", "quaternion-chord", "matrix-linear"},
    {"path-euler-jump", "path-axis-flip", "path-quaternion-smooth", "matrix-lerp"},
    {"compactness", "compactness", "compactness", "compactness"}};
const char* kCellNote[4][4] = {
    {N_("Two Euler triplets, one matrix: Z-Y-X (γ, β, α) and (γ + π, π − β, α + π); at the lock, infinitely many."),
     N_("(u, θ) and (−u, −θ) are one rotation; at θ = π, (u, π) and (−u, π); at θ = 0 any axis."),
     N_("Q and −Q give the same matrix: every rotation has two quaternions."),
     N_("One rotation, one matrix: both Euler triplets above give these nine entries.")},
    {N_("One angle varying on its own is a rotation about one axis at constant speed: Euler lerp is exact there."),
     N_("Composing is not adding: R(u1, θ1)·R(u2, θ2) ≠ R(θ1·u1 + θ2·u2)."),
     N_("(1 − t)·Q0 + t·Q1 leaves the unit sphere (‖·‖ < 1): it must be renormalised, and its speed is not constant."),
     N_("v' = R·v is linear: R·(a + b) = R·a + R·b, and composing is a product.")},
    {N_("A smooth motion through the lock: the angles read back jump (γ, α by 180°)."),
     N_("A smooth turn through θ = π: the axis read back flips to −u and θ comes back down."),
     N_("The same turn: choosing Q or −Q continuously, the quaternion varies smoothly."),
     N_("Interpolating the nine entries: halfway between rotations 90° apart, det = 0.5: not a rotation.")},
    {N_("3 numbers: γ, β, α (Z-Y-X)."), N_("3 numbers θ·u (4 with u and θ apart)."), N_("4 numbers w, x, y, z with ‖Q‖ = 1."),
     N_("9 numbers for 3 degrees of freedom.")}};
}  // namespace

void Rotations::drawTable() {
    ms::ui::heading(_("Les rotations : synthèse (click a cell)"));
    // The whole table where it fits; in a narrow panel (a high UI scale) two tables of two
    // columns each, so that no header or row name is cut.
    const ImGuiStyle& style = ImGui::GetStyle();
    auto textW = [](const char* t) { return ImGui::CalcTextSize(t).x; };
    float rowW = 0.0f, colW = 0.0f;
    for (const char* r : kTableRow) rowW = std::max(rowW, textW(r));
    for (const char* c : kTableCol) colW = std::max(colW, textW(c));
    const float cellPad = 2.0f * style.CellPadding.x + 1.0f;
    const bool split = rowW + 4.0f * colW + 5.0f * cellPad > ImGui::GetContentRegionAvail().x;
    for (int first = 0; first < 4; first += split ? 2 : 4) {
        const int cols = split ? 2 : 4;
        if (!ImGui::BeginTable(first == 0 ? "synthese" : "synthese2", 1 + cols, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp))
            return;
        ImGui::TableSetupColumn("");
        for (int col = first; col < first + cols; ++col) ImGui::TableSetupColumn(kTableCol[col]);
        ImGui::TableHeadersRow();
        for (int row = 0; row < 4; ++row) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextUnformatted(kTableRow[row]);
            for (int col = first; col < first + cols; ++col) {
                ImGui::TableSetColumnIndex(col - first + 1);
                const bool active = row < 3 ? focus_ == 1 + row * 4 + col : focus_ == 13;
                if (active) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(200, 140, 30, 140));
                const std::string id = std::string(kTableCell[row][col]) + "##" + std::to_string(row * 4 + col);
                if (ImGui::SmallButton(id.c_str())) goToPreset(kCellPreset[row][col]);
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", _(kCellNote[row][col]));
            }
        }
        ImGui::EndTable();
    }
    if (focus_ > 0) {
        const int cell = focus_ - 1;
        ms::ui::note(_(kCellNote[cell < 12 ? cell / 4 : 3][cell < 12 ? cell % 4 : 0]));
    }
}

}  // namespace ms::rotations
