// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::mat4 translation(const glm::vec3& t) {
    return ms::math::translation(t);
}

}  // namespace student

MS_EXERCISE(translation)
