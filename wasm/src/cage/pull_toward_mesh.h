// Target positions for the enclosure step (enclose_cage.h): each cage vertex farther than
// `clearance` from the mesh moves straight toward its nearest mesh point until it is
// `clearance` away. The straight segment to the nearest point meets no other mesh point, so
// a vertex outside the mesh stays outside; whether the triangles around it stay clear is
// for encloseCage to settle (it backs the offending vertices off toward the voxel cage).
#pragma once
#include <vector>

#include "cage/triangle_bvh.h"

namespace cagedeform {

// @param[in]     mesh       BVH of the mesh triangles
// @param[in]     clearance  distance to the mesh the vertices are moved to (>= 0)
// @param[in,out] V          cage positions
void pullTowardMesh(const TriangleBvh& mesh, double clearance, std::vector<Vec3>& V);

}  // namespace cagedeform
