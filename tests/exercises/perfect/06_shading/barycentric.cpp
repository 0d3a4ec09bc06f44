// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::vec3 barycentric(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    return ms::math::barycentric(p, a, b, c).lambda;
}

}  // namespace student

MS_EXERCISE(barycentric)
