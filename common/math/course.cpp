#include "math/course.hpp"

#include "math/projections.hpp"

namespace ms::math {

glm::mat4 seedPerspectiveMatrix(float f) { return seedPerspective(f).matrix; }
glm::mat4 seedOrthographicMatrix(float f) { return seedOrthographic(f).matrix; }
glm::mat3 eulerZyxMatrix(const glm::vec3& anglesRad) {
    return eulerToMatrix(anglesRad, {EulerSequence::ZYX, EulerFrame::Intrinsic});
}
glm::quat slerpShortest(const glm::quat& q0, const glm::quat& q1, float t) { return slerp(q0, q1, t, true).q; }
bool homogeneousEqualWithin(const glm::vec4& a, const glm::vec4& b, float tol) { return homogeneousEqual(a, b, tol); }
bool vanishingPointOf(const glm::mat4& m, const glm::vec3& dir, glm::vec3& point) {
    const Projected p = vanishingPoint(m, dir);
    if (!p.divided) return false;
    point = p.posProjected;
    return true;
}
glm::quat nlerpShortest(const glm::quat& q0, const glm::quat& q1, float t) { return nlerp(q0, q1, t, true).q; }
glm::vec3 lightDirOf(const Light& light, const glm::vec3& position) { return lightDirAt(light, position); }
float spotFactorAt(const Light& light, const glm::vec3& lightDir) { return spotFactorOf(light, lightDir); }
glm::vec3 ambientOf(const glm::vec3& objectAmbient, const glm::vec3& lightAmbient, const glm::vec3&, const glm::vec3&) {
    return ambientTerm(objectAmbient, lightAmbient);
}
glm::vec3 barycentricLambda(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    return barycentric(p, a, b, c).lambda;
}
glm::vec3 perspectiveCorrectLambda(const glm::vec3& lambdaScreen, const glm::vec3& wClip) {
    return perspectiveCorrect(lambdaScreen, wClip).lambda;
}
glm::vec3 phongNormalOf(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2, const glm::vec3& n3) {
    return interpolateNormal(lambda, n1, n2, n3, n1).normal;
}

Projected vanishingPointInCourse(const glm::mat4& m, const glm::vec3& dir) {
    Projected r = vanishingPoint(m, dir);
    if (!course().vanishingPoint.plugged() || r.status == ProjectionCase::InvalidInput) return r;
    glm::vec3 p(0.0f);
    r.divided = course().vanishingPoint(m, dir, p);
    r.posProjected = r.divided ? p : glm::vec3(0.0f);
    r.status = r.divided ? ProjectionCase::Ok : ProjectionCase::ParallelToImage;
    return r;
}
glm::vec3 lightDirInCourse(const Light& light, const glm::vec3& position, LightFlag* flag) {
    const glm::vec3 d = lightDirAt(light, position, flag);
    return d == glm::vec3(0.0f) ? d : course().lightDirAt(light, position);  // undefined d stays the reference's 0
}
float spotFactorInCourse(const Light& light, const glm::vec3& lightDir, float* cosAngle) {
    const float reference = spotFactorOf(light, lightDir, cosAngle);
    return course().spotFactorOf.plugged() ? course().spotFactorOf(light, lightDir) : reference;
}
Barycentric barycentricInCourse(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    Barycentric r = barycentric(p, a, b, c);
    if (r.ok()) r.lambda = course().barycentric(p, a, b, c);
    return r;
}
Barycentric perspectiveCorrectInCourse(const glm::vec3& lambdaScreen, const glm::vec3& wClip) {
    Barycentric r = perspectiveCorrect(lambdaScreen, wClip);
    if (r.ok()) r.lambda = course().perspectiveCorrect(lambdaScreen, wClip);
    return r;
}
InterpolatedNormal interpolateNormalInCourse(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2,
                                             const glm::vec3& n3, const glm::vec3& fallback) {
    InterpolatedNormal r = interpolateNormal(lambda, n1, n2, n3, fallback);
    if (!r.degenerate) r.normal = course().phongNormal(lambda, n1, n2, n3);
    return r;
}

// M = S1·S2·...·Sn (slide "Composer des transformations"), each Si from the table's translation,
// rotations and homothety: a student's rotation_i shows in every composition the demo draws.
glm::mat4 composeInCourse(const std::vector<Step>& steps) {
    glm::mat4 m(1.0f);
    for (const Step& s : steps) m = product(m, stepMatrixInCourse(s));
    return m;
}

glm::mat4 stepMatrixInCourse(const Step& step) {
    const Course& c = course();
    const float angleRad = glm::radians(step.angleDeg);  // as stepMatrix: the degrees -> radians boundary
    switch (step.kind) {
        case StepKind::Translation: return c.translation(step.t);
        case StepKind::RotationI: return c.rotationI(angleRad);
        case StepKind::RotationJ: return c.rotationJ(angleRad);
        case StepKind::RotationK: return c.rotationK(angleRad);
        case StepKind::Scale: return c.homothety(step.h);
    }
    return glm::mat4(1.0f);
}

std::vector<glm::vec4> applyStepByStepInCourse(const std::vector<Step>& steps, const glm::vec4& p) {
    std::vector<glm::vec4> points{p};
    for (auto it = steps.rbegin(); it != steps.rend(); ++it)
        points.push_back(apply(stepMatrixInCourse(*it), points.back()));  // Sn acts first
    if (!steps.empty()) points.back() = apply(course().compose(steps), p);
    return points;
}

Course& course() {
    static Course table;  // the one table: the demo's call sites and the exercise session share it
    return table;
}

namespace {
unsigned long generation = 0;  // beside the one table it counts the changes of
}

unsigned long courseGeneration() { return generation; }

bool plugCourse(const std::string& symbol, const void* fn) {
    Course& c = course();
    ++generation;
#define MS_COURSE_PLUG(name, sig, ref, preset)                                                  \
    if (symbol == #name) {                                                                      \
        c.name.set(reinterpret_cast<CourseEntry<sig>::Fn>(const_cast<void*>(fn)));             \
        return true;                                                                            \
    }
    MS_COURSE_ENTRIES(MS_COURSE_PLUG)
#undef MS_COURSE_PLUG
    return false;
}

bool hasCourseEntry(const std::string& symbol) {
#define MS_COURSE_HAS(name, sig, ref, preset) \
    if (symbol == #name) return true;
    MS_COURSE_ENTRIES(MS_COURSE_HAS)
#undef MS_COURSE_HAS
    return findCourseShader(symbol) != nullptr;
}

std::string coursePreset(const std::string& symbol) {
#define MS_COURSE_PRESET(name, sig, ref, preset) \
    if (symbol == #name) return preset;
    MS_COURSE_ENTRIES(MS_COURSE_PRESET)
#undef MS_COURSE_PRESET
    if (const CourseShader* s = findCourseShader(symbol)) return s->preset;
    return "";
}

void unplugCourse() {
    Course& c = course();
    ++generation;
#define MS_COURSE_RESET(name, sig, ref, preset) c.name.reset();
    MS_COURSE_ENTRIES(MS_COURSE_RESET)
#undef MS_COURSE_RESET
}

// The GLSL side of the table: one line per shader exercise (its Exercise's symbol, the shared
// include the student's file replaces, the define that makes the shaders call it, the preset).
const std::vector<CourseShader>& courseShaders() {
    static const std::vector<CourseShader> list = {
        {"ambientTerm, diffuseTerm, specularTerm", "common/lighting_terms.glsl", "#define MS_EXERCISE_LIGHTING_TERMS 1",
         "default"},
        {"gouraudColor", "common/gouraud.glsl", "#define MS_EXERCISE_GOURAUD 1", "triangle"},
    };
    return list;
}

const CourseShader* findCourseShader(const std::string& symbol) {
    for (const CourseShader& s : courseShaders())
        if (symbol == s.symbol) return &s;
    return nullptr;
}

glm::mat3 eulerToMatrixInCourse(const glm::vec3& anglesRad, EulerConvention convention) {
    if (convention.sequence == EulerSequence::ZYX && convention.frame == EulerFrame::Intrinsic)
        return course().eulerZyxToMatrix(anglesRad);
    return eulerToMatrix(anglesRad, convention);
}

}  // namespace ms::math
