// Exercise / Exercice spot_cone — Slide / Diapositive "Modèle d'illumination (3/3)": « Type de source lumineuse :
// ponctuelle, directionnelle, spot, etc. ; Autres caractéristiques pour le spot. »
//
//   cos θ = (−d) • axis         (θ: between the spot's axis and the ray from the light to P)
//   spot = (cos θ)^exponent  if cos θ >= cos(cutoff),   0 outside the cone
//
// EN: Return the spot factor for the light direction d (unit, from the surface to the light).
//   light.direction is the spot's axis (where it shines; normalise it), light.spotCutoffDeg the
//   cone's half-angle in DEGREES, light.spotExponent the falloff. A point or directional light
//   gives 1.
// FR : Renvoyez le facteur du spot pour la direction de la lumière d (unitaire, de la surface
//   vers la lumière). light.direction est l'axe du spot (où il éclaire ; normalisez-le),
//   light.spotCutoffDeg le demi-angle du cône en DEGRÉS, light.spotExponent l'atténuation. Une
//   lumière ponctuelle ou directionnelle donne 1.
//
// Check it / Vérifiez-le : ./run check spot_cone
// See it in the demo / Voyez-le dans la démo : ./run exercise spot_cone
#include "exercise.hpp"

namespace student {

float spotFactorOf(const ms::math::Light& light, const glm::vec3& lightDir) {
    TODO();
    return 1.0f;
}

}  // namespace student

MS_EXERCISE(spotFactorOf)
