#include "cage/triangle_intersection.h"

#include <algorithm>
#include <cmath>

namespace cagedeform {
namespace {

using Hull = SatHull;

Hull makeTriangleHull(const Triangle3& t) {
  Hull h;
  h.count = 3;
  for (int k = 0; k < 3; ++k) h.p[k] = t.p[k];
  h.edges = 3;
  for (int k = 0; k < 3; ++k) h.edge[k] = t.p[(k + 1) % 3] - t.p[k];
  h.normal = h.edge[0].cross(h.edge[1]);
  const double longest = std::max({h.edge[0].squaredNorm(), h.edge[1].squaredNorm(), h.edge[2].squaredNorm()});
  // A sliver whose area is tiny next to its longest edge behaves like a segment.
  h.degenerate = !(h.normal.squaredNorm() > 1e-18 * longest * longest);
  return h;
}

Hull makeSegmentHull(const Vec3& p, const Vec3& q) {
  Hull h;
  h.count = 2;
  h.p[0] = p;
  h.p[1] = q;
  h.edges = 1;
  h.edge[0] = q - p;
  return h;
}

// The axis scaled to a largest component of 1: its squared norm (a sixth power of the
// coordinates for edge x edge axes) then neither overflows nor underflows at any mesh scale.
// @return false for a zero or non-finite axis (which never separates)
inline bool scaleAxis(const Vec3& rawAxis, Vec3& axis, double& len2) {
  const double largest = rawAxis.cwiseAbs().maxCoeff();
  if (!(largest > 0) || !std::isfinite(largest)) return false;
  axis = rawAxis / largest;
  len2 = axis.squaredNorm();
  return true;
}

inline void project(const Vec3& axis, const Vec3* p, int count, double& lo, double& hi) {
  lo = axis.dot(p[0]);
  hi = lo;
  for (int k = 1; k < count; ++k) {
    const double d = axis.dot(p[k]);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
}

// The intervals [minA, maxA] and [minB, maxB] on a scaled axis of squared norm len2 are
// apart by more than tol (in length units).
inline bool gapExceeds(double minA, double maxA, double minB, double maxB, double len2, double tol) {
  const double gap = std::max(minB - maxA, minA - maxB);
  return gap > 0.0 && gap * gap > tol * tol * len2;
}

// True when the projections onto `axis` are apart by more than tol (in length units).
inline bool separatedAlong(const Vec3& rawAxis, const Hull& a, const Hull& b, double tol) {
  Vec3 axis;
  double len2, minA, maxA, minB, maxB;
  if (!scaleAxis(rawAxis, axis, len2)) return false;
  project(axis, a.p, a.count, minA, maxA);
  project(axis, b.p, b.count, minB, maxB);
  return gapExceeds(minA, maxA, minB, maxB, len2, tol);
}

// The test on every candidate axis but a's plane normal (which the caller has tried).
bool hullsIntersectBesidesNormalOfA(const Hull& a, const Hull& b, double tol) {
  if (separatedAlong(b.normal, a, b, tol)) return false;
  for (int i = 0; i < a.edges; ++i)
    for (int j = 0; j < b.edges; ++j)
      if (separatedAlong(a.edge[i].cross(b.edge[j]), a, b, tol)) return false;
  // In-plane edge normals (coplanar pairs) and the normal-edge products of thin prisms.
  for (int i = 0; i < a.edges; ++i) {
    if (separatedAlong(a.normal.cross(a.edge[i]), a, b, tol)) return false;
    if (separatedAlong(a.edge[i].cross(b.normal), a, b, tol)) return false;
  }
  for (int j = 0; j < b.edges; ++j) {
    if (separatedAlong(b.normal.cross(b.edge[j]), a, b, tol)) return false;
    if (separatedAlong(a.normal.cross(b.edge[j]), a, b, tol)) return false;
  }
  if (!a.degenerate && !b.degenerate) return true;
  // Segments and points: the candidate axes of lower-dimensional hulls.
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  for (int k = 0; k < a.count; ++k) ca += a.p[k] / a.count;
  for (int k = 0; k < b.count; ++k) cb += b.p[k] / b.count;
  const Vec3 w = cb - ca;
  if (separatedAlong(w, a, b, tol)) return false;
  for (int i = 0; i < a.edges; ++i) {
    if (separatedAlong(a.edge[i], a, b, tol)) return false;
    if (separatedAlong(a.edge[i].cross(w.cross(a.edge[i])), a, b, tol)) return false;
    for (int j = 0; j < b.edges; ++j) {
      const Vec3 m = a.edge[i].cross(b.edge[j]);
      if (separatedAlong(m.cross(a.edge[i]), a, b, tol)) return false;
      if (separatedAlong(m.cross(b.edge[j]), a, b, tol)) return false;
    }
  }
  for (int j = 0; j < b.edges; ++j) {
    if (separatedAlong(b.edge[j], a, b, tol)) return false;
    if (separatedAlong(b.edge[j].cross(w.cross(b.edge[j])), a, b, tol)) return false;
  }
  return true;
}


bool hullsIntersect(const Hull& a, const Hull& b, double tol) {
  // Plane normals first: they reject most pairs.
  return !separatedAlong(a.normal, a, b, tol) && hullsIntersectBesidesNormalOfA(a, b, tol);
}

// Both p and q are farther than tol from the plane of t, on the same side.
bool strictlyOneSide(const Triangle3& t, const Vec3& p, const Vec3& q, double tol) {
  const Vec3 n = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
  const double len = n.norm();
  if (!(len > 0.0)) return false;
  const double dp = n.dot(p - t.p[0]) / len, dq = n.dot(q - t.p[0]) / len;
  return (dp > tol && dq > tol) || (dp < -tol && dq < -tol);
}

}  // namespace

bool trianglesIntersect(const Triangle3& a, const Triangle3& b, double tolerance) {
  return hullsIntersect(makeTriangleHull(a), makeTriangleHull(b), tolerance);
}


TriangleTester::TriangleTester(const Triangle3& a, double tolerance)
    : a_(makeTriangleHull(a)), tol_(tolerance) {
  hasNormal_ = scaleAxis(a_.normal, normal_, normalLen2_);
  if (hasNormal_) project(normal_, a_.p, a_.count, minA_, maxA_);
}

bool TriangleTester::intersects(const Triangle3& b) const {
  if (hasNormal_) {
    double minB, maxB;
    project(normal_, b.p, 3, minB, maxB);
    if (gapExceeds(minA_, maxA_, minB, maxB, normalLen2_, tol_)) return false;
  }
  return hullsIntersectBesidesNormalOfA(a_, makeTriangleHull(b), tol_);
}
bool segmentTriangleIntersect(const Vec3& p, const Vec3& q, const Triangle3& t, double tolerance) {
  return hullsIntersect(makeSegmentHull(p, q), makeTriangleHull(t), tolerance);
}

bool meshTrianglesIntersect(const int32_t ia[3], const Triangle3& a, const int32_t ib[3], const Triangle3& b,
                            double tolerance) {
  int sharedA[3], sharedB[3], shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ia[i] == ib[j]) {
        sharedA[shared] = i;
        sharedB[shared] = j;
        ++shared;
      }
  if (shared == 0) return trianglesIntersect(a, b, tolerance);
  if (shared >= 3) return true;  // the same triangle twice
  if (shared == 1) {
    const int i = sharedA[0], j = sharedB[0];
    // Quick exit: when both far corners of one triangle lie strictly on one side of the other's
    // plane, the first meets that plane only at v.
    if (strictlyOneSide(a, b.p[(j + 1) % 3], b.p[(j + 2) % 3], tolerance) ||
        strictlyOneSide(b, a.p[(i + 1) % 3], a.p[(i + 2) % 3], tolerance))
      return false;
    // Both contain the shared corner v; they meet elsewhere iff the edge opposite v in one
    // triangle touches the other (their intersection is convex and contains v).
    return segmentTriangleIntersect(a.p[(i + 1) % 3], a.p[(i + 2) % 3], b, tolerance) ||
           segmentTriangleIntersect(b.p[(j + 1) % 3], b.p[(j + 2) % 3], a, tolerance);
  }
  // Shared edge (u, w): the triangles overlap beyond it only when folded flat onto each
  // other, i.e. the opposite corner of b lies in a's plane on the same side as a's corner.
  const int oa = 3 - sharedA[0] - sharedA[1], ob = 3 - sharedB[0] - sharedB[1];
  const Vec3& u = a.p[sharedA[0]];
  const Vec3 edge = a.p[sharedA[1]] - u;
  const Vec3 n = edge.cross(a.p[oa] - u);
  const double nLen = n.norm();
  if (!(nLen > 0.0)) return true;  // a is degenerate
  const Vec3 toB = b.p[ob] - u;
  if (std::abs(n.dot(toB)) / nLen > tolerance) return false;  // b leaves a's plane
  const Vec3 side = n.cross(edge);  // in a's plane, perpendicular to the edge
  return side.dot(toB) * side.dot(a.p[oa] - u) > 0.0;
}

}  // namespace cagedeform
