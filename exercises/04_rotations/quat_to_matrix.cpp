// Exercise / Exercice quat_to_matrix — Slides / Diapositives "Les quaternions" and / et "Les matrices de rotation":
// Q = w + x.i + y.j + z.k ->
//
//   [ r11 r12 r13 ]   [ 1−2(y²+z²)  2(xy−wz)    2(xz+wy)   ]
//   [ r21 r22 r23 ] = [ 2(xy+wz)    1−2(x²+z²)  2(yz−wx)   ]
//   [ r31 r32 r33 ]   [ 2(xz−wy)    2(yz+wx)    1−2(x²+y²) ]   (Q unit)
//
// EN: Return the rotation matrix of Q. Q need not be unit: normalise it first.
// FR : Renvoyez la matrice de rotation de Q. Q n'est pas forcément unitaire : normalisez-le d'abord.
//
// Check it / Vérifiez-le : ./run check quat_to_matrix
// See it in the demo / Voyez-le dans la démo : ./run exercise quat_to_matrix
#include "exercise.hpp"

namespace student {

glm::mat3 quatToMatrix(const glm::quat& q) {
    TODO();
    return glm::mat3(1.0f);
}

}  // namespace student

MS_EXERCISE(quatToMatrix)
