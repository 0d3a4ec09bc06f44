// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat4 compose(const std::vector<ms::math::Step>& steps) {
    return ms::math::compose(steps);
}

}  // namespace student

MS_EXERCISE(compose)
