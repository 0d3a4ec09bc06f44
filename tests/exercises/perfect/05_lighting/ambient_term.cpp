// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::vec3 ambientOf(const glm::vec3& C_a, const glm::vec3& I_a, const glm::vec3&, const glm::vec3&) {
    return ms::math::ambientTerm(C_a, I_a);
}

}  // namespace student

MS_EXERCISE(ambientOf)
