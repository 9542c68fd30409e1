#include "cage/mirror_symmetry.h"

#include <algorithm>
#include <limits>

namespace cagedeform {

void mirroredUnion(const std::vector<Vec3>& V, const std::vector<int32_t>& T, int axis, std::vector<Vec3>& outV,
                   std::vector<int32_t>& outT) {
  const int32_t n = static_cast<int32_t>(V.size());
  outV = V;
  for (Vec3 p : V) {
    p[axis] = -p[axis];
    outV.push_back(p);
  }
  outT = T;
  for (size_t f = 0; f + 2 < T.size(); f += 3) {
    outT.push_back(T[f] + n);
    outT.push_back(T[f + 2] + n);
    outT.push_back(T[f + 1] + n);
  }
}

void alignGridToMirror(VoxelGrid& grid, int axis) {
  if (grid.dims[axis] % 2 == 0) return;
  grid.dims[axis] += 1;
  grid.origin[axis] -= 0.5 * grid.cell;
  grid.state.assign(static_cast<size_t>(grid.cellCount()), kEmpty);
}

int64_t symmetrizeVoxels(VoxelGrid& grid, int axis) {
  int64_t changed = 0;
  const int d = grid.dims[axis];
  int c[3];
  for (c[2] = 0; c[2] < grid.dims[2]; ++c[2])
    for (c[1] = 0; c[1] < grid.dims[1]; ++c[1])
      for (c[0] = 0; c[0] < grid.dims[0]; ++c[0]) {
        if (2 * c[axis] >= d) continue;  // each pair once, from the lower half
        int m[3] = {c[0], c[1], c[2]};
        m[axis] = d - 1 - c[axis];
        uint8_t& a = grid.state[grid.index(c[0], c[1], c[2])];
        uint8_t& b = grid.state[grid.index(m[0], m[1], m[2])];
        const bool solidA = a == kFeature || a == kFilled, solidB = b == kFeature || b == kFilled;
        if (solidA == solidB) continue;
        const uint8_t s = (a == kFeature || b == kFeature) ? kFeature : kFilled;
        (solidA ? b : a) = s;
        ++changed;
      }
  return changed;
}

void symmetrizePositions(const MirrorPairs& mirror, std::vector<Vec3>& P) {
  if (!mirror.active()) return;
  const int a = mirror.axis;
  for (int32_t v = 0; v < static_cast<int32_t>(P.size()); ++v) {
    const int32_t w = mirror.partner[v];
    if (w == v) {
      P[v][a] = 0.0;
    } else if (w > v) {
      const Vec3 mean = 0.5 * (P[v] + mirror.reflect(P[w]));
      P[v] = mean;
      P[w] = mirror.reflect(mean);
    }
  }
}

double mirrorPairedFraction(const std::vector<Vec3>& V, int axis, double centre, double tolerance) {
  if (V.empty()) return 0.0;
  size_t paired = 0;
  for (const Vec3& p : V) {
    Vec3 r = p;
    r[axis] = 2.0 * centre - r[axis];
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& q : V) best = std::min(best, (q - r).squaredNorm());
    paired += best <= tolerance * tolerance;
  }
  return static_cast<double>(paired) / static_cast<double>(V.size());
}

}  // namespace cagedeform
