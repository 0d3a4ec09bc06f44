// Exercise / Exercice perspective — Slide / Diapositive "La projection perspective": plan (i, j) situé à une distance f
// de l'origine suivant k
//
//       [ 1 0 0   0 ]
//   M = [ 0 1 0   0 ]
//       [ 0 0 1   0 ]
//       [ 0 0 1/f 0 ]
//
// EN: Return the slide's perspective matrix for f (f != 0). The checker applies it to points and
//   divides by w, as the demo does: (x, y, z, 1) -> (x, y, z, z/f) ≡ (f·x/z, f·y/z, f, 1).
// FR : Renvoyez la matrice de perspective de la diapositive pour f (f != 0). Le vérificateur
//   l'applique à des points puis divise par w : (x, y, z, 1) -> (x, y, z, z/f) ≡ (f·x/z, f·y/z, f, 1).
//
// Check it / Vérifiez-le : ./run check perspective
// See it in the demo / Voyez-le dans la démo : ./run exercise perspective
#include "exercise.hpp"

namespace student {

glm::mat4 seedPerspective(float f) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(seedPerspective)
