// Exercise / Exercice gimbal_lock — Slide / Diapositive "Les angles d'Euler ou de Cardan", inconvénients : « Ambigüité
// de certaines configurations ; rupture de la continuité ».
//
//   Z-Y-X, X-Y-Z (Cardan): R = R_a1(θ1)·R_a2(θ2)·R_a3(θ3) loses a degree of freedom when cos θ2 = 0
//   Z-X-Z (Euler):                                                                when sin θ2 = 0
//
// EN: Return true when the triple (θ1, θ2, θ3) (radians) is at the gimbal lock of the
//   convention: the first and third axes turn about the same line. Angles are floats: test
//   |cos θ2| (or |sin θ2|) < ms::math::kGimbalLockEps, never θ2 == 90°.
// FR : Renvoyez true quand le triplet (θ1, θ2, θ3) (en radians) est au blocage de cardan de la
//   convention : le premier et le troisième axe tournent autour de la même droite. Les angles
//   sont des flottants : testez |cos θ2| (ou |sin θ2|) < ms::math::kGimbalLockEps, jamais θ2 == 90°.
//
// Check it / Vérifiez-le : ./run check gimbal_lock      See it in the demo / Voyez-le dans la démo : ./run exercise gimbal_lock
#include "exercise.hpp"

namespace student {

bool atGimbalLock(const glm::vec3& anglesRad, ms::math::EulerConvention convention) {
    TODO();
    return false;
}

}  // namespace student

MS_EXERCISE(atGimbalLock)
