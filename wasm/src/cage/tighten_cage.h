// Shrink-wrapping of a valid coarse cage: sweeps over the vertices (in index order) move each
// one inward along its area-weighted normal by half its remaining distance to the mesh above
// a clearance, halving the step up to `halvings` times when CageEditor refuses the move. Each accepted
// move keeps the cage closed, manifold, outward, enclosing and free of intersections, and the
// moved vertex at least `clearance` away from the mesh. Deterministic.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/progress.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

struct TightenStats {
  int moves = 0;  // accepted vertex moves over all sweeps
};

// @param[in]     mesh             BVH of the mesh triangles
// @param[in]     representatives  points that must stay inside (one per mesh piece)
// @param[in]     tolerance        clearance (length) counted as touching in the checks
// @param[in]     clearance        distance to the mesh a vertex move never goes below
// @param[in]     sweeps           passes over all vertices
// @param[in]     halvings         times a refused step is halved and tried again
// @param[in,out] V, F             the cage
// @return Ok or Cancelled
Status tightenCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                   double clearance, int sweeps, int halvings, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                   TightenStats& stats, const Progress& progress);

}  // namespace cagedeform
