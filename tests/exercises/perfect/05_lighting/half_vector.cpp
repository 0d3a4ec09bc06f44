// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::vec3 halfDirOf(const glm::vec3& lightDir, const glm::vec3& viewDir, const glm::vec3& normal) {
    return ms::math::halfDirOf(lightDir, viewDir, normal);
}

}  // namespace student

MS_EXERCISE(halfDirOf)
