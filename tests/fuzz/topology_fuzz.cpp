// libFuzzer target: analyzeTopology on triangle soups decoded from the fuzzer's bytes, behind
// the same index validation as cd_analyze_topology (wasm/bindings/common_api.cpp).
//
// Layout: [mode] [scale] [#vertices] [#triangles] coordinates, indices, then a relabeling seed.
//   mode bits 0-1: coordinate encoding (fuzz_input.h), bit 2: raw int32 indices.
// Checks: counts within their bounds; boundary, non-manifold and inconsistent edges,
// degenerate triangles and components equal an independent map-based count; every count is
// unchanged by relabeling the vertices, reordering the triangles and rotating their corners;
// flipping every triangle keeps the counts and negates the volume exactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "common/mesh_topology.h"
#include "fuzz_input.h"

using cagedeform::TopologyReport;
using namespace cagedeform::fuzz;

namespace {

// The binding's checks: counts >= 0 and every index in range.
bool validIndices(const std::vector<int32_t>& F, int nV) {
  for (int32_t i : F)
    if (i < 0 || i >= nV) return false;
  return true;
}

TopologyReport analyze(const std::vector<double>& V, const std::vector<int32_t>& F) {
  return cagedeform::analyzeTopology(V.data(), static_cast<int>(V.size() / 3), F.data(),
                                     static_cast<int>(F.size() / 3));
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Edge counts by a map of undirected edges to their directed uses.
void oracle(const std::vector<int32_t>& F, const TopologyReport& r) {
  const int nT = static_cast<int>(F.size() / 3);
  std::map<std::pair<int32_t, int32_t>, std::vector<std::pair<int32_t, int>>> uses;  // edge -> (from, triangle)
  int degenerate = 0;
  for (int t = 0; t < nT; ++t) {
    const int32_t* f = &F[3 * t];
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++degenerate;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int32_t a = f[k], b = f[(k + 1) % 3];
      uses[{std::min(a, b), std::max(a, b)}].push_back({a, t});
    }
  }
  int boundary = 0, nonManifold = 0, inconsistent = 0;
  std::vector<int> parent(nT);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [edge, list] : uses) {
    boundary += list.size() == 1;
    nonManifold += list.size() >= 3;
    inconsistent += list.size() == 2 && list[0].first == list[1].first;
    for (const auto& use : list) {
      const int a = findRoot(parent, use.second), b = findRoot(parent, list[0].second);
      if (a != b) parent[a] = b;
    }
  }
  int components = 0;
  for (int t = 0; t < nT; ++t) {
    const int32_t* f = &F[3 * t];
    if (f[0] != f[1] && f[1] != f[2] && f[0] != f[2]) components += findRoot(parent, t) == t;
  }
  require(r.boundaryEdges == boundary, "boundary edges differ from the oracle", r.boundaryEdges);
  require(r.nonManifoldEdges == nonManifold, "non-manifold edges differ from the oracle", r.nonManifoldEdges);
  require(r.inconsistentEdges == inconsistent, "inconsistent edges differ from the oracle", r.inconsistentEdges);
  require(r.degenerateTriangles == degenerate, "degenerate triangles differ from the oracle", r.degenerateTriangles);
  require(r.components == components, "components differ from the oracle", r.components);
}

void sameCounts(const TopologyReport& a, const TopologyReport& b, const char* what) {
  require(a.boundaryEdges == b.boundaryEdges && a.nonManifoldEdges == b.nonManifoldEdges &&
              a.inconsistentEdges == b.inconsistentEdges && a.nonManifoldVertices == b.nonManifoldVertices &&
              a.degenerateTriangles == b.degenerateTriangles && a.components == b.components,
          what);
}

// Σ |a · (b × c)| / 6 over the non-degenerate triangles: the scale of the volume's rounding.
double absoluteVolumeSum(const std::vector<double>& V, const std::vector<int32_t>& F) {
  double sum = 0;
  for (size_t t = 0; t < F.size(); t += 3) {
    const int32_t i = F[t], j = F[t + 1], k = F[t + 2];
    if (i == j || j == k || i == k) continue;
    const double *a = &V[3 * i], *b = &V[3 * j], *c = &V[3 * k];
    sum += (std::fabs(a[0] * b[1] * c[2]) + std::fabs(a[0] * b[2] * c[1]) + std::fabs(a[1] * b[0] * c[2]) +
            std::fabs(a[1] * b[2] * c[0]) + std::fabs(a[2] * b[0] * c[1]) + std::fabs(a[2] * b[1] * c[0])) / 6.0;
  }
  return sum;
}

// A permutation of [0, n) from a small seed (deterministic, so crashes reproduce).
std::vector<int32_t> permutation(int n, uint32_t seed) {
  std::vector<int32_t> p(n);
  std::iota(p.begin(), p.end(), 0);
  for (int i = n - 1; i > 0; --i) {
    seed = seed * 1664525u + 1013904223u;
    std::swap(p[i], p[(seed >> 8) % static_cast<uint32_t>(i + 1)]);
  }
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  const uint8_t mode = in.byte();
  const double scale = decodeScale(in.byte());
  const int encoding = std::min(mode & 3, 2);
  const int nV = in.byte() % 65, nT = in.byte() % 129;
  std::vector<double> V;
  std::vector<int32_t> F;
  for (int i = 0; i < 3 * nV; ++i) V.push_back(in.coordinate(encoding, scale));
  for (int i = 0; i < 3 * nT; ++i) F.push_back(in.index((mode >> 2) & 1 ? 0 : 1, nV));
  if (!validIndices(F, nV)) return 0;  // the binding returns InvalidArgument here
  const uint32_t seed = static_cast<uint32_t>(in.int32());

  const TopologyReport r = analyze(V, F);
  require(r.boundaryEdges >= 0 && r.nonManifoldEdges >= 0 && r.inconsistentEdges >= 0, "negative edge count");
  require(r.boundaryEdges + r.nonManifoldEdges + r.inconsistentEdges <= 3 * nT, "more edges than corners");
  require(r.nonManifoldVertices >= 0 && r.nonManifoldVertices <= nV, "non-manifold vertices out of range");
  require(r.degenerateTriangles >= 0 && r.degenerateTriangles <= nT, "degenerate triangles out of range");
  require(r.components >= 0 && r.components <= nT - r.degenerateTriangles, "components out of range", r.components);
  require(r.components > 0 || r.degenerateTriangles == nT, "triangles but no component");
  oracle(F, r);

  // Relabel vertices, shuffle triangles, rotate each triangle's corners (orientation kept).
  const std::vector<int32_t> label = permutation(nV, seed), order = permutation(nT, seed ^ 0x9e3779b9u);
  std::vector<double> V2(V.size());
  for (int v = 0; v < nV; ++v)
    for (int k = 0; k < 3; ++k) V2[3 * label[v] + k] = V[3 * v + k];
  std::vector<int32_t> F2;
  for (int t = 0; t < nT; ++t) {
    const int32_t* f = &F[3 * order[t]];
    const int r0 = (seed >> (t % 24)) % 3;
    for (int k = 0; k < 3; ++k) F2.push_back(label[f[(r0 + k) % 3]]);
  }
  const TopologyReport r2 = analyze(V2, F2);
  sameCounts(r, r2, "counts change under relabeling");
  // Corner rotation and summation order change the rounding only: bounded by the sum of |terms|.
  bool moderate = true;  // else products of coordinates may overflow (and NaN is allowed)
  for (double x : V) moderate = moderate && std::fabs(x) < 1e90;
  if (moderate) {
    const double absSum = absoluteVolumeSum(V, F);
    require(std::fabs(r2.signedVolume - r.signedVolume) <= 1e-12 * absSum + 1e-300, "volume changes under relabeling",
            r2.signedVolume - r.signedVolume);
  }

  // Flip every triangle: same counts, volume exactly negated (each term is).
  std::vector<int32_t> F3 = F;
  for (int t = 0; t < nT; ++t) std::swap(F3[3 * t + 1], F3[3 * t + 2]);
  const TopologyReport r3 = analyze(V, F3);
  sameCounts(r, r3, "counts change under flipping");
  if (!std::isnan(r.signedVolume)) require(r3.signedVolume == -r.signedVolume, "flipped volume not negated", r3.signedVolume);
  return 0;
}
