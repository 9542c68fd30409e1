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

// A convex hull of 1 to 3 points with its edge directions and (for a proper triangle) normal,
// as the tests above see a triangle or segment.
struct SatHull {
  Vec3 p[3];
  int count = 0;
  Vec3 edge[3];
  int edges = 0;
  Vec3 normal = Vec3::Zero();
  bool degenerate = true;
};

// trianglesIntersect(a, b, tolerance) for one triangle a against many b, with the same
// result bit for bit: a's hull and its extent along its own normal are computed once, and
// that axis is tried on b's corners before b's hull is made (it rejects most pairs).
class TriangleTester {
 public:
  TriangleTester(const Triangle3& a, double tolerance);
  bool intersects(const Triangle3& b) const;

 private:
  SatHull a_;
  double tol_;
  Vec3 normal_;  // a's normal scaled to a largest component of 1 (when hasNormal_)
  double normalLen2_ = 0.0, minA_ = 0.0, maxA_ = 0.0;
  bool hasNormal_ = false;
};

// Same test for the closed segment [p, q] against triangle t.
bool segmentTriangleIntersect(const Vec3& p, const Vec3& q, const Triangle3& t, double tolerance);

// Intersection test for two triangles of the same mesh that may share corners: they
// intersect when they have a common point other than the shared vertex or edge.
// @param[in] ia, ib  vertex indices of a and b (ia[k] is the index of a.p[k])
// @return true when the triangles meet beyond their shared elements (or repeat one another)
bool meshTrianglesIntersect(const int32_t ia[3], const Triangle3& a, const int32_t ib[3], const Triangle3& b,
                            double tolerance);

}  // namespace cagedeform
