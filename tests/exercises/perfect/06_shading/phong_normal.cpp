// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::vec3 phongNormal(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3) {
    return ms::math::interpolateNormal(lambda, n1, n2, n3, n1).normal;
}

}  // namespace student

MS_EXERCISE(phongNormal)
