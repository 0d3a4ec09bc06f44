// Exercise / Exercice quat_multiply — Slide / Diapositive "Les quaternions": « Généralisation des nombres complexes à 4
// composantes. »
//
//   Q = w + x.i + y.j + z.k,     i² = j² = k² = ijk = −1
//   (w_a + v_a)(w_b + v_b) = w_a·w_b − v_a • v_b + w_a·v_b + w_b·v_a + v_a × v_b
//
// EN: Return the product a·b (glm::quat(w, x, y, z)). As rotations, a·b is "b, then a": the
//   rotation of a·b is the rotation of a composed with that of b, like R_a·R_b.
// FR : Renvoyez le produit a·b (glm::quat(w, x, y, z)). Comme rotations, a·b veut dire « b, puis
//   a » : la rotation de a·b est celle de a composée avec celle de b, comme R_a·R_b.
//
// Check it / Vérifiez-le : ./run check quat_multiply
// See it in the demo / Voyez-le dans la démo : ./run exercise quat_multiply
#include "exercise.hpp"

namespace student {

glm::quat quatMultiply(const glm::quat& a, const glm::quat& b) {
    TODO();
    return a;
}

}  // namespace student

MS_EXERCISE(quatMultiply)
