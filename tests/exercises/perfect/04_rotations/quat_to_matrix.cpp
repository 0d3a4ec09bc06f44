// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat3 quatToMatrix(const glm::quat& q) {
    return ms::math::quatToMatrix(q);
}

}  // namespace student

MS_EXERCISE(quatToMatrix)
