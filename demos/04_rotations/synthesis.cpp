// mathsynth 2 — Rotations, "Les rotations : synthèse": the slide's table (ambiguity,
// linearity, continuity, compactness of Euler, axis-angle, quaternion, matrix), each cell a
// button that opens the preset demonstrating it.
#include <iterator>
#include <string>
#include <vector>

#include "core/language.hpp"
#include "rotations.hpp"

namespace ms::rotations {

namespace {
// The synthesis table: rows, columns, the seed's answers, and the preset behind each cell.
const char* kTableRow[] = {"Non-ambigüité", "Linéarité", "Continuité", "Compacité"};
const char* kTableCol[] = {"Euler", "Axe-angle", "Quaternions", "Matrice"};
const char* kTableCell[4][4] = {
    {"Non", "Non", "Non", "Oui"}, {"Oui", "Non", "Non", "Oui"}, {"Non", "Non", "Oui", "Non"}, {"3", "3 (4)", "4", "9"}};
const char* kCellPreset[4][4] = {{"two-euler-triplets", "axis-angle-half-turn", "q-and-minus-q", "matrix-one-rotation"},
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
    {N_("3 numbers: γ, β, α (Z-Y-X)."), N_("3 numbers θ·u (4 with u and θ apart)."),
     N_("4 numbers w, x, y, z with ‖Q‖ = 1."), N_("9 numbers for 3 degrees of freedom.")}};
}  // namespace

// The slide's table, each cell opening its preset, the one shown now highlighted and its note below.
void Rotations::describeTable(ms::panel::Record& r) const {
    std::vector<ms::panel::Cell> cells;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            cells.push_back({kTableCell[row][col], ms::panel::Action::toPreset(kCellPreset[row][col]),
                             _(kCellNote[row][col]), row < 3 ? focus_ == 1 + row * 4 + col : focus_ == 13});
    r.table("synthesis", _("Les rotations : synthèse (click a cell)"), {std::begin(kTableCol), std::end(kTableCol)},
            {std::begin(kTableRow), std::end(kTableRow)}, std::move(cells));
    if (focus_ > 0) {
        const int cell = focus_ - 1;
        r.note("synthesis_note", _(kCellNote[cell < 12 ? cell / 4 : 3][cell < 12 ? cell % 4 : 0]));
    }
}

}  // namespace ms::rotations
