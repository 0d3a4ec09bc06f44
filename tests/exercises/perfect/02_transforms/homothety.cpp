// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat4 homothety(const glm::vec3& h) {
    return ms::math::homothety(h);
}

}  // namespace student

MS_EXERCISE(homothety)
