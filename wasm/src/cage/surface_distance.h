// One-sided (directed) Hausdorff distance from a triangle surface A to a triangle surface B:
// max over points p of A of the distance from p to B, within an absolute tolerance.
// Branch and bound over A's triangles, with two upper bounds of the distance to B over a
// triangle with corners v_i at distances d_i:
//  - the distance to B is 1-Lipschitz: every point is within min_i (d_i + max_j |v_i - v_j|);
//  - the distance to one triangle T of B is convex, so on the triangle it is at most
//    max_i dist(v_i, T); T ranges over the triangles of B nearest to the corners (this bound
//    is exact where one plane of B is nearest everywhere, the flat case the first one is
//    worst at).
// A triangle whose bound exceeds the best distance found so far by more than the tolerance
// is split into four at its edge midpoints (which are measured); others are dropped. The
// result h satisfies h <= true value <= h + tolerance (up to a depth cap of 24 splits).
// Deterministic: triangles and children are visited in a fixed order.
#pragma once
#include <cstdint>
#include <vector>

#include "cage/triangle_bvh.h"

namespace cagedeform {

// @param[in] from        triangles of A (corner positions)
// @param[in] to          BVH of B's triangles (not empty)
// @param[in] tolerance   absolute accuracy (> 0)
// @return the directed distance, 0 when `from` is empty
double directedSurfaceDistance(const std::vector<Triangle3>& from, const TriangleBvh& to, double tolerance);

// The same for an indexed surface, measuring each vertex once (the cost for a large mesh
// against a small target): the same result, bit for bit, as the overload above given the
// triangles points[triangles[3 f + c]] for f = order[0], order[1], ... (f = 0, 1, ... when
// `order` is empty).
// @param[in] points     vertex positions of A (vertices used by no triangle are ignored)
// @param[in] triangles  A's triangles as vertex index triples (valid indices)
// @param[in] order      the order to visit A's triangles in (empty, or a permutation)
double directedSurfaceDistance(const std::vector<Vec3>& points, const std::vector<int32_t>& triangles,
                               const std::vector<int32_t>& order, const TriangleBvh& to, double tolerance);

}  // namespace cagedeform
