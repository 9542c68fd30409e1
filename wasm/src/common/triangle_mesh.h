// The one mesh type the core passes around: flat arrays, as they cross the C ABI.
#pragma once
#include <cstdint>
#include <vector>

namespace cagedeform {

struct TriangleMesh {
  std::vector<double> vertices;    // vertices[3 * v + axis], axis = x, y, z
  std::vector<int32_t> triangles;  // triangles[3 * t + corner], 0-based vertex indices

  int vertexCount() const { return static_cast<int>(vertices.size() / 3); }
  int triangleCount() const { return static_cast<int>(triangles.size() / 3); }
};

}  // namespace cagedeform
