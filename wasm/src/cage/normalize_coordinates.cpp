#include "cage/normalize_coordinates.h"

#include <algorithm>
#include <cmath>

namespace cagedeform {

Status boundingFrame(const TriangleMesh& mesh, CoordinateFrame& frame) {
  frame = CoordinateFrame();
  Aabb box;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    box.extend(Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]));
  if (box.empty()) return Status::Ok;
  const Vec3 extent = box.hi - box.lo;  // inf when the box is wider than DBL_MAX
  if (!extent.allFinite()) return Status::NonFiniteInput;
  // The norm scaled by the largest extent: no overflow of the squares for extents near 1e300,
  // no underflow for extents near 1e-300.
  const double largest = extent.maxCoeff();
  if (largest == 0.0) return Status::Ok;  // all vertices on one point
  const double diagonal = largest * (extent / largest).norm();
  if (!std::isfinite(diagonal)) return Status::NonFiniteInput;
  frame.centre = 0.5 * box.lo + 0.5 * box.hi;  // halves first: lo + hi may overflow
  frame.diagonal = diagonal;
  return Status::Ok;
}

bool toFrame(const TriangleMesh& mesh, const CoordinateFrame& frame, TriangleMesh& local) {
  local.triangles = mesh.triangles;
  local.vertices.resize(mesh.vertices.size());
  bool finite = true;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    local.vertices[i] = (mesh.vertices[i] - frame.centre[i % 3]) / frame.diagonal;
    finite = finite && std::isfinite(local.vertices[i]);
  }
  return finite;
}

bool fromFrame(const CoordinateFrame& frame, std::vector<double>& vertices) {
  bool finite = true;
  for (size_t i = 0; i < vertices.size(); ++i) {
    vertices[i] = vertices[i] * frame.diagonal + frame.centre[i % 3];
    finite = finite && std::isfinite(vertices[i]);
  }
  return finite;
}

}  // namespace cagedeform
