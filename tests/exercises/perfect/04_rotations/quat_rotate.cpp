// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::vec3 quatRotate(const glm::quat& q, const glm::vec3& v) {
    return ms::math::quatRotate(q, v);
}

}  // namespace student

MS_EXERCISE(quatRotate)
