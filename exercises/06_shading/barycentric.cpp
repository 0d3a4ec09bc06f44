// Exercise / Exercice barycentric — Slide / Diapositive "Gouraud shading":
// « Interpolation des couleurs de chaque sommet en chaque point du triangle. »
//
//   P = λ1·A + λ2·B + λ3·C,  λ1 + λ2 + λ3 = 1
//   λ1 = area(P, B, C) / area(A, B, C),  λ2 = area(A, P, C) / area(A, B, C),
//   λ3 = area(A, B, P) / area(A, B, C)          (signed areas)
//
// EN: Return (λ1, λ2, λ3) of the pixel p in the screen triangle (a, b, c). Use signed areas,
//   area(X, Y, Z) = ((Y − X) × (Z − X)) / 2 (a 2D cross product): outside the triangle some λ
//   are negative. The triangle is never flat in the cases; it may be clockwise.
// FR : Renvoyez (λ1, λ2, λ3) du pixel p dans le triangle (a, b, c) de l'écran. Prenez des aires
//   signées, aire(X, Y, Z) = ((Y − X) × (Z − X)) / 2 (un produit vectoriel 2D) : hors du triangle,
//   certains λ sont négatifs. Le triangle n'est jamais plat dans les cas ; il peut tourner dans
//   le sens horaire.
//
// Check it / Vérifiez-le : ./run check barycentric
// See it in the demo / Voyez-le dans la démo : ./run exercise barycentric
#include "exercise.hpp"

namespace student {

glm::vec3 barycentric(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    TODO();
    return glm::vec3(1.0f / 3.0f);
}

}  // namespace student

MS_EXERCISE(barycentric)
