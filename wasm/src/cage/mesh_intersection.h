// Queries of a cage triangle against the mesh BVH. Node boxes are pruned with the exact
// triangle/box test (inflated by the tolerance), so a large cage triangle only visits the
// mesh near its own surface, not everything inside its bounding box.
#pragma once
#include "cage/triangle_bvh.h"

namespace cagedeform {

// @return true when t comes within `tolerance` of some mesh triangle
bool triangleHitsMesh(const TriangleBvh& mesh, const Triangle3& t, double tolerance);

// triangleHitsMesh with a memory, for many queries near one another (the cage edits): the
// mesh triangle of the last contact found is tried first, under the same conditions the
// traversal puts on it (every node box on its way from the root passes the node test), so
// the answer is the same and a repeated contact costs one path instead of a traversal.
class MeshContactQuery {
 public:
  explicit MeshContactQuery(const TriangleBvh& mesh) : mesh_(mesh) {}
  bool hits(const Triangle3& t, double tolerance);

 private:
  const TriangleBvh& mesh_;
  int32_t path_[128];   // nodes from the root to the leaf of the last contact
  int pathLength_ = 0;  // 0: none yet
  int32_t slot_ = -1;   // that contact's triangle slot
};

// @return the number of mesh triangles within `tolerance` of t
int countMeshHits(const TriangleBvh& mesh, const Triangle3& t, double tolerance);

}  // namespace cagedeform
