#include "cage/surface_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cage/point_triangle_distance.h"

namespace cagedeform {
namespace {

constexpr int kMaxDepth = 24;

struct Sample {
  Vec3 p;
  double d;        // distance to the target surface
  Triangle3 near;  // a target triangle at that distance
};

struct Piece {
  Sample s[3];
  int depth;
};

// Every point of the piece is within this distance of the target.
double upperBound(const Piece& t) {
  double bound = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double reach = std::max((t.s[i].p - t.s[(i + 1) % 3].p).norm(), (t.s[i].p - t.s[(i + 2) % 3].p).norm());
    bound = std::min(bound, t.s[i].d + reach);
  }
  for (int j = 0; j < 3; ++j) {
    double worst = t.s[j].d;
    for (int i = 0; i < 3 && worst < bound; ++i)
      if (i != j) worst = std::max(worst, std::sqrt(pointTriangleSquaredDistance(t.s[i].p, t.s[j].near)));
    bound = std::min(bound, worst);
  }
  return bound;
}

}  // namespace

double directedSurfaceDistance(const std::vector<Triangle3>& from, const TriangleBvh& to, double tolerance) {
  double best = 0.0;
  const auto sample = [&](const Vec3& q) {
    Sample s{q, 0.0, {}};
    s.d = std::sqrt(to.squaredDistance(q, s.near));
    best = std::max(best, s.d);
    return s;
  };
  // Corners first, so the bound prunes most triangles before any split. The corner samples
  // are not kept (a Piece is ~320 bytes: 640 MB for a 2M-triangle mesh); each root measures
  // its corners again, which finds the same values, so the result is as if they were kept.
  for (const Triangle3& t : from)
    for (int k = 0; k < 3; ++k) best = std::max(best, std::sqrt(to.squaredDistance(t.p[k])));
  std::vector<Piece> stack;
  for (const Triangle3& triangle : from) {
    Piece root;
    for (int k = 0; k < 3; ++k) root.s[k] = sample(triangle.p[k]);
    root.depth = 0;
    stack.push_back(root);
    while (!stack.empty()) {
      const Piece t = stack.back();
      stack.pop_back();
      if (upperBound(t) <= best + tolerance || t.depth >= kMaxDepth) continue;
      Sample m[3];
      for (int k = 0; k < 3; ++k) m[k] = sample(0.5 * (t.s[k].p + t.s[(k + 1) % 3].p));  // midpoint of edge k -> k+1
      const int depth = t.depth + 1;
      stack.push_back({{t.s[0], m[0], m[2]}, depth});
      stack.push_back({{m[0], t.s[1], m[1]}, depth});
      stack.push_back({{m[2], m[1], t.s[2]}, depth});
      stack.push_back({{m[0], m[1], m[2]}, depth});
    }
  }
  return best;
}

}  // namespace cagedeform
