// Exercise / Exercice rotation_k — Slide / Diapositive "Les rotations", angle γ autour de k:
//
//   [ cos γ −sin γ 0 0 ]
//   [ sin γ cos γ  0 0 ]
//   [ 0     0      1 0 ]
//   [ 0     0      0 1 ]
//
// EN: Return the rotation by gamma (in radians) about k.
// FR : Renvoyez la rotation d'angle gamma (en radians) autour de k.
//
// Check it / Vérifiez-le : ./run check rotation_k
// See it in the demo / Voyez-le dans la démo : ./run exercise rotation_k
#include "exercise.hpp"

namespace student {

glm::mat4 rotationK(float gammaRad) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(rotationK)
