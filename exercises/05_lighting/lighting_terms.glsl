// Exercise / Exercice lighting_terms (GLSL) — Slide / Diapositive "Calcul d'illumination (2/2)":
//   Éclairage ambiant                       C_af = C_a · I_a
//   Éclairage diffus (modèle lambertien)    C_df = C_d · I_d · (n • d)
//   Éclairage spéculaire (modèle de Phong)  C_sf = C_s · I_s · (v • r)^α     r = 2 · (n • d) n − d
//   Éclairage final                         C_f = C_af + C_df + C_sf
//   Conventions : vecteurs normalisés ‖n‖ = ‖d‖ = ‖v‖ = 1
//
// EN: Write the three terms, one function each (n, d, v unit; d towards the light, v towards
//   the viewer). The slide leaves two cases implicit, and the demo needs both: a light behind
//   the surface (n • d < 0) gives no diffuse light (use max(n • d, 0)) and no highlight
//   (specular = 0 when n • d <= 0); and (v • r) is clamped at 0 before the power.
// FR : Écrivez les trois termes, une fonction chacun (n, d, v unitaires ; d vers la lumière,
//   v vers l'observateur). La diapositive laisse deux cas implicites, et la démo a besoin des
//   deux : une lumière derrière la surface (n • d < 0) ne donne ni diffus (prenez max(n • d, 0))
//   ni reflet (spéculaire = 0 quand n • d <= 0) ; et (v • r) est borné à 0 avant la puissance.
//
// Check it / Vérifiez-le : ./run check lighting_terms
// See it in the demo / Voyez-le dans la démo : ./run exercise lighting_terms
// (the demo reloads this file when you save it).

vec3 ambientTerm(vec3 C_a, vec3 I_a) {
    TODO();
    return vec3(0.0);
}

vec3 diffuseTerm(vec3 C_d, vec3 I_d, vec3 n, vec3 d) {
    TODO();
    return vec3(0.0);
}

vec3 specularTerm(vec3 C_s, vec3 I_s, vec3 n, vec3 d, vec3 v, float alpha) {
    TODO();
    return vec3(0.0);
}
