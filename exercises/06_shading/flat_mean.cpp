// Exercise / Exercice flat_mean — Slide / Diapositive "flat shading": « La couleur du triangle est la couleur moyenne
// des 3 sommets. »
//
//   C_triangle = (C1 + C2 + C3) / 3
//
// EN: Return the flat colour of a triangle whose vertices have colours c1, c2, c3.
// FR : Renvoyez la couleur plate d'un triangle dont les sommets ont les couleurs c1, c2, c3.
//
// Check it / Vérifiez-le : ./run check flat_mean
// See it in the demo / Voyez-le dans la démo : ./run exercise flat_mean
#include "exercise.hpp"

namespace student {

glm::vec3 flatMean(const glm::vec3& c1, const glm::vec3& c2, const glm::vec3& c3) {
    TODO();
    return glm::vec3(0.0f);
}

}  // namespace student

MS_EXERCISE(flatMean)
