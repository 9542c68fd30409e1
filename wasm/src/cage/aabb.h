// Axis-aligned bounding box and the small fixed-size triangle type the cage code passes around.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

namespace cagedeform {

using Vec3 = Eigen::Vector3d;

// Three corners of a triangle (or of a degenerate one: a segment or a point).
struct Triangle3 {
  Vec3 p[3];
};

struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& q) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  void extend(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return !(lo.x() <= hi.x()); }
  bool overlaps(const Aabb& b) const {
    return lo.x() <= b.hi.x() && b.lo.x() <= hi.x() && lo.y() <= b.hi.y() && b.lo.y() <= hi.y() &&
           lo.z() <= b.hi.z() && b.lo.z() <= hi.z();
  }
  bool contains(const Vec3& q) const {
    return lo.x() <= q.x() && q.x() <= hi.x() && lo.y() <= q.y() && q.y() <= hi.y() && lo.z() <= q.z() &&
           q.z() <= hi.z();
  }
  Aabb inflated(double r) const {
    Aabb b;
    b.lo = lo - Vec3::Constant(r);
    b.hi = hi + Vec3::Constant(r);
    return b;
  }
  Vec3 center() const { return 0.5 * (lo + hi); }
  Vec3 halfSize() const { return 0.5 * (hi - lo); }
  double diagonal() const { return empty() ? 0.0 : (hi - lo).norm(); }
  // Squared distance from q to the box (0 inside).
  double squaredDistance(const Vec3& q) const {
    return (lo - q).cwiseMax(q - hi).cwiseMax(0.0).squaredNorm();
  }
};

inline Aabb triangleBounds(const Triangle3& t) {
  Aabb b;
  for (const Vec3& q : t.p) b.extend(q);
  return b;
}

}  // namespace cagedeform
