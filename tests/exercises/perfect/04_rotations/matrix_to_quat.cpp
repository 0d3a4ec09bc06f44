// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::quat matrixToQuat(const glm::mat3& r) {
    return ms::math::matrixToQuat(r);
}

}  // namespace student

MS_EXERCISE(matrixToQuat)
