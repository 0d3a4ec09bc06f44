// Course formulas for 'interpolation' (see ../../shared/seed and the issue). Written out by hand.
#pragma once

#include <glm/glm.hpp>

namespace ms::math {}  // namespace ms::math
