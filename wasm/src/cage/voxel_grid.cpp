#include "cage/voxel_grid.h"

#include <algorithm>
#include <cmath>

namespace cagedeform {

VoxelGrid makeVoxelGrid(const Aabb& bounds, int cells, double marginFraction, int padding) {
  VoxelGrid grid;
  const Vec3 extent = (bounds.hi - bounds.lo).cwiseMax(0.0);
  double longest = extent.maxCoeff();
  if (!(longest > 0.0)) longest = 1.0;  // a single point: any cell size works
  const double margin = marginFraction * longest;
  cells = std::max(cells, 1);
  grid.cell = (longest + 2.0 * margin) / cells;
  const Vec3 center = bounds.center();
  Vec3 lo;
  for (int k = 0; k < 3; ++k) {
    const int inner = std::max(2, static_cast<int>(std::ceil((extent[k] + 2.0 * margin) / grid.cell - 1e-9)));
    grid.dims[k] = inner + 2 * padding;
    lo[k] = center[k] - (0.5 * inner + padding) * grid.cell;
  }
  grid.origin = lo;
  grid.state.assign(static_cast<size_t>(grid.cellCount()), kEmpty);
  return grid;
}

}  // namespace cagedeform
