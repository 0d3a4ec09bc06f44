// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::quat axisAngleToQuat(const ms::math::AxisAngle& axisAngle) {
    return ms::math::axisAngleToQuat(axisAngle);
}

}  // namespace student

MS_EXERCISE(axisAngleToQuat)
