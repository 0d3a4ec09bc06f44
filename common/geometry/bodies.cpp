#include "geometry/bodies.hpp"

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
    for (const glm::vec3 at : {glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f)}) appendBox(mesh, at, glm::vec3(0.09f), glm::vec3(1.0f));
    return mesh;
}

}  // namespace ms::geometry
