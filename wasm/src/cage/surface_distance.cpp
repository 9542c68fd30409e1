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

// Every point of the piece is within this distance of the target. Stops at the first bound
// within `enough` (no piece below it is split, so its exact value does not matter): the
// Lipschitz bound alone settles most pieces of a fine mesh, without a distance to a triangle.
double upperBound(const Piece& t, double enough) {
  double bound = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double reach = std::max((t.s[i].p - t.s[(i + 1) % 3].p).norm(), (t.s[i].p - t.s[(i + 2) % 3].p).norm());
    bound = std::min(bound, t.s[i].d + reach);
  }
  if (bound <= enough) return bound;
  for (int j = 0; j < 3; ++j) {
    double worst = t.s[j].d;
    for (int i = 0; i < 3 && worst < bound; ++i)
      if (i != j) worst = std::max(worst, std::sqrt(pointTriangleSquaredDistance(t.s[i].p, t.s[j].near)));
    bound = std::min(bound, worst);
  }
  return bound;
}

// Measures q against the target, raising `best`.
Sample measure(const Vec3& q, const TriangleBvh& to, double& best) {
  Sample s{q, 0.0, {}};
  s.d = std::sqrt(to.squaredDistance(q, s.near));
  best = std::max(best, s.d);
  return s;
}

// Splits `root` (and its pieces, depth first in a fixed order) until every piece's bound is
// within the tolerance of `best`, raising `best` with the midpoints measured.
void refine(const Piece& root, const TriangleBvh& to, double tolerance, double& best, std::vector<Piece>& stack) {
  stack.push_back(root);
  while (!stack.empty()) {
    const Piece t = stack.back();
    stack.pop_back();
    if (upperBound(t, best + tolerance) <= best + tolerance || t.depth >= kMaxDepth) continue;
    Sample m[3];
    for (int k = 0; k < 3; ++k) m[k] = measure(0.5 * (t.s[k].p + t.s[(k + 1) % 3].p), to, best);  // midpoint of edge k -> k+1
    const int depth = t.depth + 1;
    stack.push_back({{t.s[0], m[0], m[2]}, depth});
    stack.push_back({{m[0], t.s[1], m[1]}, depth});
    stack.push_back({{m[2], m[1], t.s[2]}, depth});
    stack.push_back({{m[0], m[1], m[2]}, depth});
  }
}

}  // namespace

double directedSurfaceDistance(const std::vector<Triangle3>& from, const TriangleBvh& to, double tolerance) {
  double best = 0.0;
  // Corners first, so the bound prunes most triangles before any split. The corner samples
  // are not kept (a Piece is ~320 bytes: 640 MB for a 2M-triangle mesh); each root measures
  // its corners again, which finds the same values, so the result is as if they were kept.
  for (const Triangle3& t : from)
    for (int k = 0; k < 3; ++k) best = std::max(best, std::sqrt(to.squaredDistance(t.p[k])));
  std::vector<Piece> stack;
  for (const Triangle3& triangle : from) {
    Piece root;
    for (int k = 0; k < 3; ++k) root.s[k] = measure(triangle.p[k], to, best);
    root.depth = 0;
    refine(root, to, tolerance, best, stack);
  }
  return best;
}

double directedSurfaceDistance(const std::vector<Vec3>& points, const std::vector<int32_t>& triangles,
                               const std::vector<int32_t>& order, const TriangleBvh& to, double tolerance) {
  // Each used point is measured once (a mesh vertex is a corner of ~6 triangles), keeping its
  // distance and nearest target slot: 12 bytes a point instead of a ~100-byte sample.
  //
  // Most points need no exact distance. A point whose search finds a target triangle within
  // e = min(best, best + tolerance − reach) (reach: its longest edge) cannot raise the maximum,
  // and every piece with it as a corner passes refine's first (Lipschitz) bound whether its
  // distance is that triangle's or the exact one: d + reach ≤ u + reach ≤ best + tolerance. So
  // the search stops there (nearestWithin), the point keeps u and that triangle, and refine
  // makes the same decisions and measurements as with every distance exact: the same result
  // bit for bit. A strided first pass raises `best` early so that most searches stop soon.
  std::vector<double> distance(points.size(), -1.0), reach(points.size(), 0.0);
  std::vector<int32_t> nearest(points.size(), -1);
  for (size_t i = 0; i < triangles.size(); i += 3)
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = points[triangles[i + c]];
      const double r = std::max((p - points[triangles[i + (c + 1) % 3]]).norm(), (p - points[triangles[i + (c + 2) % 3]]).norm());
      reach[triangles[i + c]] = std::max(reach[triangles[i + c]], r);
    }
  double best = 0.0;
  const auto measureExactly = [&](int32_t v) {
    distance[v] = std::sqrt(to.nearestSlot(points[v], nearest[v]));
    best = std::max(best, distance[v]);
  };
  constexpr size_t kStride = 61;  // corners of every 61st triangle (a prime: no alignment with grid meshes)
  for (size_t i = 0; i < triangles.size(); i += 3 * kStride)
    for (int c = 0; c < 3; ++c)
      if (distance[triangles[i + c]] < 0.0) measureExactly(triangles[i + c]);
  // The triangle that settled the previous point is tried first: neighbouring vertices come one
  // after another in the triangle list, and one distance then usually settles the point.
  int32_t last = -1;
  const auto settles = [&](double u, int32_t v) { return u <= best && u + reach[v] <= best + tolerance; };
  for (const int32_t v : triangles) {
    if (distance[v] >= 0.0) continue;
    if (last >= 0) {
      const double u = std::sqrt(pointTriangleSquaredDistance(points[v], to.triangles()[last]));
      if (settles(u, v)) {
        distance[v] = u, nearest[v] = last;
        continue;
      }
    }
    const double enough = std::min(best, best + tolerance - reach[v]);
    bool settled = false;
    if (enough > 0.0) {
      const double u = std::sqrt(to.nearestWithin(points[v], enough * enough, nearest[v], settled));
      // The condition refine relies on, as it computes it (rounding in the squares or in
      // `enough` may miss it by an ulp: then the point is measured exactly).
      if (settled && settles(u, v)) {
        distance[v] = u, last = nearest[v];
        continue;
      }
    }
    measureExactly(v);
    last = nearest[v];
  }
  std::vector<Piece> stack;
  const size_t count = triangles.size() / 3;
  for (size_t k = 0; k < count; ++k) {
    const size_t f = order.empty() ? k : static_cast<size_t>(order[k]);
    Piece root;
    for (int c = 0; c < 3; ++c) {
      const int32_t v = triangles[3 * f + c];
      root.s[c] = {points[v], distance[v], nearest[v] >= 0 ? to.triangles()[nearest[v]] : Triangle3{}};
    }
    root.depth = 0;
    refine(root, to, tolerance, best, stack);
  }
  return best;
}

}  // namespace cagedeform
