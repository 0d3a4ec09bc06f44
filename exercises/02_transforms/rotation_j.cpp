// Exercise / Exercice rotation_j — Slide / Diapositive "Les rotations", angle β autour de j:
//
//   [ cos β  0 sin β 0 ]
//   [ 0      1 0     0 ]
//   [ −sin β 0 cos β 0 ]
//   [ 0      0 0     1 ]
//
// EN: Return the rotation by beta (in radians) about j. Look at where the minus sign is.
// FR : Renvoyez la rotation d'angle bêta (en radians) autour de j. Regardez où est le signe moins.
//
// Check it / Vérifiez-le : ./run check rotation_j
// See it in the demo / Voyez-le dans la démo : ./run exercise rotation_j
#include "exercise.hpp"

namespace student {

glm::mat4 rotationJ(float betaRad) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(rotationJ)
