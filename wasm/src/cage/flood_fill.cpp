#include "cage/flood_fill.h"

#include <vector>

namespace cagedeform {

int64_t floodFillOuter(VoxelGrid& grid) {
  const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  for (uint8_t& s : grid.state)
    if (s == kOuter) s = kEmpty;
  std::vector<int64_t> queue;
  queue.reserve(static_cast<size_t>(2 * (nx * ny + ny * nz + nx * nz)));
  const auto seed = [&](int i, int j, int k) {
    uint8_t& s = grid.state[grid.index(i, j, k)];
    if (s == kEmpty) {
      s = kOuter;
      queue.push_back(grid.index(i, j, k));
    }
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) seed(i, j, k);
  const int64_t strideY = nx, strideZ = static_cast<int64_t>(nx) * ny;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int64_t c = queue[head];
    const int i = static_cast<int>(c % nx), j = static_cast<int>((c / nx) % ny), k = static_cast<int>(c / strideZ);
    const auto visit = [&](int64_t n) {
      if (grid.state[n] == kEmpty) {
        grid.state[n] = kOuter;
        queue.push_back(n);
      }
    };
    if (i > 0) visit(c - 1);
    if (i < nx - 1) visit(c + 1);
    if (j > 0) visit(c - strideY);
    if (j < ny - 1) visit(c + strideY);
    if (k > 0) visit(c - strideZ);
    if (k < nz - 1) visit(c + strideZ);
  }
  int64_t filled = 0;
  for (uint8_t& s : grid.state)
    if (s == kEmpty) {
      s = kFilled;
      ++filled;
    }
  return filled;
}

}  // namespace cagedeform
