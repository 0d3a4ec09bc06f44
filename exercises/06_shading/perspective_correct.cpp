// Exercise / Exercice perspective_correct — Slides / Diapositives "L'interpolation de couleurs" and / et "La projection
// perspective": the rasterizer measures λ on the screen, after the division by w.
//
//   P = λ1·A + λ2·B + λ3·C   (in 3D)        λ_i' = (λ_i / w_i) / (λ1/w1 + λ2/w2 + λ3/w3)
//
// EN: Given λ measured on the screen (lambdaScreen) and each vertex's clip-space w (wClip, all
//   > 0), return the λ' of the 3D point seen at that pixel: what Gouraud and Phong must
//   interpolate with. On screen, C/w and 1/w are linear; C itself is not.
// FR : Étant donnés λ mesurés à l'écran (lambdaScreen) et le w de chaque sommet après projection
//   (wClip, tous > 0), renvoyez les λ' du point 3D vu en ce pixel : ceux avec lesquels Gouraud et
//   Phong doivent interpoler. À l'écran, C/w et 1/w sont linéaires ; C lui-même ne l'est pas.
//
// Check it / Vérifiez-le : ./run check perspective_correct
// See it in the demo / Voyez-le dans la démo : ./run exercise perspective_correct
#include "exercise.hpp"

namespace student {

glm::vec3 perspectiveCorrect(const glm::vec3& lambdaScreen, const glm::vec3& wClip) {
    TODO();
    return lambdaScreen;
}

}  // namespace student

MS_EXERCISE(perspectiveCorrect)
