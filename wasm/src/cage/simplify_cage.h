// Edge-collapse simplification of a valid cage down to a target triangle count (quadric error
// priority, Garland & Heckbert). A collapse of edge (a, b) to a position x (quadric optimum,
// midpoint or an endpoint, cheapest first) is applied only when CageEditor accepts it (link
// condition, no flip or sliver, no contact with the mesh or the rest of the cage, no mesh
// piece crossing sides); so the cage stays closed, manifold, outward, enclosing and free of
// intersections. Ties in the queue are broken by vertex ids, so the result is deterministic.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/mirror_symmetry.h"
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
// @param[in,out] mirror           optional pairing of a mirror-symmetric cage: each collapse
//                                 is followed by the mirrored one (an edge touching the plane
//                                 collapses onto it); where that is refused, the vertices
//                                 involved lose their partner. Compacted with V.
// @return Ok or Cancelled
Status simplifyCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    int targetFaces, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                    SimplifyStats& stats, const Progress& progress, MirrorPairs* mirror = nullptr);

}  // namespace cagedeform
