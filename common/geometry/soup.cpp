#include "geometry/soup.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>

#include "math/transforms.hpp"

namespace ms::geometry {

TriangleSoup makeSoup(const MeshData& indexed) {
    TriangleSoup soup;
    for (size_t t = 0; t + 2 < indexed.indices.size(); t += 3) {
        math::Triangle tri;
        for (size_t k = 0; k < 3; ++k) {
            const Vertex& v = indexed.vertices[indexed.indices[t + k]];
            tri[k] = {v.position, v.normal, v.color};
        }
        const glm::vec3 meanNormal = tri[0].normal + tri[1].normal + tri[2].normal;
        if (glm::dot(math::faceNormal(tri[0].position, tri[1].position, tri[2].position).normal, meanNormal) < 0.0f)
            std::swap(tri[1], tri[2]);
        soup.triangles.push_back(tri);
        for (const math::ShadedVertex& v : tri) {
            soup.mesh.indices.push_back(std::uint32_t(soup.mesh.vertices.size()));
            soup.mesh.vertices.push_back({v.position, v.normal, v.color, {}});
        }
    }
    return soup;
}

std::vector<glm::vec4> cornerTexels(const MeshData& soup) {
    std::vector<glm::vec4> texels;
    texels.reserve(3 * soup.vertices.size());
    for (const Vertex& v : soup.vertices)
        texels.insert(texels.end(), {glm::vec4(v.position, 1.0f), glm::vec4(v.normal, 0.0f), glm::vec4(v.color, 1.0f)});
    return texels;
}

math::Triangle transformed(math::Triangle t, const glm::mat4& model) {
    const glm::mat3 normalMatrix = math::inverseTranspose(model);
    for (math::ShadedVertex& v : t) {
        v.position = glm::vec3(model * glm::vec4(v.position, 1.0f));
        v.normal = glm::normalize(normalMatrix * v.normal);
    }
    return t;
}

int largestFacingTriangle(const std::vector<math::Triangle>& triangles, const glm::mat4& viewProj) {
    int best = 0;
    float bestArea = 0.0f;
    for (size_t i = 0; i < triangles.size(); ++i) {
        glm::vec2 ndc[3];
        for (size_t k = 0; k < 3; ++k) {
            const glm::vec4 clip = viewProj * glm::vec4(triangles[i][k].position, 1.0f);
            ndc[k] = clip.w > math::kMinClipW ? glm::vec2(clip) / clip.w : glm::vec2(0.0f);
        }
        const float area = math::signedArea2(ndc[0], ndc[1], ndc[2]);  // > 0: counter-clockwise, front
        if (area > bestArea) {
            bestArea = area;
            best = int(i);
        }
    }
    return best;
}

}  // namespace ms::geometry
