// Exercise / Exercice to_cartesian — Slide / Diapositive "Des coordonnées homogènes aux coordonnées 3D":
//
//   « Normaliser le résultat en divisant toutes les coordonnées par w (si non nul) puis ôter la coordonnée en w. »
//   (2, 4, 6, 2)_4 ≡ (1, 2, 3)_3
//
// EN: Turn the homogeneous point a = (x, y, z, w) into 3D. When |w| > eps: atInfinity = false and
//   point = (x/w, y/w, z/w). When |w| <= eps it is a direction: atInfinity = true and
//   direction = (x, y, z) made unit (left zero when x = y = z = 0).
// FR : Passez du point homogène a = (x, y, z, w) à la 3D. Si |w| > eps : atInfinity = false et
//   point = (x/w, y/w, z/w). Si |w| <= eps c'est une direction : atInfinity = true et
//   direction = (x, y, z) rendu unitaire (laissé nul si x = y = z = 0).
//
// Check it / Vérifiez-le : ./run check to_cartesian
// See it in the demo / Voyez-le dans la démo : ./run exercise to_cartesian
#include "exercise.hpp"

namespace student {

ms::math::Cartesian toCartesian(const glm::vec4& a, float eps) {
    ms::math::Cartesian c;
    TODO();
    return c;
}

}  // namespace student

MS_EXERCISE(toCartesian)
