// Exercise / Exercice euler_zyx — Slide / Diapositive "Les angles d'Euler ou de Cardan" (one of its conventions: Z-Y-X, intrinsic, yaw ψ,
//
//   pitch θ, roll φ), built on the elementary rotations of "Les rotations":
//   R = R_k(ψ)·R_j(θ)·R_i(φ)      anglesRad = (ψ, θ, φ)
//
// EN: Return the 3x3 rotation matrix of the Z-Y-X angles (radians). Watch θ = ±90°: the gimbal lock.
// FR : Renvoyez la matrice de rotation 3x3 des angles Z-Y-X (radians). Attention à θ = ±90° : le blocage de cardan.
//
// Check it / Vérifiez-le : ./run check euler_zyx      See it in the demo / Voyez-le dans la démo : ./run exercise euler_zyx
#include "exercise.hpp"

namespace student {

glm::mat3 eulerZyxToMatrix(const glm::vec3& anglesRad) {
    TODO();
    return glm::mat3(1.0f);
}

}  // namespace student

MS_EXERCISE(eulerZyxToMatrix)
