// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"
#include "math/interpolation.hpp"

namespace student {

glm::vec3 flatMean(const glm::vec3& c1, const glm::vec3& c2, const glm::vec3& c3) {
    return ms::math::flatMean(c1, c2, c3);
}

}  // namespace student

MS_EXERCISE(flatMean)
