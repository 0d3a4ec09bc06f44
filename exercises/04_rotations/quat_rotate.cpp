// Exercise / Exercice quat_rotate — Slide / Diapositive "Les quaternions":
//
//   Q = w + x.i + y.j + z.k
//   v' = Q·(0 + v_x.i + v_y.j + v_z.k)·Q*,     Q* = w − x.i − y.j − z.k,   ‖Q‖ = 1
//
// EN: Return v turned by the rotation of q. Normalise q first: the formula holds for a unit
//   quaternion (q·v·q* scales v by ‖q‖² otherwise). You may use your quatMultiply's formula.
// FR : Renvoyez v tourné par la rotation de q. Normalisez q d'abord : la formule vaut pour un
//   quaternion unitaire (sinon q·v·q* multiplie v par ‖q‖²). Vous pouvez reprendre la formule
//   de votre quatMultiply.
//
// Check it / Vérifiez-le : ./run check quat_rotate
// See it in the demo / Voyez-le dans la démo : ./run exercise quat_rotate
#include "exercise.hpp"

namespace student {

glm::vec3 quatRotate(const glm::quat& q, const glm::vec3& v) {
    TODO();
    return v;
}

}  // namespace student

MS_EXERCISE(quatRotate)
