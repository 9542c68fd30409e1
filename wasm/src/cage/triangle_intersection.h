// Conservative intersection tests between triangles (and segments) by the separating-axis
// theorem: two closed convex sets are reported disjoint only when some candidate axis shows a
// gap wider than `tolerance` (a length). Near-touching pairs therefore count as intersecting,
// which is the safe side for a cage that must not touch its mesh. Degenerate triangles
// (segments, points) get an extended axis set so they are not reported falsely.
#pragma once
#include <cstdint>

#include "cage/aabb.h"

namespace cagedeform {

// @param[in] a, b       triangles (corners may coincide)
// @param[in] tolerance  gap (length, >= 0) below which the two are considered touching
// @return true unless a separating gap wider than tolerance exists
bool trianglesIntersect(const Triangle3& a, const Triangle3& b, double tolerance);

// Same test for the closed segment [p, q] against triangle t.
bool segmentTriangleIntersect(const Vec3& p, const Vec3& q, const Triangle3& t, double tolerance);

// Intersection test for two triangles of the same mesh that may share corners: they
// intersect when they have a common point other than the shared vertex or edge.
// @param[in] ia, ib  vertex indices of a and b (ia[k] is the index of a.p[k])
// @return true when the triangles meet beyond their shared elements (or repeat one another)
bool meshTrianglesIntersect(const int32_t ia[3], const Triangle3& a, const int32_t ib[3], const Triangle3& b,
                            double tolerance);

}  // namespace cagedeform
