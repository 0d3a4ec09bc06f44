// A perfect solution (tests/cli/grade_test.cpp's perfect student): the course's reference.
#include "exercise.hpp"

namespace student {

glm::vec3 perspectiveCorrect(const glm::vec3& lambdaScreen, const glm::vec3& wClip) {
    return ms::math::perspectiveCorrect(lambdaScreen, wClip).lambda;
}

}  // namespace student

MS_EXERCISE(perspectiveCorrect)
