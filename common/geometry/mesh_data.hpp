// Procedural meshes on the CPU (no GL here, so tests can inspect them).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace ms::geometry {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 color{1.0f};
    glm::vec2 uv{0.0f};
};

enum class Primitive { Triangles, Lines, Points };  // Points: e.g. one vertex a shader places itself

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    Primitive primitive = Primitive::Triangles;

    // Appends `other`, re-basing its indices.
    void append(const MeshData& other);
};

// Unit-radius UV sphere centred at the origin; `segments` around, `rings` from pole to pole.
MeshData makeSphere(int segments = 32, int rings = 16);
// Axis-aligned cube of side 1 centred at the origin, flat normals, one colour per face
// (+x red, -x dark red, +y green, -y dark green, +z blue, -z dark blue) unless `color` is given.
MeshData makeCube();
MeshData makeCube(const glm::vec3& color);
// Torus around the y axis.
MeshData makeTorus(float majorRadius = 1.0f, float minorRadius = 0.35f, int segments = 48, int sides = 24);
// Square of side 2 in the xz plane, normal +y.
MeshData makePlane(const glm::vec3& color = glm::vec3(0.8f));
// Cylinder of radius 1 from y = 0 to y = 1 (side only, smooth normals), and a cone
// of base radius 1 at y = 0 and apex at y = 1 (with its base disc): arrow parts.
MeshData makeCylinder(int segments = 24);
MeshData makeCone(int segments = 24);
// Lines: a grid in the xz plane of `half` cells each side, spacing `step`.
MeshData makeGrid(int half = 10, float step = 1.0f, const glm::vec3& color = glm::vec3(0.35f),
                  const glm::vec3& majorColor = glm::vec3(0.5f));

}  // namespace ms::geometry
