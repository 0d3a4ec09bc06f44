// Exercise / Exercice matrix_to_quat — Slides / Diapositives "Les matrices de rotation" and / et "Les quaternions":
//
//   [ r11 r12 r13 ]
//   [ r21 r22 r23 ]   ->   Q = w + x.i + y.j + z.k
//   [ r31 r32 r33 ]
//   From the matrix of Q: r11 + r22 + r33 = 4w² − 1, 1 + r11 − r22 − r33 = 4x², ...,
//   r32 − r23 = 4wx, r13 − r31 = 4wy, r21 − r12 = 4wz, r12 + r21 = 4xy, r13 + r31 = 4xz, r23 + r32 = 4yz.
//
// EN: Return the unit quaternion of the rotation matrix r (Q or −Q: both pass). Divide by the
//   largest of 4w, 4x, 4y, 4z: near a half turn w ≈ 0, and dividing by it gives nonsense.
// FR : Renvoyez le quaternion unitaire de la matrice de rotation r (Q ou −Q : les deux passent).
//   Divisez par le plus grand de 4w, 4x, 4y, 4z : près d'un demi-tour w ≈ 0, et diviser par lui
//   ne donne rien de bon.
//
// Check it / Vérifiez-le : ./run check matrix_to_quat
// See it in the demo / Voyez-le dans la démo : ./run exercise matrix_to_quat
#include "exercise.hpp"

namespace student {

glm::quat matrixToQuat(const glm::mat3& r) {
    TODO();
    return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

}  // namespace student

MS_EXERCISE(matrixToQuat)
