// How the lighting chapters show a light source in the scene ("ponctuelle, directionnelle,
// spot"): a point light as a point, a directional light as an arrow travelling in its
// direction towards the origin, a spot as its apex and its cone (rim one unit along the axis,
// at the cutoff angle, drawn up to 80°).
#pragma once

#include <glm/glm.hpp>

#include "gl/gizmos.hpp"
#include "math/lighting.hpp"

namespace ms::gl {

void drawLight(Gizmos& gizmos, const math::Light& light, const glm::vec3& color);

}  // namespace ms::gl
