// Queries of a cage triangle against the mesh BVH. Node boxes are pruned with the exact
// triangle/box test (inflated by the tolerance), so a large cage triangle only visits the
// mesh near its own surface, not everything inside its bounding box.
#pragma once
#include "cage/triangle_bvh.h"

namespace cagedeform {

// @return true when t comes within `tolerance` of some mesh triangle
bool triangleHitsMesh(const TriangleBvh& mesh, const Triangle3& t, double tolerance);

// @return the number of mesh triangles within `tolerance` of t
int countMeshHits(const TriangleBvh& mesh, const Triangle3& t, double tolerance);

}  // namespace cagedeform
