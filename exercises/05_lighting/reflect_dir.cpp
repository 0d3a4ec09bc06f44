// Exercise / Exercice reflect_dir — Slide / Diapositive "Calcul d'illumination (2/2)", éclairage spéculaire (modèle de
// Phong):
//
//   r = 2 · (n • d) n − d
//
// EN: Return r, the mirror of the light direction d about the normal n (both unit; d points
//   from the surface towards the light).
// FR : Renvoyez r, le symétrique de la direction de la lumière d par rapport à la normale n (unitaires ;
//   d va de la surface vers la lumière).
//
// Check it / Vérifiez-le : ./run check reflect_dir
// See it in the demo / Voyez-le dans la démo : ./run exercise reflect_dir
#include "exercise.hpp"

namespace student {

glm::vec3 reflectDirOf(const glm::vec3& normal, const glm::vec3& lightDir) {
    TODO();
    return glm::vec3(0.0f);
}

}  // namespace student

MS_EXERCISE(reflectDirOf)
