// What every exercise file includes: the "à faire / to do" marker and the functions you write.
//
// Each exercise is one function with the same signature as the course's reference in
// common/math (or shaders/common for GLSL), so that the checker, the demo and the reference
// can put yours, theirs or a known mistake in the same slot. Do not change the signatures:
// the checker names the exercise whose signature no longer matches.
//
// Chaque exercice est une fonction de même signature que la référence du cours (common/math,
// shaders/common) : le vérificateur et la démo peuvent mettre la vôtre, la référence ou une
// erreur connue à la même place. Ne changez pas les signatures.
#pragma once

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "exercise/todo.hpp"
#include "math/homogeneous.hpp"
#include "math/interpolation.hpp"
#include "math/lighting.hpp"
#include "math/rotations.hpp"
#include "math/rows.hpp"
#include "math/transforms.hpp"


// Delete this line when you start writing the function. / Supprimez cette ligne pour commencer.
#define TODO() throw ::ms::exercise::NotStarted()

// The exercises' signatures (the references' names, in namespace student).
namespace student {
using ms::math::mat4FromRows;
using ms::math::mat3FromRows;
// 01_homogeneous
ms::math::Cartesian toCartesian(const glm::vec4& a, float eps);
bool homogeneousEqual(const glm::vec4& a, const glm::vec4& b, float tol);
// 02_transforms
glm::mat4 translation(const glm::vec3& t);
glm::mat4 rotationI(float alphaRad);
glm::mat4 rotationJ(float betaRad);
glm::mat4 rotationK(float gammaRad);
glm::mat4 homothety(const glm::vec3& h);
glm::mat4 compose(const std::vector<ms::math::Step>& steps);
glm::mat3 inverseTranspose(const glm::mat4& m);
// 03_projections
glm::mat4 seedPerspective(float f);
glm::mat4 seedOrthographic(float f);
bool vanishingPoint(const glm::mat4& m, const glm::vec3& dir, glm::vec3& point);
// 04_rotations
glm::mat3 eulerZyxToMatrix(const glm::vec3& anglesRad);
glm::quat axisAngleToQuat(const ms::math::AxisAngle& axisAngle);
glm::mat3 quatToMatrix(const glm::quat& q);
glm::quat slerp(const glm::quat& q0, const glm::quat& q1, float t);
bool atGimbalLock(const glm::vec3& anglesRad, ms::math::EulerConvention convention);
glm::quat matrixToQuat(const glm::mat3& r);
glm::quat quatMultiply(const glm::quat& a, const glm::quat& b);
glm::vec3 quatRotate(const glm::quat& q, const glm::vec3& v);
glm::quat nlerp(const glm::quat& q0, const glm::quat& q1, float t);
// 05_lighting
glm::vec3 reflectDirOf(const glm::vec3& normal, const glm::vec3& lightDir);
glm::vec3 lightDirAt(const ms::math::Light& light, const glm::vec3& position);
glm::vec3 halfDirOf(const glm::vec3& lightDir, const glm::vec3& viewDir, const glm::vec3& normal);
float spotFactorOf(const ms::math::Light& light, const glm::vec3& lightDir);
glm::vec3 ambientOf(const glm::vec3& C_a, const glm::vec3& I_a, const glm::vec3& normal, const glm::vec3& lightDir);
// 06_shading
glm::vec3 flatMean(const glm::vec3& c1, const glm::vec3& c2, const glm::vec3& c3);
glm::vec3 barycentric(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c);
glm::vec3 perspectiveCorrect(const glm::vec3& lambdaScreen, const glm::vec3& wClip);
glm::vec3 phongNormal(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3);
}  // namespace student

// The last line of each exercise file: how the checker and the demo find your function.
#define MS_EXERCISE(name) \
    extern "C" void* ms_exercise_##name() { return reinterpret_cast<void*>(&student::name); }
