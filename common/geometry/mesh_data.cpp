#include "geometry/mesh_data.hpp"

#include <algorithm>
#include <cmath>

namespace ms::geometry {

namespace {
constexpr float kPi = 3.14159265358979323846f;
}

void MeshData::append(const MeshData& other) {
    const auto base = std::uint32_t(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (auto i : other.indices) indices.push_back(base + i);
}

MeshData makeSphere(int segments, int rings) {
    segments = std::max(segments, 3);
    rings = std::max(rings, 2);
    MeshData m;
    for (int r = 0; r <= rings; ++r) {
        const float theta = kPi * float(r) / float(rings);  // from +y down
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * kPi * float(s) / float(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            m.vertices.push_back({n, n, glm::vec3(1.0f), {float(s) / segments, float(r) / rings}});
        }
    }
    const int row = segments + 1;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = r * row + s, b = a + row;
            if (r != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
            if (r != rings - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
        }
    return m;
}

namespace {
MeshData cube(const glm::vec3* faceColors) {
    MeshData m;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        const glm::vec3 n = normals[f];
        const glm::vec3 u = std::fabs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(n, u);
        const auto base = std::uint32_t(m.vertices.size());
        const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners)
            m.vertices.push_back({0.5f * (n + c.x * u + c.y * v), n, faceColors[f], (c + 1.0f) * 0.5f});
        // Wind counter-clockwise seen from outside.
        if (glm::dot(glm::cross(u, v), n) > 0)
            m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        else
            m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
    return m;
}
}  // namespace

MeshData makeCube() {
    const glm::vec3 colors[6] = {{0.9f, 0.25f, 0.2f}, {0.5f, 0.12f, 0.1f}, {0.3f, 0.8f, 0.3f},
                                 {0.15f, 0.4f, 0.15f}, {0.25f, 0.45f, 0.95f}, {0.12f, 0.22f, 0.5f}};
    return cube(colors);
}

MeshData makeCube(const glm::vec3& color) {
    const glm::vec3 colors[6] = {color, color, color, color, color, color};
    return cube(colors);
}

MeshData makeTorus(float majorRadius, float minorRadius, int segments, int sides) {
    segments = std::max(segments, 3);
    sides = std::max(sides, 3);
    MeshData m;
    for (int i = 0; i <= segments; ++i) {
        const float u = 2.0f * kPi * float(i) / float(segments);
        const glm::vec3 centre(majorRadius * std::cos(u), 0.0f, -majorRadius * std::sin(u));
        const glm::vec3 out(std::cos(u), 0.0f, -std::sin(u));
        for (int j = 0; j <= sides; ++j) {
            const float v = 2.0f * kPi * float(j) / float(sides);
            const glm::vec3 n = std::cos(v) * out + std::sin(v) * glm::vec3(0, 1, 0);
            m.vertices.push_back(
                {centre + minorRadius * n, n, glm::vec3(1.0f), {float(i) / segments, float(j) / sides}});
        }
    }
    const int row = sides + 1;
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < sides; ++j) {
            const std::uint32_t a = i * row + j, b = a + row;
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    return m;
}

MeshData makePlane(const glm::vec3& color) {
    MeshData m;
    const glm::vec3 n(0, 1, 0);
    m.vertices = {{{-1, 0, 1}, n, color, {0, 0}}, {{1, 0, 1}, n, color, {1, 0}},
                  {{1, 0, -1}, n, color, {1, 1}}, {{-1, 0, -1}, n, color, {0, 1}}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

MeshData makeCylinder(int segments) {
    MeshData m;
    for (int s = 0; s <= segments; ++s) {
        const float phi = 2.0f * kPi * float(s) / float(segments);
        const glm::vec3 n(std::cos(phi), 0.0f, -std::sin(phi));
        m.vertices.push_back({n, n, glm::vec3(1.0f), {float(s) / segments, 0}});
        m.vertices.push_back({n + glm::vec3(0, 1, 0), n, glm::vec3(1.0f), {float(s) / segments, 1}});
    }
    for (int s = 0; s < segments; ++s) {
        const std::uint32_t a = 2 * s;
        m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
    }
    return m;
}

MeshData makeCone(int segments) {
    MeshData m;
    const float slope = 1.0f / std::sqrt(2.0f);  // radius 1, height 1
    for (int s = 0; s < segments; ++s) {
        const float phi0 = 2.0f * kPi * float(s) / float(segments);
        const float phi1 = 2.0f * kPi * float(s + 1) / float(segments);
        const float mid = 0.5f * (phi0 + phi1);
        auto side = [&](float phi) { return glm::vec3(std::cos(phi) * slope, slope, -std::sin(phi) * slope); };
        const auto base = std::uint32_t(m.vertices.size());
        m.vertices.push_back({{std::cos(phi0), 0, -std::sin(phi0)}, side(phi0), glm::vec3(1.0f), {}});
        m.vertices.push_back({{std::cos(phi1), 0, -std::sin(phi1)}, side(phi1), glm::vec3(1.0f), {}});
        m.vertices.push_back({{0, 1, 0}, side(mid), glm::vec3(1.0f), {}});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
        // base disc, facing -y
        const glm::vec3 down(0, -1, 0);
        m.vertices.push_back({{0, 0, 0}, down, glm::vec3(1.0f), {}});
        m.vertices.push_back({{std::cos(phi0), 0, -std::sin(phi0)}, down, glm::vec3(1.0f), {}});
        m.vertices.push_back({{std::cos(phi1), 0, -std::sin(phi1)}, down, glm::vec3(1.0f), {}});
        m.indices.insert(m.indices.end(), {base + 3, base + 5, base + 4});
    }
    return m;
}

MeshData makeGrid(int half, float step, const glm::vec3& color, const glm::vec3& majorColor) {
    MeshData m;
    m.primitive = Primitive::Lines;
    const float extent = float(half) * step;
    for (int i = -half; i <= half; ++i) {
        const glm::vec3 c = (i % 5 == 0) ? majorColor : color;
        const float t = float(i) * step;
        const auto base = std::uint32_t(m.vertices.size());
        m.vertices.push_back({{t, 0, -extent}, {0, 1, 0}, c, {}});
        m.vertices.push_back({{t, 0, extent}, {0, 1, 0}, c, {}});
        m.vertices.push_back({{-extent, 0, t}, {0, 1, 0}, c, {}});
        m.vertices.push_back({{extent, 0, t}, {0, 1, 0}, c, {}});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base + 3});
    }
    return m;
}

}  // namespace ms::geometry
