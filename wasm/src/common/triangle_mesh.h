// The one mesh type the core passes around: flat arrays, as they cross the C ABI.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cagedeform {

struct TriangleMesh {
  std::vector<double> vertices;    // vertices[3 * v + axis], axis = x, y, z
  std::vector<int32_t> triangles;  // triangles[3 * t + corner], 0-based vertex indices

  int vertexCount() const { return static_cast<int>(vertices.size() / 3); }
  int triangleCount() const { return static_cast<int>(triangles.size() / 3); }

  // A copy of nV vertices (3 doubles each) and nF triangles (3 indices each), as the C ABI
  // passes them.
  static TriangleMesh copyOf(const double* V, int nV, const int32_t* F, int nF) {
    TriangleMesh mesh;
    mesh.vertices.assign(V, V + 3 * static_cast<size_t>(nV));
    mesh.triangles.assign(F, F + 3 * static_cast<size_t>(nF));
    return mesh;
  }
};

}  // namespace cagedeform
