// Exercise / Exercice translation — Slide / Diapositive "Les translations": translation de vecteur t = (t_x, t_y, t_z)'
//
//       [ 1 0 0 t_x ]
//   M = [ 0 1 0 t_y ]
//       [ 0 0 1 t_z ]
//       [ 0 0 0 1   ]
//
// EN: Return the 4x4 matrix M of the translation by t. Tip: mat4FromRows(...) takes the 16 entries
//   row by row, as the slide prints them (GLM itself stores columns: m[column][row]).
// FR : Renvoyez la matrice 4x4 M de la translation de vecteur t. Astuce : mat4FromRows(...) prend
//   les 16 coefficients ligne par ligne, comme la diapositive (GLM range par colonnes).
//
// Check it / Vérifiez-le : ./run check translation
// See it in the demo / Voyez-le dans la démo : ./run exercise translation
#include "exercise.hpp"

namespace student {

glm::mat4 translation(const glm::vec3& t) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(translation)
