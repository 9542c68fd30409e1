#include "cage/winding_number.h"

#include <cmath>

namespace cagedeform {

double solidAngle(const Triangle3& t, const Vec3& q) {
  const Vec3 a = t.p[0] - q, b = t.p[1] - q, c = t.p[2] - q;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

double windingNumberDirect(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F, const Vec3& q) {
  double sum = 0.0;
  for (const auto& f : F) sum += solidAngle({{V[f[0]], V[f[1]], V[f[2]]}}, q);
  return sum / (4.0 * M_PI);
}

namespace {

// Directions with no zero component and no simple ratios, so rays rarely graze edges of
// axis-aligned or symmetric cages.
const Vec3 kDirections[] = {
    {0.5773502691896258, 0.6002814722271341, 0.5534018391702418},
    {-0.3145129817723101, 0.8432193016470934, -0.4358329301728391},
    {0.7071234879012211, -0.2917310827364091, -0.6441276140194735},
    {-0.6120384610293847, -0.5017382934710293, 0.6113840172937452},
    {0.1361849263710294, -0.9412037461983019, 0.3088172635019284},
    {-0.8881230947162304, 0.1920384756102938, 0.4174829103847561},
};

enum class RayResult { Ok, Ambiguous };

RayResult castRay(const TriangleBvh& surface, const Vec3& q, const Vec3& d, int& crossings) {
  crossings = 0;
  const Vec3 inv(1.0 / d.x(), 1.0 / d.y(), 1.0 / d.z());
  RayResult result = RayResult::Ok;
  surface.traverse(
      [&](const Aabb& box) {
        double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k) {
          double a = (box.lo[k] - q[k]) * inv[k], b = (box.hi[k] - q[k]) * inv[k];
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        }
        // A little slack: boxes the ray only grazes are still visited.
        return t0 <= t1 * (1.0 + 1e-12) + 1e-300;
      },
      [&](int32_t, const Triangle3& t) {
        const Vec3 a = t.p[0] - q, b = t.p[1] - q, c = t.p[2] - q;
        // Signed volumes of the ray line with each edge; exact antisymmetry keeps a shared
        // edge consistent between its two triangles.
        const double s0 = d.dot(a.cross(b)), s1 = d.dot(b.cross(c)), s2 = d.dot(c.cross(a));
        const double scale = 1e-10 * (a.squaredNorm() + b.squaredNorm() + c.squaredNorm());
        const bool somePositive = s0 > scale || s1 > scale || s2 > scale;
        const bool someNegative = s0 < -scale || s1 < -scale || s2 < -scale;
        if (somePositive && someNegative) return true;  // the line clearly misses
        const bool hit = (s0 > scale && s1 > scale && s2 > scale) || (s0 < -scale && s1 < -scale && s2 < -scale);
        if (!hit) {
          result = RayResult::Ambiguous;  // the line grazes an edge or a vertex
          return false;
        }
        const Vec3 n = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
        const double denom = n.dot(d);
        const double height = n.dot(a);  // (distance of q to the plane) * |n|
        if (std::abs(height) <= 1e-10 * n.norm() * std::sqrt(a.squaredNorm() + b.squaredNorm() + c.squaredNorm())) {
          result = RayResult::Ambiguous;  // q lies on the triangle
          return false;
        }
        if (height / denom > 0.0) crossings += denom > 0.0 ? 1 : -1;
        return true;
      });
  return result;
}

}  // namespace

bool windingNumberByRay(const TriangleBvh& surface, const Vec3& q, int& winding) {
  for (const Vec3& d : kDirections) {
    int crossings = 0;
    if (castRay(surface, q, d, crossings) == RayResult::Ok) {
      winding = crossings;
      return true;
    }
  }
  winding = 0;
  return false;
}

}  // namespace cagedeform
