// Similarity that maps a mesh's bounding box to one centred at the origin with unit diagonal.
// The cage pipeline and its quality checks run on such normalized copies, so squared lengths
// and triple products neither overflow (coordinates near 1e240) nor underflow (near 1e-200),
// and results scale with the input instead of depending on its absolute magnitude.
#pragma once
#include "cage/aabb.h"
#include "common/status.h"
#include "common/triangle_mesh.h"

namespace cagedeform {

// world = local * diagonal + centre. The identity (centre 0, diagonal 1) for a mesh whose
// vertices all coincide, which keeps the behaviour of the unnormalized pipeline there.
struct CoordinateFrame {
  Vec3 centre = Vec3::Zero();
  double diagonal = 1.0;
};

// @param[in]  mesh   validated mesh (finite coordinates, at least one vertex)
// @param[out] frame  bounding-box centre and diagonal of the mesh
// @return Ok, or NonFiniteInput when the box's extent or diagonal does not fit in a double
Status boundingFrame(const TriangleMesh& mesh, CoordinateFrame& frame);

// @param[in]  mesh   any mesh
// @param[in]  frame  see boundingFrame
// @param[out] local  copy of mesh with vertices (x - centre) / diagonal, same triangles
// @return false when a normalized coordinate overflows (a mesh far larger than the frame)
bool toFrame(const TriangleMesh& mesh, const CoordinateFrame& frame, TriangleMesh& local);

// @param[in,out] vertices  3 * #V coordinates, mapped in place to x * diagonal + centre
// @return false when a mapped coordinate overflows
bool fromFrame(const CoordinateFrame& frame, std::vector<double>& vertices);

}  // namespace cagedeform
