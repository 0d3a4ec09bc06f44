#include "math/transforms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "math/homogeneous.hpp"
#include "math/rows.hpp"

namespace ms::math {

// Slide "Les translations".
glm::mat4 translation(const glm::vec3& t) {
    return mat4FromRows(1.0f, 0.0f, 0.0f, t.x,   //
                        0.0f, 1.0f, 0.0f, t.y,   //
                        0.0f, 0.0f, 1.0f, t.z,   //
                        0.0f, 0.0f, 0.0f, 1.0f);
}

// Slide "Les rotations": angle alpha about i.
glm::mat4 rotationI(float alphaRad) {
    const float c = std::cos(alphaRad), s = std::sin(alphaRad);
    return mat4FromRows(1.0f, 0.0f, 0.0f, 0.0f,  //
                        0.0f, c,    -s,   0.0f,  //
                        0.0f, s,    c,    0.0f,  //
                        0.0f, 0.0f, 0.0f, 1.0f);
}

// Slide "Les rotations": angle beta about j.
glm::mat4 rotationJ(float betaRad) {
    const float c = std::cos(betaRad), s = std::sin(betaRad);
    return mat4FromRows(c,    0.0f, s,    0.0f,  //
                        0.0f, 1.0f, 0.0f, 0.0f,  //
                        -s,   0.0f, c,    0.0f,  //
                        0.0f, 0.0f, 0.0f, 1.0f);
}

// Slide "Les rotations": angle gamma about k.
glm::mat4 rotationK(float gammaRad) {
    const float c = std::cos(gammaRad), s = std::sin(gammaRad);
    return mat4FromRows(c,    -s,   0.0f, 0.0f,  //
                        s,    c,    0.0f, 0.0f,  //
                        0.0f, 0.0f, 1.0f, 0.0f,  //
                        0.0f, 0.0f, 0.0f, 1.0f);
}

// Slide "Les homothéties".
glm::mat4 homothety(const glm::vec3& h) {
    return mat4FromRows(h.x,  0.0f, 0.0f, 0.0f,  //
                        0.0f, h.y,  0.0f, 0.0f,  //
                        0.0f, 0.0f, h.z,  0.0f,  //
                        0.0f, 0.0f, 0.0f, 1.0f);
}

// Slide "Les homothéties", remark: "si h_x = h_y = h_z, homothétie, sinon dilatation
// anisotropique". The tolerance is relative so that (1000, 1000.0001, 1000) still reads as equal.
ScaleClass classifyScale(const glm::vec3& h, float tol) {
    ScaleClass c;
    if (!std::isfinite(h.x) || !std::isfinite(h.y) || !std::isfinite(h.z)) return c;
    const float biggest = std::max({std::fabs(h.x), std::fabs(h.y), std::fabs(h.z), 1.0f});
    const float eps = tol * biggest;
    const bool equal = std::fabs(h.x - h.y) <= eps && std::fabs(h.y - h.z) <= eps &&
                       std::fabs(h.x - h.z) <= eps;
    c.kind = equal ? ScaleKind::Homothety : ScaleKind::AnisotropicDilation;
    c.identity = std::fabs(h.x - 1.0f) <= tol && std::fabs(h.y - 1.0f) <= tol &&
                 std::fabs(h.z - 1.0f) <= tol;
    c.flattens = std::fabs(h.x) <= tol || std::fabs(h.y) <= tol || std::fabs(h.z) <= tol;
    const int negatives = (h.x < 0.0f) + (h.y < 0.0f) + (h.z < 0.0f);
    c.mirror = !c.flattens && negatives % 2 == 1;
    c.determinant = h.x * h.y * h.z;
    return c;
}

Step translationStep(const glm::vec3& t) {
    Step s;
    s.kind = StepKind::Translation;
    s.t = t;
    return s;
}

Step rotationStep(Axis axis, float angleDeg) {
    Step s;
    s.kind = axis == Axis::I ? StepKind::RotationI
             : axis == Axis::J ? StepKind::RotationJ
                               : StepKind::RotationK;
    s.angleDeg = angleDeg;
    return s;
}

Step scaleStep(const glm::vec3& h) {
    Step s;
    s.kind = StepKind::Scale;
    s.h = h;
    return s;
}

glm::mat4 stepMatrix(const Step& step) {
    const float angleRad = glm::radians(step.angleDeg);  // the degrees -> radians boundary
    switch (step.kind) {
        case StepKind::Translation: return translation(step.t);
        case StepKind::RotationI: return rotationI(angleRad);
        case StepKind::RotationJ: return rotationJ(angleRad);
        case StepKind::RotationK: return rotationK(angleRad);
        case StepKind::Scale: return homothety(step.h);
    }
    return glm::mat4(1.0f);
}

std::string stepSymbol(const Step& step) {
    switch (step.kind) {
        case StepKind::Translation: return "T";
        case StepKind::RotationI: return "R_i(\u03b1)";
        case StepKind::RotationJ: return "R_j(\u03b2)";
        case StepKind::RotationK: return "R_k(\u03b3)";
        case StepKind::Scale: return "H";
    }
    return "?";
}

std::string productLabel(const std::vector<Step>& steps) {
    if (steps.empty()) return "I";
    std::string label;
    for (size_t i = 0; i < steps.size(); ++i) {
        if (i > 0) label += "\u00b7";  // middle dot, as the slides write products
        label += stepSymbol(steps[i]);
    }
    return label;
}

glm::mat4 product(const glm::mat4& a, const glm::mat4& b) {
    glm::mat4 m(0.0f);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
            float sum = 0.0f;
            for (int k = 0; k < 4; ++k) sum += at(a, row, k) * at(b, k, col);
            m[col][row] = sum;
        }
    return m;
}

glm::mat4 compose(const std::vector<Step>& steps) {
    glm::mat4 m(1.0f);
    for (const Step& s : steps) m = product(m, stepMatrix(s));  // M = S1·S2·...·Sn
    return m;
}

std::vector<glm::vec4> applyStepByStep(const std::vector<Step>& steps, const glm::vec4& p) {
    std::vector<glm::vec4> points{p};
    points.reserve(steps.size() + 1);
    for (auto it = steps.rbegin(); it != steps.rend(); ++it)  // Sn acts first
        points.push_back(apply(stepMatrix(*it), points.back()));
    return points;
}

std::vector<Step> reversed(const std::vector<Step>& steps) {
    return {steps.rbegin(), steps.rend()};
}

float maxAbsDifference(const glm::mat4& a, const glm::mat4& b) {
    float worst = 0.0f;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) {
            const float d = std::fabs(a[col][row] - b[col][row]);
            if (std::isnan(d)) return std::numeric_limits<float>::infinity();
            worst = std::max(worst, d);
        }
    return worst;
}

bool commutes(const glm::mat4& a, const glm::mat4& b, float tol) {
    return maxAbsDifference(product(a, b), product(b, a)) <= tol;
}

CellMask changedCells(const glm::mat4& a, const glm::mat4& b, float tol) {
    CellMask cells{};
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
            const float d = std::fabs(at(a, row, col) - at(b, row, col));
            cells[row][col] = !(d <= tol);  // NaN counts as changed
        }
    return cells;
}

glm::mat3 cofactor(const glm::mat3& n) {
    const glm::vec3 a = n[0], b = n[1], c = n[2];  // the columns of N
    return glm::mat3(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
}

glm::mat3 inverseTranspose(const glm::mat4& m) {
    const glm::mat3 n(m);
    const float det = glm::dot(n[0], glm::cross(n[1], n[2]));  // a • (b × c)
    return cofactor(n) * (1.0f / det);
}

bool isFinite(const glm::mat4& m) {
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            if (!std::isfinite(m[col][row])) return false;
    return true;
}

}  // namespace ms::math
