// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

bool atGimbalLock(const glm::vec3& anglesRad, ms::math::EulerConvention convention) {
    return ms::math::atGimbalLock(anglesRad, convention);
}

}  // namespace student

MS_EXERCISE(atGimbalLock)
