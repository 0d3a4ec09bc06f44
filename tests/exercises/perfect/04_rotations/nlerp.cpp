// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::quat nlerp(const glm::quat& q0, const glm::quat& q1, float t) {
    return ms::math::nlerp(q0, q1, t, true).q;
}

}  // namespace student

MS_EXERCISE(nlerp)
