// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat4 rotationI(float alphaRad) {
    return ms::math::rotationI(alphaRad);
}

}  // namespace student

MS_EXERCISE(rotationI)
