#include "geometry/bodies.hpp"

#include <cmath>
#include <cstdint>
#include <glm/gtc/constants.hpp>

namespace ms::geometry {

void appendBox(MeshData& mesh, const glm::vec3& centre, const glm::vec3& size, const glm::vec3& color) {
    MeshData b = makeCube(color);
    for (auto& v : b.vertices) v.position = centre + v.position * size;
    mesh.append(b);
}

MeshData makeAircraft() {
    MeshData mesh;
    appendBox(mesh, {0.0f, 0.0f, 0.0f}, {1.6f, 0.22f, 0.22f}, {0.85f, 0.85f, 0.88f});     // fuselage
    appendBox(mesh, {0.88f, 0.0f, 0.0f}, {0.2f, 0.15f, 0.15f}, {1.0f, 0.8f, 0.2f});       // nose
    appendBox(mesh, {0.1f, 0.55f, 0.0f}, {0.45f, 0.9f, 0.05f}, {0.9f, 0.25f, 0.25f});     // left wing
    appendBox(mesh, {0.1f, -0.55f, 0.0f}, {0.45f, 0.9f, 0.05f}, {0.25f, 0.8f, 0.35f});    // right wing
    appendBox(mesh, {-0.68f, 0.0f, 0.26f}, {0.28f, 0.04f, 0.34f}, {0.35f, 0.55f, 1.0f});  // fin
    appendBox(mesh, {-0.7f, 0.0f, 0.0f}, {0.22f, 0.62f, 0.04f}, {0.7f, 0.7f, 0.72f});     // tailplane
    return mesh;
}

MeshData makeGimbalRing() {
    MeshData mesh = makeTorus(1.0f, 0.03f, 72, 10);
    for (const glm::vec3 at : {glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f)})
        appendBox(mesh, at, glm::vec3(0.09f), glm::vec3(1.0f));
    return mesh;
}

MeshData makeKnot(int segments, int sides, float tube) {
    auto centre = [](float t) {
        return 0.42f * glm::vec3((2.0f + std::cos(3.0f * t)) * std::cos(2.0f * t),
                                 (2.0f + std::cos(3.0f * t)) * std::sin(2.0f * t), std::sin(3.0f * t));
    };
    MeshData m;
    const float h = 1e-3f;
    for (int i = 0; i <= segments; ++i) {
        const float t = 2.0f * glm::pi<float>() * float(i) / float(segments);
        const glm::vec3 c = centre(t), d1 = (centre(t + h) - centre(t - h)) / (2.0f * h);
        const glm::vec3 d2 = (centre(t + h) - 2.0f * c + centre(t - h)) / (h * h);
        const glm::vec3 tan = glm::normalize(d1), nrm = glm::normalize(d2 - glm::dot(d2, tan) * tan);
        const glm::vec3 bin = glm::cross(tan, nrm);
        for (int j = 0; j <= sides; ++j) {
            const float s = 2.0f * glm::pi<float>() * float(j) / float(sides);
            const glm::vec3 n = std::cos(s) * nrm + std::sin(s) * bin;
            m.vertices.push_back({c + tube * n, n, glm::vec3(1.0f), {float(i) / segments, float(j) / sides}});
        }
    }
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < sides; ++j) {
            const auto a = std::uint32_t(i * (sides + 1) + j), b = a + std::uint32_t(sides + 1);
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    return m;
}

}  // namespace ms::geometry
