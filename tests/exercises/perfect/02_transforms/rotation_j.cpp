// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat4 rotationJ(float betaRad) {
    return ms::math::rotationJ(betaRad);
}

}  // namespace student

MS_EXERCISE(rotationJ)
