// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"
#include "math/projections.hpp"

namespace student {

glm::mat4 seedOrthographic(float f) {
    return ms::math::seedOrthographic(f).matrix;
}

}  // namespace student

MS_EXERCISE(seedOrthographic)
