// Exercise / Exercice axis_angle_to_quat — Slides / Diapositives "Le format axe-angle" and / et "Les quaternions":
// Q = w + x.i + y.j + z.k
//
//   Q = cos(θ/2) + sin(θ/2)·(u_x.i + u_y.j + u_z.k)      (u unit)
//
// EN: Return the unit quaternion of the rotation by angleRad about the unit axis u. glm::quat(w, x, y, z)
//   takes w first. Q and −Q are the same rotation: either is accepted.
// FR : Renvoyez le quaternion unitaire de la rotation d'angle angleRad autour de l'axe unitaire u.
//   glm::quat(w, x, y, z) prend w en premier. Q et −Q sont la même rotation : les deux sont acceptés.
//
// Check it / Vérifiez-le : ./run check axis_angle_to_quat
// See it in the demo / Voyez-le dans la démo : ./run exercise axis_angle_to_quat
#include "exercise.hpp"

namespace student {

glm::quat axisAngleToQuat(const ms::math::AxisAngle& axisAngle) {
    TODO();
    return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

}  // namespace student

MS_EXERCISE(axisAngleToQuat)
