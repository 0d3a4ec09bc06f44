// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

ms::math::Cartesian toCartesian(const glm::vec4& a, float eps) {
    return ms::math::toCartesian(a, eps);
}

}  // namespace student

MS_EXERCISE(toCartesian)
