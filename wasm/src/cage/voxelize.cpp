#include "cage/voxelize.h"

#include <algorithm>
#include <cmath>

#include "cage/triangle_box_overlap.h"

namespace cagedeform {
namespace {

int cellFloor(double x, const VoxelGrid& grid, int axis) {
  const double f = std::floor((x - grid.origin[axis]) / grid.cell);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(grid.dims[axis] - 1)));
}

}  // namespace

int64_t markFeatureVoxels(const std::vector<Vec3>& local, const std::vector<int32_t>& triangles, double inflation,
                          VoxelGrid& grid) {
  const Vec3 half = Vec3::Constant(0.5 * grid.cell + inflation);
  int64_t marked = 0;
  const auto markRange = [&](const Aabb& box, const Vec3& a, const Vec3& b, const Vec3& c) {
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = cellFloor(box.lo[k] - inflation, grid, k);
      hi[k] = cellFloor(box.hi[k] + inflation, grid, k);
    }
    if (lo[0] == hi[0] && lo[1] == hi[1] && lo[2] == hi[2]) {
      // The triangle lies inside one cell's box, so it overlaps that cell.
      uint8_t& s = grid.state[grid.index(lo[0], lo[1], lo[2])];
      marked += s != kFeature;
      s = kFeature;
      return;
    }
    const TriangleBoxTester tester(a, b, c);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          uint8_t& s = grid.state[grid.index(i, j, k)];
          if (s != kFeature && tester.overlaps(grid.corner(i, j, k) + Vec3::Constant(0.5 * grid.cell), half)) {
            s = kFeature;
            ++marked;
          }
        }
  };
  const int triangleCount = static_cast<int>(triangles.size() / 3);
  std::vector<char> used(local.size(), 0);
  for (int t = 0; t < triangleCount; ++t) {
    const Vec3& a = local[triangles[3 * t]];
    const Vec3& b = local[triangles[3 * t + 1]];
    const Vec3& c = local[triangles[3 * t + 2]];
    for (int k = 0; k < 3; ++k) used[triangles[3 * t + k]] = 1;
    Aabb box;
    box.extend(a);
    box.extend(b);
    box.extend(c);
    markRange(box, a, b, c);
  }
  // Vertices that belong to no triangle must be enclosed too.
  for (size_t v = 0; v < local.size(); ++v) {
    if (used[v]) continue;
    Aabb box;
    box.extend(local[v]);
    markRange(box, local[v], local[v], local[v]);
  }
  return marked;
}

}  // namespace cagedeform
