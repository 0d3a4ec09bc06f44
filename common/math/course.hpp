// The course's functions that have a student exercise, reached through one table: every demo
// call site that computes with one of them (the scene, the panel, the probe, the labels,
// --report) calls course().NAME(...), so that `./run exercise NAME` puts the student's function
// in every place the demo uses it. Each entry holds the reference until something plugs another
// function in (the exercise session: the student's code, or a known mistake for a test).
//
// Adding an exercise: its stub, its check (exercises/), and one line in MS_COURSE_ENTRIES below
// with the student's signature (exercises/exercise.hpp) and the reference in that signature.
#pragma once

#include <exception>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "math/homogeneous.hpp"
#include "math/interpolation.hpp"
#include "math/lighting.hpp"
#include "math/projections.hpp"
#include "math/rotations.hpp"
#include "math/transforms.hpp"

namespace ms::math {

// An entry: the function in use, its reference, and a guard. A plugged function that throws
// (a TODO() left in a helper) gives the reference's value instead of ending the demo.
template <class Sig>
class CourseEntry;
template <class R, class... A>
class CourseEntry<R(A...)> {
public:
    using Fn = R (*)(A...);
    explicit CourseEntry(Fn reference) : reference_(reference), fn_(reference) {}
    R operator()(A... a) const {
        if (fn_ == reference_) return reference_(a...);
        try {
            return fn_(a...);
        } catch (const std::exception&) {
            return reference_(a...);
        }
    }
    Fn reference() const { return reference_; }
    bool plugged() const { return fn_ != reference_; }
    void set(Fn fn) { fn_ = fn ? fn : reference_; }
    void reset() { fn_ = reference_; }

private:
    Fn reference_, fn_;
};

// The references in the students' signatures (where the course's own function says more).
glm::mat4 seedPerspectiveMatrix(float f);   // seedPerspective(f).matrix
glm::mat4 seedOrthographicMatrix(float f);  // seedOrthographic(f).matrix
glm::mat3 eulerZyxMatrix(const glm::vec3& anglesRad);  // eulerToMatrix(angles, ZYX intrinsic)
glm::quat slerpShortest(const glm::quat& q0, const glm::quat& q1, float t);  // slerp(q0, q1, t, true).q
glm::mat4 composeInCourse(const std::vector<Step>& steps);  // compose, each step through the table
bool homogeneousEqualWithin(const glm::vec4& a, const glm::vec4& b, float tol);  // homogeneousEqual without k
bool vanishingPointOf(const glm::mat4& m, const glm::vec3& dir, glm::vec3& point);  // vanishingPoint: false when w = 0
glm::quat nlerpShortest(const glm::quat& q0, const glm::quat& q1, float t);  // nlerp(q0, q1, t, true).q
glm::vec3 lightDirOf(const Light& light, const glm::vec3& position);  // lightDirAt without the flag
float spotFactorAt(const Light& light, const glm::vec3& lightDir);  // spotFactorOf without cos θ
// ambientTerm(C_a, I_a): the exercise hands it n and d too, which the slide's C_af does not use.
glm::vec3 ambientOf(const glm::vec3& objectAmbient, const glm::vec3& lightAmbient, const glm::vec3& normal,
                    const glm::vec3& lightDir);
glm::vec3 barycentricLambda(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b,
                            const glm::vec2& c);  // barycentric(...).lambda
glm::vec3 perspectiveCorrectLambda(const glm::vec3& lambdaScreen,
                                   const glm::vec3& wClip);  // perspectiveCorrect(...).lambda
glm::vec3 phongNormalOf(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2,
                        const glm::vec3& n3);  // interpolateNormal(..., n1)

// One line per function: X(symbol = the exercise's function name, its signature, its reference,
// the preset of the exercise's demo where this function shapes the picture).
// The symbol is the stub's (MS_EXERCISE(symbol)), the name an Exercise gives as `symbol`.
#define MS_COURSE_ENTRIES(X)                                                                                          \
    X(toCartesian, Cartesian(const glm::vec4&, float), &math::toCartesian, "infinity")                                \
    X(homogeneousEqual, bool(const glm::vec4&, const glm::vec4&, float), &math::homogeneousEqualWithin,               \
      "translate-direction")                                                                                          \
    X(translation, glm::mat4(const glm::vec3&), &math::translation, "translation")                                    \
    X(rotationI, glm::mat4(float), &math::rotationI, "rotation-i")                                                    \
    X(rotationJ, glm::mat4(float), &math::rotationJ, "rotation-j")                                                    \
    X(rotationK, glm::mat4(float), &math::rotationK, "rotation-k")                                                    \
    X(homothety, glm::mat4(const glm::vec3&), &math::homothety, "homothety")                                          \
    X(compose, glm::mat4(const std::vector<Step>&), &math::composeInCourse, "trs-vs-srt")                             \
    X(seedPerspective, glm::mat4(float), &math::seedPerspectiveMatrix, "perspective")                                 \
    X(seedOrthographic, glm::mat4(float), &math::seedOrthographicMatrix, "orthographic")                              \
    X(eulerZyxToMatrix, glm::mat3(const glm::vec3&), &math::eulerZyxMatrix, "yaw-pitch-roll")                         \
    X(axisAngleToQuat, glm::quat(const AxisAngle&), &math::axisAngleToQuat, "axis-angle-half-turn")                   \
    X(quatToMatrix, glm::mat3(const glm::quat&), &math::quatToMatrix, "q-and-minus-q")                                \
    X(slerp, glm::quat(const glm::quat&, const glm::quat&, float), &math::slerpShortest, "slerp-vs-euler")            \
    X(reflectDirOf, glm::vec3(const glm::vec3&, const glm::vec3&), &math::reflectDirOf, "probe")                      \
    X(flatMean, glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&), &math::flatMean, "triangle-flat")    \
    X(inverseTranspose, glm::mat3(const glm::mat4&), &math::inverseTranspose, "normals")                              \
    X(vanishingPoint, bool(const glm::mat4&, const glm::vec3&, glm::vec3&), &math::vanishingPointOf,                  \
      "vanishing-point")                                                                                              \
    X(atGimbalLock, bool(const glm::vec3&, EulerConvention), &math::atGimbalLock, "gimbal-lock")                      \
    X(matrixToQuat, glm::quat(const glm::mat3&), &math::matrixToQuat, "matrix-one-rotation")                          \
    X(quatMultiply, glm::quat(const glm::quat&, const glm::quat&), &math::quatMultiply, "gimbal-quaternion")          \
    X(quatRotate, glm::vec3(const glm::quat&, const glm::vec3&), &math::quatRotate, "slerp-vs-euler")                 \
    X(nlerp, glm::quat(const glm::quat&, const glm::quat&, float), &math::nlerpShortest, "quaternion-chord")          \
    X(lightDirAt, glm::vec3(const Light&, const glm::vec3&), &math::lightDirOf, "probe")                              \
    X(halfDirOf, glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&), &math::halfDirOf, "half-vector")    \
    X(spotFactorOf, float(const Light&, const glm::vec3&), &math::spotFactorAt, "spot")                               \
    X(ambientOf, glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&, const glm::vec3&), &math::ambientOf, \
      "ambient-only")                                                                                                 \
    X(barycentric, glm::vec3(const glm::vec2&, const glm::vec2&, const glm::vec2&, const glm::vec2&),                 \
      &math::barycentricLambda, "triangle")                                                                           \
    X(perspectiveCorrect, glm::vec3(const glm::vec3&, const glm::vec3&), &math::perspectiveCorrectLambda, "triangle") \
    X(phongNormal, glm::vec3(const glm::vec3&, const glm::vec3&, const glm::vec3&, const glm::vec3&),                 \
      &math::phongNormalOf, "coarse-highlight")

struct Course {
#define MS_COURSE_MEMBER(name, sig, ref, preset) CourseEntry<sig> name{ref};
    MS_COURSE_ENTRIES(MS_COURSE_MEMBER)
#undef MS_COURSE_MEMBER
};

// The process's one table (a demo shows one exercise at a time).
Course& course();

// Puts `fn` (a function of the entry's signature, type-erased) in the entry `symbol`; false when
// the table has no such entry.
bool plugCourse(const std::string& symbol, const void* fn);
bool hasCourseEntry(const std::string& symbol);
// The preset of the entry's line ("" when none: the demo opens as usual).
std::string coursePreset(const std::string& symbol);
// Every entry back to its reference.
void unplugCourse();
// How many times plugCourse/unplugCourse changed the table: a demo's state derived with the
// previous functions is derived again when it moves (an exercise's view, a difference pass).
unsigned long courseGeneration();

// The shader functions with an exercise: the student's GLSL file replaces the shared include
// `include` (shaders/), and `define` is set in every program that includes it.
struct CourseShader {
    const char* symbol;   // the exercise's main function(s), as its Exercise names them
    const char* include;  // "common/lighting_terms.glsl"
    const char* define;   // "#define MS_EXERCISE_LIGHTING_TERMS 1"
    const char* preset;   // the demo's preset where it shapes the picture
};
const std::vector<CourseShader>& courseShaders();
const CourseShader* findCourseShader(const std::string& symbol);

// A step's matrix from the table's translation, rotations and homothety (as stepMatrix).
glm::mat4 stepMatrixInCourse(const Step& step);
// p after each step (Sn first), each through stepMatrixInCourse; the last point is q = M·p with
// M = course().compose(steps), so that a wrong composition shows in q.
std::vector<glm::vec4> applyStepByStepInCourse(const std::vector<Step>& steps, const glm::vec4& p);

// The course's functions that return more than the exercise asks (a status, a flag), with the
// exercise's part from the table: the status stays the reference's (the stubs say those cases
// do not occur), the value is the student's when one is plugged.
Projected vanishingPointInCourse(const glm::mat4& m, const glm::vec3& dir);
glm::vec3 lightDirInCourse(const Light& light, const glm::vec3& position, LightFlag* flag);
float spotFactorInCourse(const Light& light, const glm::vec3& lightDir, float* cosAngle);
Barycentric barycentricInCourse(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c);
Barycentric perspectiveCorrectInCourse(const glm::vec3& lambdaScreen, const glm::vec3& wClip);
InterpolatedNormal interpolateNormalInCourse(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2,
                                             const glm::vec3& n3, const glm::vec3& fallback);

// Euler angles to a matrix, the ZYX intrinsic case (the exercise's) through the table.
glm::mat3 eulerToMatrixInCourse(const glm::vec3& anglesRad, EulerConvention convention);

}  // namespace ms::math
