// Makes a smoothed cage truly enclose its mesh. Every cage vertex v sits at
// P0[v] + t[v] (P1[v] - P0[v]) between its voxel position P0 (a valid cage: closed, embedded,
// enclosing) and its smoothed position P1, with t = 1 at first. Whenever a cage triangle
// touches the mesh, two cage triangles intersect each other, a triangle degenerates, or a
// mesh piece's representative vertex falls outside (ray winding number != 1), the blend
// factor of the vertices involved is halved (set to 0 after a few halvings), and only the
// triangles around changed vertices are tested again. The result has no cage/mesh or
// cage/cage intersection and every mesh vertex inside.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/progress.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

struct EncloseStats {
  int iterations = 0;     // test passes
  int backtracked = 0;    // vertices whose blend factor ended below 1
  bool fellBack = false;  // an unresolvable violation: the voxel positions were restored
};

// @param[in]  mesh             BVH of the mesh triangles
// @param[in]  representatives  points that must end up inside (one per mesh piece)
// @param[in]  tolerance        clearance (length) counted as touching
// @param[in]  F                #F cage triangles (closed, manifold, outward)
// @param[in]  P0               #V voxel positions (valid cage)
// @param[in]  P1               #V smoothed positions
// @param[out] P                #V final positions
// @param[in]  partner          optional, per vertex: a vertex whose blend factor it shares
//                              (its mirror image, mirror_symmetry.h), or -1; with mirrored P0
//                              and P1 the result is mirrored too
// @return Ok or Cancelled
Status encloseCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                   const std::vector<std::array<int32_t, 3>>& F, const std::vector<Vec3>& P0,
                   const std::vector<Vec3>& P1, std::vector<Vec3>& P, EncloseStats& stats, const Progress& progress,
                   const std::vector<int32_t>* partner = nullptr);

// True when the triangle's area is negligible next to its longest edge (a sliver or worse).
bool degenerateTriangle(const Triangle3& t);

}  // namespace cagedeform
