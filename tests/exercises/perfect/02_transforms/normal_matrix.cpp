// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat3 inverseTranspose(const glm::mat4& m) {
    return ms::math::inverseTranspose(m);
}

}  // namespace student

MS_EXERCISE(inverseTranspose)
