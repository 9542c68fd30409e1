#include "cage/redistribute_cage.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "cage/flip_cage.h"
#include "cage/simplify_cage.h"

namespace cagedeform {
namespace {

constexpr int kRings = 1;  // rings of neighbours around the edited vertices that shrink-wrap

// Every directed edge of F: (min end, max end, triangle), sorted; a closed manifold has each
// undirected edge twice.
struct EdgeSide {
  int32_t lo, hi, f;
  bool operator<(const EdgeSide& o) const { return std::tie(lo, hi, f) < std::tie(o.lo, o.hi, o.f); }
};

std::vector<EdgeSide> edgeSides(const std::vector<std::array<int32_t, 3>>& F) {
  std::vector<EdgeSide> sides;
  sides.reserve(3 * F.size());
  for (int32_t f = 0; f < static_cast<int32_t>(F.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int32_t a = F[f][k], b = F[f][(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), f});
    }
  std::sort(sides.begin(), sides.end());
  return sides;
}

double area(const std::vector<Vec3>& V, const std::array<int32_t, 3>& t) {
  return 0.5 * (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]).norm();
}

// Triangle (a, b, c) of slot f with its edge {x, y} split at m: (.., m, ..) in f, the rest appended.
void splitTriangle(int32_t f, int32_t x, int32_t y, int32_t m, std::vector<std::array<int32_t, 3>>& F) {
  const std::array<int32_t, 3> t = F[f];
  for (int k = 0; k < 3; ++k) {
    const int32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
    if ((a == x && b == y) || (a == y && b == x)) {
      F[f] = {a, m, c};
      F.push_back({m, b, c});
      return;
    }
  }
}

double volumeOf(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F) {
  double sum = 0.0;
  for (const auto& t : F) sum += V[t[0]].dot(V[t[1]].cross(V[t[2]]));
  return sum / 6.0;
}

// Sorted distinct neighbours of each vertex.
std::vector<std::vector<int32_t>> neighbours(int n, const std::vector<std::array<int32_t, 3>>& F) {
  std::vector<std::vector<int32_t>> ring(n);
  for (const auto& t : F)
    for (int k = 0; k < 3; ++k) ring[t[k]].push_back(t[(k + 1) % 3]);
  for (auto& r : ring) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  return ring;
}

// `mask` grown by `rings` rings of neighbours.
void grow(std::vector<uint8_t>& mask, const std::vector<std::array<int32_t, 3>>& F, int rings) {
  const std::vector<std::vector<int32_t>> ring = neighbours(static_cast<int>(mask.size()), F);
  for (int r = 0; r < rings; ++r) {
    std::vector<uint8_t> next = mask;
    for (size_t v = 0; v < mask.size(); ++v)
      if (mask[v])
        for (int32_t w : ring[v]) next[w] = 1;
    mask = std::move(next);
  }
}

// A vertex's position with those of its neighbours: equal for a vertex and its star unchanged.
using Signature = std::vector<double>;
std::vector<Signature> signatures(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F) {
  const std::vector<std::vector<int32_t>> ring = neighbours(static_cast<int>(V.size()), F);
  std::vector<Signature> out(V.size());
  for (size_t v = 0; v < V.size(); ++v) {
    out[v] = {V[v].x(), V[v].y(), V[v].z()};
    for (int32_t w : ring[v]) out[v].insert(out[v].end(), {V[w].x(), V[w].y(), V[w].z()});
  }
  return out;
}

// Vertices of (V, F) whose position or neighbours are not those of any vertex in `before`.
std::vector<uint8_t> changedSince(std::vector<Signature> before, const std::vector<Vec3>& V,
                                  const std::vector<std::array<int32_t, 3>>& F) {
  std::sort(before.begin(), before.end());
  const std::vector<Signature> now = signatures(V, F);
  std::vector<uint8_t> changed(V.size(), 0);
  for (size_t v = 0; v < V.size(); ++v) changed[v] = !std::binary_search(before.begin(), before.end(), now[v]);
  return changed;
}

// Shrink-wraps only the vertices of `mask` (an empty mask moves nothing).
Status tightenWhere(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    TightenOptions options, const std::vector<uint8_t>& mask, std::vector<Vec3>& V,
                    std::vector<std::array<int32_t, 3>>& F, const Progress& progress) {
  options.movable = &mask;
  TightenStats stats;
  return tightenCage(mesh, representatives, tolerance, options, V, F, stats, progress);
}

// Steps 1-2: splits up to `count` edges and shrink-wraps and flips near them (the new
// vertices and kRings rings around them). @param[out] splits  edges split
Status splitWhereTheGapIsLargest(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance, int count,
                      const RedistributeOptions& options, std::vector<Vec3>& P, std::vector<std::array<int32_t, 3>>& T,
                      int& splits, const Progress& part) {
  splits = 0;
  const size_t before = P.size();
  const std::vector<std::array<int32_t, 2>> edges = edgesWithLargestGap(mesh, P, T, count);
  if (edges.empty() || !splitEdgesAtMidpoints(edges, P, T)) return Status::Ok;
  splits = static_cast<int>(edges.size());
  // Only the new vertices and what is near them move.
  std::vector<uint8_t> mask(P.size(), 0);
  std::fill(mask.begin() + static_cast<std::ptrdiff_t>(before), mask.end(), 1);
  grow(mask, T, kRings);
  FlipStats flips;
  Status status = tightenWhere(mesh, representatives, tolerance, options.tighten, mask, P, T, part.part(0.0, 0.5));
  if (status == Status::Ok)
    status = flipToShrink(mesh, representatives, tolerance, options.flipMinQuality, 4, P, T, flips, part.part(0.5, 0.7), &mask);
  if (status == Status::Ok)
    status = tightenWhere(mesh, representatives, tolerance, options.tighten, mask, P, T, part.part(0.7, 1.0));
  return status;
}

}  // namespace

bool splitEdgesAtMidpoints(const std::vector<std::array<int32_t, 2>>& edges, std::vector<Vec3>& V,
                           std::vector<std::array<int32_t, 3>>& F) {
  const std::vector<EdgeSide> sides = edgeSides(F);
  std::vector<std::array<int32_t, 2>> faces(edges.size());
  std::vector<char> used(F.size(), 0);
  for (size_t e = 0; e < edges.size(); ++e) {
    const int32_t lo = std::min(edges[e][0], edges[e][1]), hi = std::max(edges[e][0], edges[e][1]);
    const auto first = std::lower_bound(sides.begin(), sides.end(), EdgeSide{lo, hi, -1});
    if (first + 1 >= sides.end() || first->lo != lo || first->hi != hi || (first + 1)->lo != lo ||
        (first + 1)->hi != hi || (first + 2 < sides.end() && (first + 2)->lo == lo && (first + 2)->hi == hi))
      return false;
    faces[e] = {first->f, (first + 1)->f};
    for (int32_t f : faces[e]) {
      if (used[f]) return false;
      used[f] = 1;
    }
  }
  for (size_t e = 0; e < edges.size(); ++e) {
    const int32_t a = edges[e][0], b = edges[e][1], m = static_cast<int32_t>(V.size());
    V.push_back(0.5 * (V[a] + V[b]));
    for (int32_t f : faces[e]) splitTriangle(f, a, b, m, F);
  }
  return true;
}

std::vector<std::array<int32_t, 2>> edgesWithLargestGap(const TriangleBvh& mesh, const std::vector<Vec3>& V,
                                                        const std::vector<std::array<int32_t, 3>>& F, int count) {
  const std::vector<EdgeSide> sides = edgeSides(F);
  struct Rated {
    double gap;
    int32_t lo, hi, f0, f1;
  };
  std::vector<Rated> rated;
  for (size_t i = 0; i + 1 < sides.size(); ++i) {
    const EdgeSide &s = sides[i], &t = sides[i + 1];
    if (s.lo != t.lo || s.hi != t.hi) continue;
    const double distance = std::sqrt(mesh.squaredDistance(0.5 * (V[s.lo] + V[s.hi])));
    rated.push_back({distance * (area(V, F[s.f]) + area(V, F[t.f])), s.lo, s.hi, s.f, t.f});
    ++i;
  }
  std::sort(rated.begin(), rated.end(), [](const Rated& x, const Rated& y) {
    return x.gap != y.gap ? x.gap > y.gap : std::tie(x.lo, x.hi) < std::tie(y.lo, y.hi);
  });
  std::vector<char> used(F.size(), 0);
  std::vector<std::array<int32_t, 2>> chosen;
  for (const Rated& r : rated) {
    if (static_cast<int>(chosen.size()) >= count) break;
    if (used[r.f0] || used[r.f1]) continue;
    used[r.f0] = used[r.f1] = 1;
    chosen.push_back({r.lo, r.hi});
  }
  return chosen;
}

Status redistributeFaces(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                         int targetFaces, const RedistributeOptions& options, std::vector<Vec3>& V,
                         std::vector<std::array<int32_t, 3>>& F, RedistributeStats& stats, const Progress& progress) {
  stats = RedistributeStats();
  if (options.tighten.movable) return Status::InvalidArgument;
  const int count = std::max(1, static_cast<int>(std::lround(options.splitFraction * targetFaces)));
  double volume = volumeOf(V, F);
  for (int round = 0; round < options.rounds; ++round) {
    const Progress part = progress.part(static_cast<double>(round) / options.rounds,
                                        static_cast<double>(round + 1) / options.rounds);
    std::vector<Vec3> P = V;
    std::vector<std::array<int32_t, 3>> T = F;
    int splits = 0;
    Status status = splitWhereTheGapIsLargest(mesh, representatives, tolerance, count, options, P, T, splits, part.part(0.0, 0.6));
    if (splits == 0) break;
    SimplifyStats simplify;
    const std::vector<Signature> beforeCollapses = status == Status::Ok ? signatures(P, T) : std::vector<Signature>();
    if (status == Status::Ok)
      status = simplifyCage(mesh, representatives, tolerance, targetFaces, P, T, simplify, part.part(0.6, 0.7));
    if (status == Status::Ok) {
      std::vector<uint8_t> mask = changedSince(beforeCollapses, P, T);
      grow(mask, T, kRings);
      status = tightenWhere(mesh, representatives, tolerance, options.tighten, mask, P, T, part.part(0.7, 1.0));
    }
    if (status != Status::Ok) return status;
    const double after = volumeOf(P, T);
    if (static_cast<int>(T.size()) > targetFaces || !(after < volume)) break;
    volume = after;
    V = std::move(P);
    F = std::move(T);
    ++stats.rounds;
    stats.splits += splits;
  }
  return Status::Ok;
}

}  // namespace cagedeform
