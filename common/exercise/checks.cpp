#include "exercise/checks.hpp"

#include <cmath>
#include <cstdio>

#include "core/number.hpp"
#include "core/language.hpp"

namespace ms::exercise {

float Rng::nice(float lo, float hi, int decimals) {
    float scale = std::pow(10.0f, static_cast<float>(decimals));
    return std::round(uniform(lo, hi) * scale) / scale;
}

glm::vec3 Rng::unit() {
    for (;;) {
        glm::vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        float len = glm::length(v);
        if (len > 0.2f && len <= 1.0f) return v / len;
    }
}

// In the language's number format: 0.25 and (1, 2) in English, 0,25 and (1 ; 2) in French.
std::string fmt(float v) {
    if (std::isnan(v)) return "NaN";  // not printf's "-nan"
    if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
    return num::displayFormatted("%.5g", std::fabs(v) < 5e-7f ? 0.0 : double(v));
}
std::string fmt(const glm::vec3& v) {
    const std::string sep = i18n::listSeparator();
    return "(" + fmt(v.x) + sep + fmt(v.y) + sep + fmt(v.z) + ")";
}
std::string fmt(const glm::vec4& v) {
    const std::string sep = i18n::listSeparator();
    return "(" + fmt(v.x) + sep + fmt(v.y) + sep + fmt(v.z) + sep + fmt(v.w) + ")";
}
std::string fmt(const glm::quat& q) {
    const std::string sep = i18n::listSeparator();
    return "(w " + fmt(q.w) + sep + "x " + fmt(q.x) + sep + "y " + fmt(q.y) + sep + "z " + fmt(q.z) + ")";
}

std::string fmtRows(const glm::mat4& m) {
    std::string s;
    for (int r = 0; r < 4; ++r) {
        s += r ? "\n[" : "[";
        for (int c = 0; c < 4; ++c) s += (c ? " " : "") + fmt(m[c][r]);
        s += "]";
    }
    return s;
}
std::string fmtRows(const glm::mat3& m) {
    std::string s;
    for (int r = 0; r < 3; ++r) {
        s += r ? "\n[" : "[";
        for (int c = 0; c < 3; ++c) s += (c ? " " : "") + fmt(m[c][r]);
        s += "]";
    }
    return s;
}

Behaviour matrixActing(const glm::mat4& m, bool divide) {
    static const glm::vec4 kPoints[] = {{1, 2, 3, 1},     {-2, 0.5f, 4, 1}, {0.25f, -1, -2, 1},
                                        {3, -2, 1.5f, 1}, {0, 0, 1, 1},     {1, 1, 5, 1}};
    Behaviour b;
    b.text = fmtRows(m);
    for (const glm::vec4& p : kPoints) {
        glm::vec4 q = m * p;
        if (divide) {
            if (std::fabs(q.w) < 1e-6f) {
                b.values.insert(b.values.end(), {INFINITY, INFINITY, INFINITY});
                continue;
            }
            q /= q.w;
        }
        int n = divide ? 3 : 4;
        for (int i = 0; i < n; ++i) b.values.push_back(q[i]);
    }
    return b;
}

Behaviour rotationActing(const glm::mat3& r) {
    static const glm::vec3 kVectors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6f, -0.8f, 0.0f}, {1, 2, 3}};
    Behaviour b;
    b.text = fmtRows(r);
    for (const glm::vec3& v : kVectors) {
        glm::vec3 w = r * v;
        b.values.insert(b.values.end(), {w.x, w.y, w.z});
    }
    glm::mat3 e = glm::transpose(r) * r - glm::mat3(1.0f);
    float err = 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) err += e[c][k] * e[c][k];
    b.values.push_back(std::sqrt(err));
    b.values.push_back(glm::determinant(r) - 1.0f);
    return b;
}

Behaviour quatActing(const glm::quat& q) {
    // Q·(0, v)·Q* with Q normalised, written with GLM (the student's Q is the input here).
    Behaviour b;
    b.text = fmt(q);
    float n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    static const glm::vec3 kVectors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 3}};
    glm::quat u = n > 0 ? glm::quat(q.w / n, q.x / n, q.y / n, q.z / n) : glm::quat(NAN, NAN, NAN, NAN);
    for (const glm::vec3& v : kVectors) {
        glm::vec3 w = u * v;
        b.values.insert(b.values.end(), {w.x, w.y, w.z});
    }
    b.values.push_back(n - 1.0f);  // |q| = 1
    return b;
}

Behaviour values(std::vector<float> v, std::string text) {
    Behaviour b;
    b.values = std::move(v);
    b.text = std::move(text);
    return b;
}

Behaviour vecBehaviour(const glm::vec3& v) { return values({v.x, v.y, v.z}, fmt(v)); }

}  // namespace ms::exercise
