// Exercise / Exercice light_dir — Slide / Diapositive "Modèle d'illumination (3/3)": « Type de source lumineuse :
// ponctuelle, directionnelle, spot, etc. ; Position de la source de lumière ; Direction de la
// lumière (suivant type) », and "Calcul d'illumination (1/2)": d « direction de la source de
// lumière », ‖d‖ = 1.
//
//   point, spot:   d = (position − P) / ‖position − P‖
//   directional:   d = −direction / ‖direction‖        (direction: the slide's « direction de la
//                                                      lumière », where it travels; d goes back to the source)
//
// EN: Return d at the surface point P (position): the unit vector from P towards the light.
//   light.type is ms::math::LightType::Point, Directional or Spot; light.position,
//   light.direction. (The light is never at P in the cases.)
// FR : Renvoyez d au point P (position) de la surface : le vecteur unitaire de P vers la lumière.
//   light.type vaut ms::math::LightType::Point, Directional ou Spot ; light.position,
//   light.direction. (La lumière n'est jamais en P dans les cas.)
//
// Check it / Vérifiez-le : ./run check light_dir
// See it in the demo / Voyez-le dans la démo : ./run exercise light_dir
#include "exercise.hpp"

namespace student {

glm::vec3 lightDirAt(const ms::math::Light& light, const glm::vec3& position) {
    TODO();
    return glm::vec3(0.0f);
}

}  // namespace student

MS_EXERCISE(lightDirAt)
