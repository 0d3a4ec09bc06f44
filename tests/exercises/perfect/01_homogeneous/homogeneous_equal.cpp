// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

bool homogeneousEqual(const glm::vec4& a, const glm::vec4& b, float tol) {
    return ms::math::homogeneousEqual(a, b, tol);
}

}  // namespace student

MS_EXERCISE(homogeneousEqual)
