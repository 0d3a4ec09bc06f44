// Exercise / Exercice nlerp — Slide / Diapositive "Les quaternions", avantage : « la préservation de la continuité ».
//
//   nlerp(Q0, Q1, t) = ((1 − t)·Q0 + t·Q1) / ‖(1 − t)·Q0 + t·Q1‖
//
// EN: Interpolate from q0 (t = 0) to q1 (t = 1): the chord between them, normalised (a point
//   of the chord is no unit quaternion). Take the shortest path: when Q0·Q1 < 0, use −Q1.
// FR : Interpolez de q0 (t = 0) à q1 (t = 1) : la corde qui les joint, normalisée (un point de
//   la corde n'est pas un quaternion unitaire). Prenez le plus court chemin : si Q0·Q1 < 0,
//   prenez −Q1.
//
// Check it / Vérifiez-le : ./run check nlerp      See it in the demo / Voyez-le dans la démo : ./run exercise nlerp
#include "exercise.hpp"

namespace student {

glm::quat nlerp(const glm::quat& q0, const glm::quat& q1, float t) {
    TODO();
    return q0;
}

}  // namespace student

MS_EXERCISE(nlerp)
