// Exercise / Exercice ambient_term — Slide / Diapositive "Calcul d'illumination (2/2)":
//
//   Éclairage ambiant    C_af = C_a · I_a
//   Éclairage diffus     C_df = C_d · I_d · (n • d)
//
//   (C_a: « couleur intrinsèque de l'objet »; I_a: « couleur intrinsèque de la lumière ». The lighting
//   demo goes beyond the slide's one source: with several lights it adds one C_af per light.)
//
// EN: Return the ambient term for the object's ambient colour C_a and the light's I_a (per
//   channel: glm::vec3 * glm::vec3). The normal n and the light direction d are given because the
//   other terms need them: does this one?
// FR : Renvoyez le terme ambiant pour la couleur ambiante de l'objet C_a et celle de la lumière
//   I_a (canal par canal : glm::vec3 * glm::vec3). La normale n et la direction de la lumière d
//   sont données parce que les autres termes en ont besoin : celui-ci en a-t-il besoin ?
//
// Check it / Vérifiez-le : ./run check ambient_term
// See it in the demo / Voyez-le dans la démo : ./run exercise ambient_term
#include "exercise.hpp"

namespace student {

glm::vec3 ambientOf(const glm::vec3& C_a, const glm::vec3& I_a, const glm::vec3& normal, const glm::vec3& lightDir) {
    TODO();
    return glm::vec3(0.0f);
}

}  // namespace student

MS_EXERCISE(ambientOf)
