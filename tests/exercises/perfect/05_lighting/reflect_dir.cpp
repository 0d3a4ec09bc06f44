// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"
#include "math/lighting.hpp"

namespace student {

glm::vec3 reflectDirOf(const glm::vec3& normal, const glm::vec3& lightDir) {
    return ms::math::reflectDirOf(normal, lightDir);
}

}  // namespace student

MS_EXERCISE(reflectDirOf)
