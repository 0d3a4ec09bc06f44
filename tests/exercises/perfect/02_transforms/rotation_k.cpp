// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat4 rotationK(float gammaRad) {
    return ms::math::rotationK(gammaRad);
}

}  // namespace student

MS_EXERCISE(rotationK)
