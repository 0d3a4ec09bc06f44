// Exercise / Exercice euler_zyx — Slide / Diapositive "Les angles d'Euler ou de Cardan" (one of its conventions, the
// aeronautical one / les « aéronautiques »: Z-Y-X, intrinsic, yaw γ, pitch β, roll α), built on the elementary
// rotations of
// "Les rotations" (angle α about i, β about j, γ about k / angle α autour de i, β autour de j, γ autour de k):
//   R = R_k(γ)·R_j(β)·R_i(α)      anglesRad = (γ, β, α)
//
// EN: Return the 3x3 rotation matrix of the Z-Y-X angles (radians). Watch β = ±90°: the gimbal lock.
// FR : Renvoyez la matrice de rotation 3x3 des angles Z-Y-X (radians). Attention à β = ±90° : le blocage de cardan.
//
// Check it / Vérifiez-le : ./run check euler_zyx
// See it in the demo / Voyez-le dans la démo : ./run exercise euler_zyx
#include "exercise.hpp"

namespace student {

glm::mat3 eulerZyxToMatrix(const glm::vec3& anglesRad) {
    TODO();
    return glm::mat3(1.0f);
}

}  // namespace student

MS_EXERCISE(eulerZyxToMatrix)
