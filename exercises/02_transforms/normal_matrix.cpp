// Exercise / Exercice normal_matrix — Slide / Diapositive "Les homothéties": « sinon dilatation anisotropique ».
//
//       [ h_x 0   0   0 ]
//   M = [ 0   h_y 0   0 ]      (and every product of the slides' matrices)
//       [ 0   0   h_z 0 ]
//       [ 0   0   0   1 ]
//   A normal n is not a point: it stays perpendicular to the tangents t, which map as N·t
//   (N the 3x3 block of M). (N^-T·n) • (N·t) = n • t = 0, so n maps by N^-T = cof N / det N.
//
// EN: Return the normal matrix of M: the inverse transpose of its 3x3 block (det ≠ 0 in every
//   case). Normals are compared after normalisation, so any positive multiple (the cofactor
//   matrix when det N > 0) passes; N itself is right only without an anisotropic dilation.
// FR : Renvoyez la matrice des normales de M : l'inverse de la transposée de son bloc 3x3
//   (det ≠ 0 dans tous les cas). Les normales sont comparées une fois normalisées : tout multiple
//   positif (la comatrice quand det N > 0) passe ; N elle-même ne convient que sans dilatation
//   anisotropique.
//
// Check it / Vérifiez-le : ./run check normal_matrix
// See it in the demo / Voyez-le dans la démo : ./run exercise normal_matrix
#include "exercise.hpp"

namespace student {

glm::mat3 inverseTranspose(const glm::mat4& m) {
    TODO();
    return glm::mat3(1.0f);
}

}  // namespace student

MS_EXERCISE(inverseTranspose)
