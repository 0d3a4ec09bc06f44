// Exercise / Exercice gimbal_lock — Slide / Diapositive "Les angles d'Euler ou de Cardan", inconvénients : « Ambigüité
// de certaines configurations ; rupture de la continuité ».
//
//   The slide's letters (« Les rotations »): α about i, β about j, γ about k; anglesRad in the order applied.
//   Z-Y-X: R = R_k(γ)·R_j(β)·R_i(α), X-Y-Z (Cardan): R = R_i(α)·R_j(β)·R_k(γ)   lose a degree of freedom when cos β = 0
//   Z-X-Z (Euler):  R = R_k(γ)·R_i(α)·R_k(γ′)                                    when sin α = 0
//   (the middle angle is always anglesRad.y)
//
// EN: Return true when the triple anglesRad (radians) is at the gimbal lock of the
//   convention: the first and third axes turn about the same line. Angles are floats: test
//   |cos| (or |sin|) of the middle angle < ms::math::kGimbalLockEps, never anglesRad.y == 90°.
// FR : Renvoyez true quand le triplet anglesRad (en radians) est au blocage de cardan de la
//   convention : le premier et le troisième axe tournent autour de la même droite. Les angles
//   sont des flottants : testez |cos| (ou |sin|) de l'angle du milieu < ms::math::kGimbalLockEps,
//   jamais anglesRad.y == 90°.
//
// Check it / Vérifiez-le : ./run check gimbal_lock
// See it in the demo / Voyez-le dans la démo : ./run exercise gimbal_lock
#include "exercise.hpp"

namespace student {

bool atGimbalLock(const glm::vec3& anglesRad, ms::math::EulerConvention convention) {
    TODO();
    return false;
}

}  // namespace student

MS_EXERCISE(atGimbalLock)
