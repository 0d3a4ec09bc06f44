// Exercise / Exercice vanishing_point — Slide / Diapositive "La projection perspective": « deux lignes parallèles se
// rejoignent à l'horizon ».
//
//       [ 1 0 0   0 ]
//   M = [ 0 1 0   0 ]      A direction d is the point at infinity (d, 0) (slide "Des
//       [ 0 0 1   0 ]      coordonnées homogènes aux coordonnées 3D": divide by w « si non nul »)
//       [ 0 0 1/f 0 ]
//
// EN: Every line p + s·d has the same vanishing point: the image of (d_x, d_y, d_z, 0) by M,
//   divided by its w. Write it into `point` and return true; when that w is 0 (d parallel to the
//   image plane, or any d under an orthographic matrix) there is none: return false.
// FR : Toutes les droites p + s·d ont le même point de fuite : l'image de (d_x, d_y, d_z, 0) par
//   M, divisée par son w. Écrivez-la dans `point` et renvoyez true ; quand ce w est nul (d
//   parallèle au plan image, ou toute direction sous une matrice orthographique), il n'y en a
//   pas : renvoyez false.
//
// Check it / Vérifiez-le : ./run check vanishing_point
// See it in the demo / Voyez-le dans la démo : ./run exercise vanishing_point
#include "exercise.hpp"

namespace student {

bool vanishingPoint(const glm::mat4& m, const glm::vec3& dir, glm::vec3& point) {
    TODO();
    return false;
}

}  // namespace student

MS_EXERCISE(vanishingPoint)
