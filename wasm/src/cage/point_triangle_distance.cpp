#include "cage/point_triangle_distance.h"

#include <algorithm>

namespace cagedeform {
namespace {

Vec3 closestPointOnSegment(const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

double pointSegmentSquaredDistance(const Vec3& q, const Vec3& a, const Vec3& b) {
  return (closestPointOnSegment(q, a, b) - q).squaredNorm();
}

}  // namespace

double pointTriangleSquaredDistance(const Vec3& q, const Triangle3& t) {
  const Vec3& a = t.p[0];
  const Vec3 ab = t.p[1] - a, ac = t.p[2] - a, aq = q - a;
  const Vec3 n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0) {
    // Barycentric coordinates of q's projection onto the plane; inside -> plane distance.
    const double v = aq.cross(ac).dot(n) / n2;
    const double w = ab.cross(aq).dot(n) / n2;
    if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) {
      const double d = aq.dot(n);
      return d * d / n2;
    }
  }
  return std::min({pointSegmentSquaredDistance(q, t.p[0], t.p[1]), pointSegmentSquaredDistance(q, t.p[1], t.p[2]),
                   pointSegmentSquaredDistance(q, t.p[2], t.p[0])});
}

Vec3 closestPointOnTriangle(const Vec3& q, const Triangle3& t) {
  const Vec3& a = t.p[0];
  const Vec3 ab = t.p[1] - a, ac = t.p[2] - a, aq = q - a;
  const Vec3 n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0) {
    const double v = aq.cross(ac).dot(n) / n2;
    const double w = ab.cross(aq).dot(n) / n2;
    if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) return a + v * ab + w * ac;
  }
  Vec3 best = closestPointOnSegment(q, t.p[0], t.p[1]);
  for (int k = 1; k < 3; ++k) {
    const Vec3 c = closestPointOnSegment(q, t.p[k], t.p[(k + 1) % 3]);
    if ((c - q).squaredNorm() < (best - q).squaredNorm()) best = c;
  }
  return best;
}

}  // namespace cagedeform
