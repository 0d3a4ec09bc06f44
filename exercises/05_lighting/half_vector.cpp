// Exercise / Exercice half_vector — Slide / Diapositive "Calcul d'illumination (2/2)", éclairage spéculaire (modèle de
// Phong): C_sf = C_s · I_s · (v • r)^α. Blinn's variant (fixed-function OpenGL) replaces v • r by
// n • h:
//
//   h = (d + v) / ‖d + v‖          Conventions : ‖n‖ = ‖d‖ = ‖v‖ = 1
//
// EN: Return Blinn's half vector h between the light direction d and the view direction v (both
//   unit, both from the surface). When d + v = 0 (the light exactly opposite the viewer) h is
//   undefined: return the normal n.
// FR : Renvoyez le vecteur médian h de Blinn entre la direction de la lumière d et celle de
//   l'observateur v (unitaires, partant de la surface). Quand d + v = 0 (la lumière pile en face
//   de l'observateur), h n'est pas défini : renvoyez la normale n.
//
// Check it / Vérifiez-le : ./run check half_vector
// See it in the demo / Voyez-le dans la démo : ./run exercise half_vector
#include "exercise.hpp"

namespace student {

glm::vec3 halfDirOf(const glm::vec3& lightDir, const glm::vec3& viewDir, const glm::vec3& normal) {
    TODO();
    return normal;
}

}  // namespace student

MS_EXERCISE(halfDirOf)
