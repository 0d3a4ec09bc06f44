// Exercise / Exercice compose — Slide / Diapositive "Appliquer une transformation": q = Tp. A composition is written as
// a product:
//
//   steps {S1, S2, ..., Sn} mean M = S1·S2·...·Sn, so Sn is the first to act on p.
//
// EN: Return M = S1·S2·...·Sn, the identity for an empty list. ms::math::stepMatrix(step) gives
//   each step's 4x4 matrix (it converts the step's degrees to radians).
// FR : Renvoyez M = S1·S2·...·Sn, l'identité pour une liste vide. ms::math::stepMatrix(step) donne
//   la matrice 4x4 de chaque étape (il convertit ses degrés en radians).
//
// Check it / Vérifiez-le : ./run check compose      See it in the demo / Voyez-le dans la démo : ./run exercise compose
#include "exercise.hpp"

namespace student {

glm::mat4 compose(const std::vector<ms::math::Step>& steps) {
    TODO();
    return glm::mat4(1.0f);
}

}  // namespace student

MS_EXERCISE(compose)
