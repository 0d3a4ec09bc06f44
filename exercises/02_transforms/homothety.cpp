// Exercise / Exercice homothety — Slide / Diapositive "Les homothéties":
//
//       [ h_x 0   0   0 ]
//   M = [ 0   h_y 0   0 ]
//       [ 0   0   h_z 0 ]
//       [ 0   0   0   1 ]
//   Remarque : si h_x = h_y = h_z, homothétie, sinon dilatation anisotropique.
//
// EN: Return the homothety (or anisotropic dilation) of factors h = (h_x, h_y, h_z).
// FR : Renvoyez l'homothétie (ou la dilatation anisotropique) de facteurs h = (h_x, h_y, h_z).
//
// Check it / Vérifiez-le : ./run check homothety
// See it in the demo / Voyez-le dans la démo : ./run exercise homothety
#include "exercise.hpp"

namespace student {

glm::mat4 homothety(const glm::vec3& h) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(homothety)
