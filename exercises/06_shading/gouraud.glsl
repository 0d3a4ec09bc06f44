// Exercise / Exercice gouraud (GLSL) — Slide / Diapositive "Gouraud shading": « Interpolation des couleurs de chaque
// sommet en chaque point du triangle. »
//   P = λ1·A + λ2·B + λ3·C,  λ1 + λ2 + λ3 = 1
//   C(P) = λ1·C1 + λ2·C2 + λ3·C3
//
// EN: Return the colour at the point of barycentric coordinates lambda = (λ1, λ2, λ3), given
//   the colours C1, C2, C3 of the vertices A, B, C. (This is what the rasterizer does between
//   the vertex and the fragment shader; here you write it yourself.)
// FR : Renvoyez la couleur au point de coordonnées barycentriques lambda = (λ1, λ2, λ3), les
//   sommets A, B, C ayant les couleurs C1, C2, C3. (C'est ce que fait le rasteriseur entre le
//   vertex et le fragment shader ; ici, vous l'écrivez vous-même.)
//
// Check it / Vérifiez-le : ./run check gouraud      See it in the demo / Voyez-le dans la démo : ./run exercise gouraud

vec3 gouraudColor(vec3 lambda, vec3 C1, vec3 C2, vec3 C3) {
    TODO();
    return vec3(0.0);
}
