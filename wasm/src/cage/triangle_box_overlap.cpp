#include "cage/triangle_box_overlap.h"

#include <algorithm>
#include <cmath>

namespace cagedeform {
namespace {

// True when the projections of the triangle and the box onto `axis` are disjoint.
inline bool separated(const Vec3& axis, const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& h) {
  const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
  const double r = h.x() * std::abs(axis.x()) + h.y() * std::abs(axis.y()) + h.z() * std::abs(axis.z());
  return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

}  // namespace

bool triangleBoxOverlap(const Vec3& center, const Vec3& h, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Work relative to the box center so the box is [-h, h].
  const Vec3 v0 = a - center, v1 = b - center, v2 = c - center;
  // Box face normals: compare the triangle's bounds with the box.
  for (int k = 0; k < 3; ++k) {
    if (std::min({v0[k], v1[k], v2[k]}) > h[k] || std::max({v0[k], v1[k], v2[k]}) < -h[k]) return false;
  }
  const Vec3 e[3] = {v1 - v0, v2 - v1, v0 - v2};
  // Triangle plane (a zero normal of a degenerate triangle never separates).
  const Vec3 n = e[0].cross(e[1]);
  const double r = h.x() * std::abs(n.x()) + h.y() * std::abs(n.y()) + h.z() * std::abs(n.z());
  if (std::abs(n.dot(v0)) > r) return false;
  // Cross products of the box axes with the triangle edges.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Vec3 axis = Vec3::Zero();
      axis[(i + 1) % 3] = -e[j][(i + 2) % 3];
      axis[(i + 2) % 3] = e[j][(i + 1) % 3];  // unit_i × e_j
      if (separated(axis, v0, v1, v2, h)) return false;
    }
  }
  return true;
}

TriangleBoxTester::TriangleBoxTester(const Vec3& a, const Vec3& b, const Vec3& c) {
  lo_ = a.cwiseMin(b).cwiseMin(c);
  hi_ = a.cwiseMax(b).cwiseMax(c);
  const Vec3 e[3] = {b - a, c - b, a - c};
  axis_[0] = e[0].cross(e[1]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Vec3 axis = Vec3::Zero();
      axis[(i + 1) % 3] = -e[j][(i + 2) % 3];
      axis[(i + 2) % 3] = e[j][(i + 1) % 3];
      axis_[1 + 3 * i + j] = axis;
    }
  for (int k = 0; k < 10; ++k) {
    absAxis_[k] = axis_[k].cwiseAbs();
    const double p0 = axis_[k].dot(a), p1 = axis_[k].dot(b), p2 = axis_[k].dot(c);
    min_[k] = std::min({p0, p1, p2});
    max_[k] = std::max({p0, p1, p2});
  }
}

bool TriangleBoxTester::overlaps(const Vec3& center, const Vec3& h) const {
  for (int k = 0; k < 3; ++k)
    if (lo_[k] > center[k] + h[k] || hi_[k] < center[k] - h[k]) return false;
  for (int k = 0; k < 10; ++k) {
    // Box projection: center . axis +- h . |axis|.
    const double m = axis_[k].dot(center), r = absAxis_[k].dot(h);
    if (min_[k] > m + r || max_[k] < m - r) return false;
  }
  return true;
}

}  // namespace cagedeform
