// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

bool vanishingPoint(const glm::mat4& m, const glm::vec3& dir, glm::vec3& point) {
    const ms::math::Projected p = ms::math::vanishingPoint(m, dir);
    if (!p.divided) return false;
    point = p.posProjected;
    return true;
}

}  // namespace student

MS_EXERCISE(vanishingPoint)
