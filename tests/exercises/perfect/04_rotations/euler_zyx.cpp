// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat3 eulerZyxToMatrix(const glm::vec3& anglesRad) {
    return ms::math::eulerToMatrix(anglesRad, {ms::math::EulerSequence::ZYX, ms::math::EulerFrame::Intrinsic});
}

}  // namespace student

MS_EXERCISE(eulerZyxToMatrix)
