// The registry of the student exercises, in chapter order: one line per exercise.
// A teacher adds an exercise with its stub (exercises/NN_chapter/ID.cpp or .glsl, and its
// signature in exercises/exercise.hpp), its check (exercises/checks/), and one line here.
#include "exercise/exercise.hpp"

namespace ms::exercise {

const Exercise& toCartesianExercise();
const Exercise& homogeneousEqualExercise();
const Exercise& translationExercise();
const Exercise& rotationIExercise();
const Exercise& rotationJExercise();
const Exercise& rotationKExercise();
const Exercise& homothetyExercise();
const Exercise& composeExercise();
const Exercise& normalMatrixExercise();
const Exercise& perspectiveExercise();
const Exercise& orthographicExercise();
const Exercise& vanishingPointExercise();
const Exercise& eulerExercise();
const Exercise& axisAngleExercise();
const Exercise& quatToMatrixExercise();
const Exercise& slerpExercise();
const Exercise& gimbalLockExercise();
const Exercise& matrixToQuatExercise();
const Exercise& quatMultiplyExercise();
const Exercise& quatRotateExercise();
const Exercise& nlerpExercise();
const Exercise& reflectExercise();
const Exercise& lightDirExercise();
const Exercise& halfVectorExercise();
const Exercise& spotConeExercise();
const Exercise& ambientTermExercise();
const Exercise& lightingTermsExercise();
const Exercise& flatMeanExercise();
const Exercise& barycentricExercise();
const Exercise& perspectiveCorrectExercise();
const Exercise& phongNormalExercise();
const Exercise& gouraudExercise();

const std::vector<const Exercise*>& all() {
    static const std::vector<const Exercise*> list = {
        &toCartesianExercise(),        // 01_homogeneous
        &homogeneousEqualExercise(),
        &translationExercise(),        // 02_transforms
        &rotationIExercise(),
        &rotationJExercise(),
        &rotationKExercise(),
        &homothetyExercise(),
        &composeExercise(),
        &normalMatrixExercise(),
        &perspectiveExercise(),        // 03_projections
        &orthographicExercise(),
        &vanishingPointExercise(),
        &eulerExercise(),              // 04_rotations
        &axisAngleExercise(),
        &quatToMatrixExercise(),
        &slerpExercise(),
        &gimbalLockExercise(),
        &matrixToQuatExercise(),
        &quatMultiplyExercise(),
        &quatRotateExercise(),
        &nlerpExercise(),
        &reflectExercise(),            // 05_lighting
        &lightDirExercise(),
        &halfVectorExercise(),
        &spotConeExercise(),
        &ambientTermExercise(),
        &lightingTermsExercise(),
        &flatMeanExercise(),           // 06_shading
        &barycentricExercise(),
        &perspectiveCorrectExercise(),
        &phongNormalExercise(),
        &gouraudExercise(),
    };
    return list;
}

}  // namespace ms::exercise
