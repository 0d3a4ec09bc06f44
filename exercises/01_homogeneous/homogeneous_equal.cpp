// Exercise / Exercice homogeneous_equal — Slide / Diapositive "Propriété : l'égalité":
//
//   A = (x_A, y_A, z_A, w_A) et B = (x_B, y_B, z_B, w_B) sont égaux ssi
//   ∃ k ∈ ℝ tq x_A = k.x_B, y_A = k.y_B, z_A = k.z_B et w_A = k.w_B.
//
// EN: Return true when A ≡ B: some real k ≠ 0 gives A = k·B, every coordinate within tol (relative
//   to the largest |coordinate|). Points at infinity (w = 0) are equal too when proportional;
//   (0, 0, 0, 0) is equal to nothing.
// FR : Renvoyez vrai si A ≡ B : un réel k ≠ 0 donne A = k·B, chaque coordonnée à tol près (relatif
//   à la plus grande |coordonnée|). Les points à l'infini (w = 0) proportionnels sont égaux
//   aussi ; (0, 0, 0, 0) n'est égal à rien.
//
// Check it / Vérifiez-le : ./run check homogeneous_equal
// See it in the demo / Voyez-le dans la démo : ./run exercise homogeneous_equal
#include "exercise.hpp"

namespace student {

bool homogeneousEqual(const glm::vec4& a, const glm::vec4& b, float tol) {
    TODO();
    return false;
}

}  // namespace student

MS_EXERCISE(homogeneousEqual)
