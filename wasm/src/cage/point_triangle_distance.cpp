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

// q's projection onto the triangle's plane, as barycentric coordinates (v, w) along ab, ac;
// `inside` when the triangle is not degenerate and the projection falls in it (then the
// closest point is that projection, else it lies on an edge).
struct PlaneProjection {
  Vec3 ab, ac, aq, n;
  double n2, v = 0.0, w = 0.0;
  bool inside = false;
  PlaneProjection(const Vec3& q, const Triangle3& t)
      : ab(t.p[1] - t.p[0]), ac(t.p[2] - t.p[0]), aq(q - t.p[0]), n(ab.cross(ac)), n2(n.squaredNorm()) {
    if (n2 > 0.0) {
      v = aq.cross(ac).dot(n) / n2;
      w = ab.cross(aq).dot(n) / n2;
      inside = v >= 0.0 && w >= 0.0 && v + w <= 1.0;
    }
  }
};

}  // namespace

double pointTriangleSquaredDistance(const Vec3& q, const Triangle3& t) {
  const PlaneProjection p(q, t);
  if (p.inside) {
    const double d = p.aq.dot(p.n);  // the plane distance
    return d * d / p.n2;
  }
  return std::min({pointSegmentSquaredDistance(q, t.p[0], t.p[1]), pointSegmentSquaredDistance(q, t.p[1], t.p[2]),
                   pointSegmentSquaredDistance(q, t.p[2], t.p[0])});
}

Vec3 closestPointOnTriangle(const Vec3& q, const Triangle3& t) {
  const PlaneProjection p(q, t);
  if (p.inside) return t.p[0] + p.v * p.ab + p.w * p.ac;
  Vec3 best = closestPointOnSegment(q, t.p[0], t.p[1]);
  for (int k = 1; k < 3; ++k) {
    const Vec3 c = closestPointOnSegment(q, t.p[k], t.p[(k + 1) % 3]);
    if ((c - q).squaredNorm() < (best - q).squaredNorm()) best = c;
  }
  return best;
}

}  // namespace cagedeform
