#include "math/course.hpp"

#include "math/projections.hpp"

namespace ms::math {

glm::mat4 seedPerspectiveMatrix(float f) { return seedPerspective(f).matrix; }
glm::mat4 seedOrthographicMatrix(float f) { return seedOrthographic(f).matrix; }
glm::mat3 eulerZyxMatrix(const glm::vec3& anglesRad) { return eulerToMatrix(anglesRad, {EulerSequence::ZYX, EulerFrame::Intrinsic}); }
glm::quat slerpShortest(const glm::quat& q0, const glm::quat& q1, float t) { return slerp(q0, q1, t, true).q; }
bool homogeneousEqualWithin(const glm::vec4& a, const glm::vec4& b, float tol) { return homogeneousEqual(a, b, tol); }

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
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) points.push_back(apply(stepMatrixInCourse(*it), points.back()));  // Sn acts first
    if (!steps.empty()) points.back() = apply(course().compose(steps), p);
    return points;
}

Course& course() {
    static Course table;  // the one table: the demo's call sites and the exercise session share it
    return table;
}

bool plugCourse(const std::string& symbol, const void* fn) {
    Course& c = course();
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
#define MS_COURSE_RESET(name, sig, ref, preset) c.name.reset();
    MS_COURSE_ENTRIES(MS_COURSE_RESET)
#undef MS_COURSE_RESET
}

// The GLSL side of the table: one line per shader exercise (its Exercise's symbol, the shared
// include the student's file replaces, the define that makes the shaders call it, the preset).
const std::vector<CourseShader>& courseShaders() {
    static const std::vector<CourseShader> list = {
        {"ambientTerm, diffuseTerm, specularTerm", "common/lighting_terms.glsl", "#define MS_EXERCISE_LIGHTING_TERMS 1", "default"},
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
    if (convention.sequence == EulerSequence::ZYX && convention.frame == EulerFrame::Intrinsic) return course().eulerZyxToMatrix(anglesRad);
    return eulerToMatrix(anglesRad, convention);
}

}  // namespace ms::math
