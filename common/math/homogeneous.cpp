#include "math/homogeneous.hpp"

#include <cmath>

#include "math/rows.hpp"

namespace ms::math {

glm::vec4 toHomogeneous(const glm::vec3& p) { return {p.x, p.y, p.z, 1.0f}; }

Cartesian toCartesian(const glm::vec4& a, float eps) {
    Cartesian c;
    if (std::fabs(a.w) <= eps) {
        c.atInfinity = true;
        const float len = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
        if (len > 0.0f) c.direction = glm::vec3(a.x, a.y, a.z) / len;
        return c;
    }
    c.point = glm::vec3(a.x / a.w, a.y / a.w, a.z / a.w);
    return c;
}

glm::vec4 normalize(const glm::vec4& a) { return {a.x / a.w, a.y / a.w, a.z / a.w, 1.0f}; }

bool homogeneousEqual(const glm::vec4& a, const glm::vec4& b, float tol, float* k) {
    // Pick k from B's largest coordinate, then check every coordinate.
    int big = 0;
    for (int i = 1; i < 4; ++i)
        if (std::fabs(b[i]) > std::fabs(b[big])) big = i;
    if (std::fabs(b[big]) <= tol) return false;
    const float kk = a[big] / b[big];
    if (std::fabs(kk) <= tol) return false;
    float scaleRef = 1.0f;
    for (int i = 0; i < 4; ++i) scaleRef = std::fmax(scaleRef, std::fabs(a[i]));
    for (int i = 0; i < 4; ++i)
        if (std::fabs(a[i] - kk * b[i]) > tol * scaleRef) return false;
    if (k) *k = kk;
    return true;
}

glm::vec4 add(const glm::vec4& a, const glm::vec4& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}

glm::vec4 scale(float k, const glm::vec4& a) { return {k * a.x, k * a.y, k * a.z, k * a.w}; }

glm::vec4 apply(const glm::mat4& t, const glm::vec4& p) {
    glm::vec4 q(0.0f);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) q[row] += at(t, row, col) * p[col];
    return q;
}

}  // namespace ms::math
