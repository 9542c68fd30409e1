// Edge-collapse simplification of a valid cage down to a target triangle count (quadric error
// priority, Garland & Heckbert), keeping every property the cage was built with. A collapse
// of edge (a, b) to a position x (quadric optimum, midpoint or an endpoint, cheapest first)
// is rejected when it would
//  - break manifoldness (link condition) or leave fewer than 5 vertices,
//  - flip, degenerate or badly squash a triangle (keeps the outward orientation),
//  - make a new triangle touch the mesh (mesh BVH, exact-plus-tolerance SAT test),
//  - make a new triangle intersect another cage triangle (cage BVH rebuilt now and then,
//    plus the triangles changed since),
//  - move a mesh piece's representative across the cage (winding-number change of the
//    modified patch).
// Ties in the queue are broken by vertex ids, so the result is deterministic.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/progress.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

struct SimplifyStats {
  int collapses = 0;
  int rejected = 0;  // candidate collapses refused by a check
};

// @param[in]     mesh             BVH of the mesh triangles
// @param[in]     representatives  points that must stay inside (one per mesh piece)
// @param[in]     tolerance        clearance (length) counted as touching
// @param[in]     targetFaces      stop at or below this many triangles
// @param[in,out] V                #V cage positions (compacted on return)
// @param[in,out] F                #F cage triangles (compacted on return)
// @return Ok or Cancelled
Status simplifyCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    int targetFaces, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                    SimplifyStats& stats, const Progress& progress);

}  // namespace cagedeform
