// Exercise / Exercice phong_normal — Slide / Diapositive "Phong shading":
// « Interpolation des couleurs et des normales »,
// and "Calcul d'illumination (1/2)", conventions : « Vecteurs normalisés : ‖n‖ = 1 ».
//
//   n(P) = (λ1·n1 + λ2·n2 + λ3·n3) / ‖λ1·n1 + λ2·n2 + λ3·n3‖
//
// EN: Return the normal Phong shading lights the point of barycentric coordinates lambda with,
//   given the unit normals n1, n2, n3 of the vertices A, B, C. (The sum never vanishes in the
//   cases.)
// FR : Renvoyez la normale avec laquelle le rendu de Phong éclaire le point de coordonnées
//   barycentriques lambda, les sommets A, B, C ayant les normales unitaires n1, n2, n3. (La somme
//   ne s'annule jamais dans les cas.)
//
// Check it / Vérifiez-le : ./run check phong_normal
// See it in the demo / Voyez-le dans la démo : ./run exercise phong_normal
#include "exercise.hpp"

namespace student {

glm::vec3 phongNormal(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3) {
    TODO();
    return n1;
}

}  // namespace student

MS_EXERCISE(phongNormal)
