// Exercise / Exercice rotation_i — Slide / Diapositive "Les rotations", angle α autour de i:
//
//   [ 1 0     0      0 ]
//   [ 0 cos α −sin α 0 ]
//   [ 0 sin α cos α  0 ]
//   [ 0 0     0      1 ]
//
// EN: Return the rotation by alpha (in radians) about i.
// FR : Renvoyez la rotation d'angle alpha (en radians) autour de i.
//
// Check it / Vérifiez-le : ./run check rotation_i
// See it in the demo / Voyez-le dans la démo : ./run exercise rotation_i
#include "exercise.hpp"

namespace student {

glm::mat4 rotationI(float alphaRad) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(rotationI)
