// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

float spotFactorOf(const ms::math::Light& light, const glm::vec3& lightDir) {
    return ms::math::spotFactorOf(light, lightDir);
}

}  // namespace student

MS_EXERCISE(spotFactorOf)
