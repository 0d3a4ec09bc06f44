// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::vec3 lightDirAt(const ms::math::Light& light, const glm::vec3& position) {
    return ms::math::lightDirAt(light, position);
}

}  // namespace student

MS_EXERCISE(lightDirAt)
