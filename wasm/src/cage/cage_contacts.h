// Where a cage being edited fails its mesh, for the live checks of edit cage mode: the mesh
// vertices outside the cage (winding number < 1/2) and the cage triangles that touch or cross
// the mesh (within the touch tolerance, 1e-9 of the mesh's diagonal, as evaluateCage counts).
//
// The mesh is fixed while the cage is edited, so its BVH is built once (prepare); each check
// of a cage with the same triangles as the last one is incremental:
//  - a triangle whose corners did not move gives the same contact answer as before;
//  - a point's winding number changes only inside the closed surface (new triangles − old
//    triangles of those that moved), so only mesh vertices inside the box of the moved
//    triangles (old and new corners, inflated by the tolerance) are tested again.
// Any other cage (new topology, first call) is checked in full. The answer is the same either
// way (tests/native/cage/cage_contacts_test.cpp compares the two).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/normalize_coordinates.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"
#include "common/triangle_mesh.h"

namespace cagedeform {

class CageContacts {
 public:
  // @return Ok, or the validation status of the mesh
  Status prepare(const TriangleMesh& mesh);

  // @param[in]  cage      a closed, consistently oriented cage (any other is tested by solid angles)
  // @param[out] outside   per mesh vertex, 1 when it lies outside the cage
  // @param[out] crossing  per cage triangle, 1 when it touches or crosses the mesh
  // @param[in]  incremental  false: check everything afresh (for tests)
  // @return Ok, InvalidArgument before prepare(), or the validation status of the cage
  Status check(const TriangleMesh& cage, std::vector<uint8_t>& outside, std::vector<uint8_t>& crossing, bool incremental = true);

  // Mesh vertices tested for their winding number in the last check (the incremental saving).
  int lastTestedVertices() const { return lastTested_; }

 private:
  bool prepared_ = false;
  CoordinateFrame frame_;
  std::vector<Vec3> meshV_;
  TriangleBvh meshBvh_;
  double tol_ = 0.0;
  // The last cage checked (in the mesh's frame) and its answers.
  std::vector<Vec3> lastV_;
  std::vector<int32_t> lastF_;
  std::vector<uint8_t> outside_, crossing_;
  int lastTested_ = 0;
};

}  // namespace cagedeform
