#include "cage/bridge_components.h"

#include <vector>

namespace cagedeform {
namespace {

struct Neighbors {
  int64_t offset[6];
  explicit Neighbors(const VoxelGrid& g) {
    const int64_t sy = g.dims[0], sz = static_cast<int64_t>(g.dims[0]) * g.dims[1];
    const int64_t o[6] = {-1, 1, -sy, sy, -sz, sz};
    for (int d = 0; d < 6; ++d) offset[d] = o[d];
  }
};

// Cell c has a neighbor in direction d inside the grid.
inline bool hasNeighbor(const VoxelGrid& g, int64_t c, int d) {
  const int nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const int i = static_cast<int>(c % nx), j = static_cast<int>((c / nx) % ny);
  const int k = static_cast<int>(c / (static_cast<int64_t>(nx) * ny));
  switch (d) {
    case 0: return i > 0;
    case 1: return i < nx - 1;
    case 2: return j > 0;
    case 3: return j < ny - 1;
    case 4: return k > 0;
    default: return k < nz - 1;
  }
}

inline bool isSolid(uint8_t s) { return s == kFeature || s == kFilled; }

// Labels solid cells by component (-1 for non-solid); returns the component count and the
// label of the largest one (lowest label on ties).
int labelComponents(const VoxelGrid& g, std::vector<int32_t>& label, int& largest) {
  const Neighbors nb(g);
  const int64_t n = g.cellCount();
  label.assign(static_cast<size_t>(n), -1);
  std::vector<int64_t> queue;
  int components = 0;
  int64_t bestSize = -1;
  largest = -1;
  for (int64_t start = 0; start < n; ++start) {
    if (!isSolid(g.state[start]) || label[start] >= 0) continue;
    queue.clear();
    queue.push_back(start);
    label[start] = components;
    for (size_t head = 0; head < queue.size(); ++head) {
      const int64_t c = queue[head];
      for (int d = 0; d < 6; ++d) {
        if (!hasNeighbor(g, c, d)) continue;
        const int64_t m = c + nb.offset[d];
        if (isSolid(g.state[m]) && label[m] < 0) {
          label[m] = components;
          queue.push_back(m);
        }
      }
    }
    if (static_cast<int64_t>(queue.size()) > bestSize) {
      bestSize = static_cast<int64_t>(queue.size());
      largest = components;
    }
    ++components;
  }
  return components;
}

}  // namespace

int countSolidComponents(const VoxelGrid& grid) {
  std::vector<int32_t> label;
  int largest;
  return labelComponents(grid, label, largest);
}

int bridgeSolidComponents(VoxelGrid& grid, int maxBridges) {
  const Neighbors nb(grid);
  const int64_t n = grid.cellCount();
  std::vector<int32_t> label;
  std::vector<uint8_t> from;  // direction (0..5) we came from, 255 = unvisited, 254 = source
  std::vector<int64_t> queue;
  int bridges = 0;
  while (bridges < maxBridges) {
    int main;
    if (labelComponents(grid, label, main) <= 1) break;
    from.assign(static_cast<size_t>(n), 255);
    queue.clear();
    for (int64_t c = 0; c < n; ++c)
      if (label[c] == main) {
        from[c] = 254;
        queue.push_back(c);
      }
    int64_t hit = -1;
    for (size_t head = 0; head < queue.size() && hit < 0; ++head) {
      const int64_t c = queue[head];
      for (int d = 0; d < 6 && hit < 0; ++d) {
        if (!hasNeighbor(grid, c, d)) continue;
        const int64_t m = c + nb.offset[d];
        if (from[m] != 255) continue;
        if (label[m] >= 0) {
          if (label[m] != main) hit = c;  // c is a non-solid cell touching another component
          continue;
        }
        from[m] = static_cast<uint8_t>(d ^ 1);  // the direction leading back to c
        queue.push_back(m);
      }
    }
    if (hit < 0) break;  // cannot happen: the grid is connected
    for (int64_t c = hit; from[c] != 254; c += nb.offset[from[c]]) grid.state[c] = kFilled;
    ++bridges;
  }
  return bridges;
}

}  // namespace cagedeform
