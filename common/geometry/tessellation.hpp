// A mesh's tessellation for --report: how many vertices, and triangles (or lines) it is cut into.
#pragma once

#include "core/json.hpp"
#include "geometry/mesh_data.hpp"

namespace ms::geometry {

inline json::Value tessellation(const MeshData& mesh) {
    json::Value v = json::Value::object();
    v["vertices"] = mesh.vertices.size();
    const bool lines = mesh.primitive == Primitive::Lines;
    v[lines ? "lines" : "triangles"] = mesh.indices.size() / (lines ? 2 : 3);
    return v;
}

}  // namespace ms::geometry
