// Chapter 3.3: the triangle soup the shading demo draws (geometry/soup.hpp): one vertex per
// corner, triangles counter-clockwise seen from outside, and the corners as buffer texels.
#include <gtest/gtest.h>

#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>
#include <vector>

#include "geometry/soup.hpp"

using namespace ms;

namespace {

// One triangle in z = 0, its corners numbered 0, 1, 2 in `order`, normals +z.
geometry::MeshData oneTriangle(std::vector<std::uint32_t> order) {
    geometry::MeshData m;
    m.vertices = {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {}},
                  {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {}},
                  {{0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {}}};
    m.indices = std::move(order);
    return m;
}

}  // namespace

TEST(Soup, OneVertexPerCornerOfEachTriangle) {
    const geometry::MeshData sphere = geometry::makeSphere(8, 4);
    const geometry::TriangleSoup soup = geometry::makeSoup(sphere);
    const size_t triangles = sphere.indices.size() / 3;
    EXPECT_EQ(soup.triangles.size(), triangles);
    ASSERT_EQ(soup.mesh.vertices.size(), 3 * triangles);
    ASSERT_EQ(soup.mesh.indices.size(), 3 * triangles);
    for (size_t i = 0; i < soup.mesh.indices.size(); ++i) EXPECT_EQ(soup.mesh.indices[i], i);  // no vertex shared
    for (size_t t = 0; t < triangles; ++t)
        for (size_t k = 0; k < 3; ++k) {
            EXPECT_EQ(soup.mesh.vertices[3 * t + k].position, soup.triangles[t][k].position) << "triangle " << t;
            EXPECT_EQ(soup.mesh.vertices[3 * t + k].normal, soup.triangles[t][k].normal) << "triangle " << t;
        }
}

TEST(Soup, KeepsEachCornersValues) {
    const geometry::TriangleSoup soup = geometry::makeSoup(oneTriangle({0, 1, 2}));
    ASSERT_EQ(soup.triangles.size(), 1u);
    EXPECT_EQ(soup.triangles[0][0].color, glm::vec3(1, 0, 0));
    EXPECT_EQ(soup.triangles[0][1].color, glm::vec3(0, 1, 0));
    EXPECT_EQ(soup.triangles[0][2].color, glm::vec3(0, 0, 1));
    EXPECT_EQ(soup.triangles[0][1].position, glm::vec3(1, 0, 0));
}

TEST(Soup, TurnsClockwiseTrianglesToFaceTheirNormals) {
    // Listed clockwise seen from +z, where the normals point: B and C swap.
    const geometry::TriangleSoup soup = geometry::makeSoup(oneTriangle({0, 2, 1}));
    ASSERT_EQ(soup.triangles.size(), 1u);
    EXPECT_EQ(soup.triangles[0][1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(soup.triangles[0][2].position, glm::vec3(0, 1, 0));
    const geometry::TriangleSoup sphere = geometry::makeSoup(geometry::makeSphere(6, 3));
    for (const math::Triangle& t : sphere.triangles) {
        const math::FaceNormal n = math::faceNormal(t[0].position, t[1].position, t[2].position);
        if (!n.degenerate)
            EXPECT_GT(glm::dot(n.normal, t[0].position + t[1].position + t[2].position), 0.0f);  // outwards
    }
}

TEST(Soup, CornerTexelsArePositionNormalColour) {
    const geometry::TriangleSoup soup = geometry::makeSoup(oneTriangle({0, 1, 2}));
    const std::vector<glm::vec4> texels = geometry::cornerTexels(soup.mesh);
    ASSERT_EQ(texels.size(), 9u);  // 3 texels per soup vertex
    EXPECT_EQ(texels[3 * 1 + 0], glm::vec4(1, 0, 0, 1));  // vertex 1: position, w = 1
    EXPECT_EQ(texels[3 * 1 + 1], glm::vec4(0, 0, 1, 0));  // its normal, w = 0
    EXPECT_EQ(texels[3 * 2 + 2], glm::vec4(0, 0, 1, 1));  // vertex 2: its colour, blue
}

TEST(Soup, TransformedMovesPositionsAndKeepsNormalsUnit) {
    const math::Triangle t = geometry::makeSoup(oneTriangle({0, 1, 2})).triangles[0];
    const glm::mat4 m = glm::scale(glm::translate(glm::mat4(1.0f), {0, 0, 2}), {2, 2, 2});
    const math::Triangle w = geometry::transformed(t, m);
    EXPECT_EQ(w[1].position, glm::vec3(2, 0, 2));
    EXPECT_NEAR(glm::length(w[1].normal), 1.0f, 1e-6f);
    EXPECT_EQ(w[1].color, t[1].color);
}

TEST(Soup, LargestFacingTriangleIgnoresBackFaces) {
    const math::Triangle t = geometry::makeSoup(oneTriangle({0, 1, 2})).triangles[0];
    math::Triangle big = t, back = t;
    for (math::ShadedVertex& v : big) v.position *= 2.0f;
    for (math::ShadedVertex& v : back) v.position *= 4.0f;
    std::swap(back[1], back[2]);  // clockwise on screen: its back
    const glm::mat4 identity(1.0f);
    EXPECT_EQ(geometry::largestFacingTriangle({t, back, big}, identity), 2);
    EXPECT_EQ(geometry::largestFacingTriangle({back}, identity), 0);
}
