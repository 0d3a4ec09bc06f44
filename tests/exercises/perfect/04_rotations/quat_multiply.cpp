// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::quat quatMultiply(const glm::quat& a, const glm::quat& b) {
    return ms::math::quatMultiply(a, b);
}

}  // namespace student

MS_EXERCISE(quatMultiply)
