// Exercise / Exercice orthographic — Slide / Diapositive "La projection orthographique":
//
//       [ 1 0 0 0 ]
//   M = [ 0 1 0 0 ]
//       [ 0 0 0 f ]
//       [ 0 0 0 1 ]
//
// EN: Return the slide's orthographic matrix: every point (x, y, z, 1) lands on (x, y, f, 1).
// FR : Renvoyez la matrice orthographique de la diapositive : tout point (x, y, z, 1) va en (x, y, f, 1).
//
// Check it / Vérifiez-le : ./run check orthographic
// See it in the demo / Voyez-le dans la démo : ./run exercise orthographic
#include "exercise.hpp"

namespace student {

glm::mat4 seedOrthographic(float f) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(seedOrthographic)
