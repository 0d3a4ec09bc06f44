// Chapter 3.3 — colour interpolation, written out (see interpolation.hpp).
#include "math/interpolation.hpp"

#include "math/course.hpp"

#include <cmath>

namespace ms::math {

float signedArea2(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    // 2D cross product (b - a) x (c - a).
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

Barycentric barycentric(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    const float areaAbc = signedArea2(a, b, c);
    const glm::vec2 ab = b - a, ac = c - a;
    const float scale = glm::length(ab) * glm::length(ac);
    if (!(std::fabs(areaAbc) > kDegenerateEps * scale)) return {glm::vec3(kThird), BaryStatus::DegenerateTriangle};
    // Each λ is the area of the sub-triangle opposite its vertex, over the whole area.
    const float lambda1 = signedArea2(p, b, c) / areaAbc;
    const float lambda2 = signedArea2(a, p, c) / areaAbc;
    const float lambda3 = signedArea2(a, b, p) / areaAbc;
    return {glm::vec3(lambda1, lambda2, lambda3), BaryStatus::Ok};
}

Barycentric barycentric(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    // The same ratios of signed areas, measured along the plane's normal
    // n = (b - a) x (c - a): area(X,Y,Z) ∝ ((Y - X) x (Z - X)) · n. Projecting p onto
    // the plane changes none of these (the offset along n is parallel to n).
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float areaAbc = glm::dot(n, n);
    const float scale = glm::length(b - a) * glm::length(c - a);
    if (!(std::sqrt(areaAbc) > kDegenerateEps * scale)) return {glm::vec3(kThird), BaryStatus::DegenerateTriangle};
    const float lambda1 = glm::dot(glm::cross(b - p, c - p), n) / areaAbc;
    const float lambda2 = glm::dot(glm::cross(c - p, a - p), n) / areaAbc;
    const float lambda3 = glm::dot(glm::cross(a - p, b - p), n) / areaAbc;
    return {glm::vec3(lambda1, lambda2, lambda3), BaryStatus::Ok};
}

bool inside(const Barycentric& bary, float tol) {
    return bary.ok() && bary.lambda.x >= -tol && bary.lambda.y >= -tol && bary.lambda.z >= -tol;
}

float interpolate(const glm::vec3& lambda, float v1, float v2, float v3) {
    return lambda.x * v1 + lambda.y * v2 + lambda.z * v3;
}

glm::vec2 interpolate(const glm::vec3& lambda, const glm::vec2& v1, const glm::vec2& v2, const glm::vec2& v3) {
    return lambda.x * v1 + lambda.y * v2 + lambda.z * v3;
}

glm::vec3 interpolate(const glm::vec3& lambda, const glm::vec3& v1, const glm::vec3& v2, const glm::vec3& v3) {
    return lambda.x * v1 + lambda.y * v2 + lambda.z * v3;
}

Barycentric perspectiveCorrect(const glm::vec3& lambdaScreen, const glm::vec3& wClip) {
    // Attributes divided by w are linear on screen; so is 1/w. Interpolate both and divide.
    if (!(wClip.x > kMinClipW && wClip.y > kMinClipW && wClip.z > kMinClipW))
        return {lambdaScreen, BaryStatus::VertexBehindEye};
    const glm::vec3 overW = lambdaScreen / wClip;  // (λ1/w1, λ2/w2, λ3/w3)
    const float oneOverW = overW.x + overW.y + overW.z;
    if (!(std::fabs(oneOverW) > kMinClipW)) return {lambdaScreen, BaryStatus::VertexBehindEye};
    return {overW / oneOverW, BaryStatus::Ok};
}

glm::vec3 flatMean(const glm::vec3& c1, const glm::vec3& c2, const glm::vec3& c3) {
    // Slide "flat shading": "La couleur du triangle est la couleur moyenne des 3 sommets."
    return (c1 + c2 + c3) / 3.0f;
}

glm::vec3 provokingVertex(const glm::vec3& /*c1*/, const glm::vec3& /*c2*/, const glm::vec3& c3) {
    // OpenGL 4.6 §13.6 (flatshading): with GL_LAST_VERTEX_CONVENTION, vertex i+2 of triangle i.
    return c3;
}

FaceNormal faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    const float scale = glm::length(b - a) * glm::length(c - a);
    if (!(len > kDegenerateEps * scale)) return {glm::vec3(0.0f, 0.0f, 1.0f), true};
    return {n / len, false};
}

InterpolatedNormal interpolateNormal(const glm::vec3& lambda, const glm::vec3& n1, const glm::vec3& n2,
                                     const glm::vec3& n3, const glm::vec3& fallback) {
    // The sum of unit vectors is shorter than 1 inside the triangle: renormalise, as the
    // course's convention ||n|| = 1 requires ("Vecteurs normalisés").
    const glm::vec3 n = interpolate(lambda, n1, n2, n3);
    const float len = glm::length(n);
    if (!(len > kMinClipW)) return {fallback, true};
    return {n / len, false};
}

glm::vec3 shadePoint(ShadingMode mode, const Triangle& tri, const glm::vec3& lambda, const VertexShade& shade) {
    const ShadedVertex& v1 = tri[0];
    const ShadedVertex& v2 = tri[1];
    const ShadedVertex& v3 = tri[2];
    const FaceNormal face = faceNormal(v1.position, v2.position, v3.position);
    const glm::vec3 position = interpolate(lambda, v1.position, v2.position, v3.position);
    const glm::vec3 color = interpolate(lambda, v1.color, v2.color, v3.color);
    switch (mode) {
        case ShadingMode::FlatMean:
            return course().flatMean(shade(v1.position, v1.normal, v1.color), shade(v2.position, v2.normal, v2.color),
                            shade(v3.position, v3.normal, v3.color));
        case ShadingMode::Gouraud:
            return interpolate(lambda, shade(v1.position, v1.normal, v1.color),
                               shade(v2.position, v2.normal, v2.color), shade(v3.position, v3.normal, v3.color));
        case ShadingMode::Phong: {
            const InterpolatedNormal n =
                interpolateNormalInCourse(lambda, v1.normal, v2.normal, v3.normal, face.normal);
            return shade(position, n.normal, color);
        }
        case ShadingMode::FlatProvoking:
            return provokingVertex(shade(v1.position, v1.normal, v1.color), shade(v2.position, v2.normal, v2.color),
                                   shade(v3.position, v3.normal, v3.color));
        case ShadingMode::FlatFaceNormal:
            return shade(position, face.normal, color);
    }
    return glm::vec3(0.0f);
}

}  // namespace ms::math
