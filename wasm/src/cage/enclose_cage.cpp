#include "cage/enclose_cage.h"

#include <algorithm>

#include "cage/mesh_intersection.h"
#include "cage/triangle_intersection.h"
#include "cage/winding_number.h"

namespace cagedeform {
namespace {

constexpr int kHalvings = 6;        // then a violating vertex goes straight back to its voxel position
constexpr int kMaxIterations = 64;  // safety net; then the voxel cage is returned

Triangle3 corners(const std::vector<Vec3>& P, const std::array<int32_t, 3>& f) { return {{P[f[0]], P[f[1]], P[f[2]]}}; }

}  // namespace

bool degenerateTriangle(const Triangle3& t) {
  const Vec3 e0 = t.p[1] - t.p[0], e1 = t.p[2] - t.p[1], e2 = t.p[0] - t.p[2];
  const double longest = std::max({e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm()});
  return !(e0.cross(e1).squaredNorm() > 1e-14 * longest * longest);
}

Status encloseCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                   const std::vector<std::array<int32_t, 3>>& F, const std::vector<Vec3>& P0,
                   const std::vector<Vec3>& P1, std::vector<Vec3>& P, EncloseStats& stats, const Progress& progress,
                   const std::vector<int32_t>* partner) {
  const int n = static_cast<int>(P0.size());
  const int triangleCount = static_cast<int>(F.size());
  stats = EncloseStats();
  std::vector<double> t(n, 1.0);
  std::vector<int> halvings(n, 0);
  P = P1;
  // Vertex -> incident triangles (CSR).
  std::vector<int32_t> start(n + 1, 0), incident(3 * F.size());
  for (const auto& f : F)
    for (int32_t v : f) ++start[v + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  {
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (int32_t f = 0; f < triangleCount; ++f)
      for (int32_t v : F[f]) incident[fill[v]++] = f;
  }

  std::vector<int32_t> dirtyList(triangleCount);
  for (int32_t f = 0; f < triangleCount; ++f) dirtyList[f] = f;
  std::vector<char> dirty(triangleCount, 1), bad(n, 0);
  TriangleBvh cage;
  std::vector<Triangle3> tris(triangleCount);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    stats.iterations = iteration + 1;
    if (!progress.report(std::min(0.95, 0.1 * iteration))) return Status::Cancelled;
    for (int32_t f = 0; f < triangleCount; ++f) tris[f] = corners(P, F[f]);
    // Later passes move few vertices a little: refitting keeps the tree valid and is cheap.
    if (iteration == 0) {
      cage.build(tris);
    } else {
      cage.refit([&](int32_t f) { return tris[f]; });
    }
    std::fill(bad.begin(), bad.end(), 0);
    bool violated = false, stuck = false;
    const auto blame = [&](int32_t f) {
      violated = true;
      bool movable = false;
      for (int32_t v : F[f])
        if (t[v] > 0.0) {
          bad[v] = 1;
          movable = true;
        }
      if (!movable) stuck = true;
    };
    for (int32_t a : dirtyList) {
      const Triangle3& ta = tris[a];
      if (degenerateTriangle(ta) || triangleHitsMesh(mesh, ta, tolerance)) blame(a);
      const Aabb box = triangleBounds(ta).inflated(tolerance);
      cage.traverse([&](const Aabb& node) { return node.overlaps(box); },
                    [&](int32_t b, const Triangle3& tb) {
                      if (b == a || (dirty[b] && b < a) || !triangleBounds(tb).overlaps(box)) return true;
                      if (meshTrianglesIntersect(F[a].data(), ta, F[b].data(), tb, tolerance)) {
                        blame(a);
                        blame(b);
                      }
                      return true;
                    });
    }
    for (const Vec3& q : representatives) {
      int winding = 0;
      if (windingNumberByRay(cage, q, winding) && winding == 1) continue;
      // Some triangle swept over q: blame those whose path (hull of old and new corners) may contain it.
      for (int32_t f = 0; f < triangleCount; ++f) {
        Aabb swept = triangleBounds(tris[f]);
        for (int32_t v : F[f]) swept.extend(P0[v]);
        if (swept.inflated(tolerance).contains(q)) blame(f);
      }
    }
    if (!violated) break;
    if (stuck || iteration + 1 == kMaxIterations) {
      P = P0;  // cannot happen for a valid voxel cage; keep the guarantee anyway
      stats.fellBack = true;
      break;
    }
    if (partner)  // partners back off together
      for (int v = 0; v < n; ++v)
        if (bad[v] == 1 && (*partner)[v] >= 0 && !bad[(*partner)[v]]) bad[(*partner)[v]] = 2;
    std::fill(dirty.begin(), dirty.end(), 0);
    dirtyList.clear();
    for (int v = 0; v < n; ++v) {
      if (!bad[v]) continue;
      t[v] = ++halvings[v] >= kHalvings ? 0.0 : 0.5 * t[v];
      P[v] = P0[v] + t[v] * (P1[v] - P0[v]);
      for (int32_t k = start[v]; k < start[v + 1]; ++k)
        if (!dirty[incident[k]]) {
          dirty[incident[k]] = 1;
          dirtyList.push_back(incident[k]);
        }
    }
    std::sort(dirtyList.begin(), dirtyList.end());
  }
  for (int v = 0; v < n; ++v) stats.backtracked += stats.fellBack ? 1 : (t[v] < 1.0);
  return Status::Ok;
}

}  // namespace cagedeform
