// Exercise / Exercice slerp — Slide / Diapositive "Les quaternions", avantage : « la préservation de la continuité ».
//
//   slerp(Q0, Q1, t) = [sin((1 − t)Ω)·Q0 + sin(tΩ)·Q1] / sin Ω,   cos Ω = Q0·Q1
//
// EN: Interpolate from q0 (t = 0) to q1 (t = 1) along the shortest path: when Q0·Q1 < 0, use −Q1
//   (the same rotation). When Ω is tiny, sin Ω ≈ 0: fall back to a normalised lerp.
// FR : Interpolez de q0 (t = 0) à q1 (t = 1) par le plus court chemin : si Q0·Q1 < 0, prenez −Q1
//   (la même rotation). Si Ω est minuscule, sin Ω ≈ 0 : revenez à un lerp normalisé.
//
// Check it / Vérifiez-le : ./run check slerp      See it in the demo / Voyez-le dans la démo : ./run exercise slerp
#include "exercise.hpp"

namespace student {

glm::quat slerp(const glm::quat& q0, const glm::quat& q1, float t) {
    TODO();
    return q0;
}

}  // namespace student

MS_EXERCISE(slerp)
