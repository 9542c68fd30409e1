#include "common/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace cagedeform {
namespace {

struct DirectedEdge {
  int32_t from, to, triangle;
  int64_t key() const {
    const int32_t lo = std::min(from, to), hi = std::max(from, to);
    return (static_cast<int64_t>(lo) << 32) | static_cast<uint32_t>(hi);
  }
};

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// A vertex is manifold when the triangles around it, linked through shared edges that
// contain it, form one connected fan.
int countNonManifoldVertices(const int32_t* triangles, int triangleCount, int vertexCount) {
  std::vector<std::vector<int>> fan(vertexCount);
  for (int t = 0; t < triangleCount; ++t)
    for (int k = 0; k < 3; ++k) fan[triangles[3 * t + k]].push_back(t);
  int bad = 0;
  std::vector<int> parent;
  for (int v = 0; v < vertexCount; ++v) {
    const auto& around = fan[v];
    if (around.size() < 2) continue;
    parent.resize(around.size());
    std::iota(parent.begin(), parent.end(), 0);
    // Link fan triangles that share an edge (v, w).
    std::vector<std::pair<int32_t, int>> others;  // (other vertex, fan slot)
    for (size_t i = 0; i < around.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const int32_t w = triangles[3 * around[i] + k];
        if (w != v) others.emplace_back(w, static_cast<int>(i));
      }
    std::sort(others.begin(), others.end());
    for (size_t i = 1; i < others.size(); ++i)
      if (others[i].first == others[i - 1].first) {
        const int a = findRoot(parent, others[i].second), b = findRoot(parent, others[i - 1].second);
        if (a != b) parent[a] = b;
      }
    int roots = 0;
    for (size_t i = 0; i < around.size(); ++i) roots += findRoot(parent, static_cast<int>(i)) == static_cast<int>(i);
    if (roots > 1) ++bad;
  }
  return bad;
}

}  // namespace

int TopologyReport::volumeSign() const {
  if (!(std::abs(relativeVolume) > kFlatTolerance)) return 0;
  return relativeVolume > 0 ? 1 : -1;
}

TopologyReport analyzeTopology(const double* vertices, int vertexCount, const int32_t* triangles,
                               int triangleCount) {
  TopologyReport report;
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = std::numeric_limits<double>::infinity(), hi[k] = -lo[k];
  for (int v = 0; v < vertexCount; ++v)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], vertices[3 * v + k]), hi[k] = std::max(hi[k], vertices[3 * v + k]);
  // hypot of halves, so a box near the largest double does not overflow.
  if (vertexCount > 0) report.diagonal = 2 * std::hypot((hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, (hi[2] - lo[2]) / 2);
  const double d = report.diagonal;
  const double centre[3] = {lo[0] / 2 + hi[0] / 2, lo[1] / 2 + hi[1] / 2, lo[2] / 2 + hi[2] / 2};
  // Position of vertex v, centred and divided by the diagonal.
  const auto unit = [&](int32_t v, double out[3]) {
    for (int k = 0; k < 3; ++k) out[k] = (vertices[3 * v + k] - centre[k]) / d;
  };
  std::vector<char> used(static_cast<size_t>(vertexCount), 0);
  std::vector<DirectedEdge> edges;
  edges.reserve(static_cast<size_t>(triangleCount) * 3);
  for (int t = 0; t < triangleCount; ++t) {
    const int32_t* f = triangles + 3 * t;
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
      ++report.degenerateTriangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) edges.push_back({f[k], f[(k + 1) % 3], t});
    const double* a = vertices + 3 * f[0];
    const double* b = vertices + 3 * f[1];
    const double* c = vertices + 3 * f[2];
    double p[3], q[3], r[3];
    unit(f[0], p), unit(f[1], q), unit(f[2], r);
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    if (!(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) > kFlatTolerance)) ++report.zeroAreaTriangles;
    report.relativeVolume += (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]) / 6.0;
    // a · (b × c) / 6 summed over faces is the enclosed volume.
    report.signedVolume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                            a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
  }
  std::sort(edges.begin(), edges.end(), [](const DirectedEdge& x, const DirectedEdge& y) {
    return x.key() != y.key() ? x.key() < y.key() : x.from < y.from;
  });

  std::vector<int> parent(triangleCount);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key() == edges[i].key()) ++j;
    const size_t uses = j - i;
    if (uses == 1) ++report.boundaryEdges;
    if (uses >= 3) ++report.nonManifoldEdges;
    if (uses == 2 && edges[i].from == edges[i + 1].from) ++report.inconsistentEdges;
    // Every other use of the edge joins the first one's component. (Over iterators: with an
    // index, g++ -O3 could not bound k and warned -Waggressive-loop-optimizations.)
    const auto first = edges.begin() + static_cast<std::ptrdiff_t>(i);
    for (auto other = first + 1; other != edges.begin() + static_cast<std::ptrdiff_t>(j); ++other) {
      const int a = findRoot(parent, other->triangle), b = findRoot(parent, first->triangle);
      if (a != b) parent[a] = b;
    }
    i = j;
  }
  for (int t = 0; t < triangleCount; ++t) {
    const int32_t* f = triangles + 3 * t;
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) continue;
    report.components += findRoot(parent, t) == t;
  }
  report.nonManifoldVertices = countNonManifoldVertices(triangles, triangleCount, vertexCount);
  // A vertex of a triangle with a repeated index counts as used too (it is in a face).
  for (int t = 0; t < triangleCount; ++t)
    for (int k = 0; k < 3; ++k) used[triangles[3 * t + k]] = 1;
  report.unusedVertices = static_cast<int>(std::count(used.begin(), used.end(), 0));
  return report;
}

}  // namespace cagedeform
