#include "cage/manifold_voxels.h"

#include <bitset>
#include <vector>

namespace cagedeform {
namespace {

// True when the set bits of `mask` form one 6-connected group inside the block.
bool connectedInBlock(uint8_t mask) {
  if (mask == 0) return true;
  int first = 0;
  while (!((mask >> first) & 1)) ++first;
  uint8_t seen = static_cast<uint8_t>(1u << first), frontier = seen;
  while (frontier) {
    uint8_t next = 0;
    for (int b = 0; b < 8; ++b) {
      if (!((frontier >> b) & 1)) continue;
      for (int axis = 1; axis <= 4; axis <<= 1) {
        const int n = b ^ axis;
        if (((mask >> n) & 1) && !((seen >> n) & 1)) next |= static_cast<uint8_t>(1u << n);
      }
    }
    seen |= next;
    frontier = next;
  }
  return seen == mask;
}

// Fewest cells among `allowed` to add to `block` that make it manifold (all of them if no
// subset does).
uint8_t minimalFill(uint8_t block, uint8_t allowed) {
  const uint8_t open = static_cast<uint8_t>(allowed & ~block);
  for (int size = 1; size <= 8; ++size)
    for (int s = 1; s < 256; ++s)
      if ((s & ~open) == 0 && static_cast<int>(std::bitset<8>(s).count()) == size &&
          manifoldVoxelBlock(static_cast<uint8_t>(block | s)))
        return static_cast<uint8_t>(s);
  return open;
}

}  // namespace

bool manifoldVoxelBlock(uint8_t block) {
  if (block == 0 || block == 255) return true;
  return connectedInBlock(block) && connectedInBlock(static_cast<uint8_t>(~block));
}

int64_t makeVoxelSurfaceManifold(VoxelGrid& grid) {
  const int vx = grid.dims[0] + 1, vy = grid.dims[1] + 1, vz = grid.dims[2] + 1;
  // Fill patterns of interior blocks, computed once per pattern that occurs.
  int16_t table[256];
  for (int16_t& t : table) t = -1;
  std::vector<char> queued(static_cast<size_t>(vx) * vy * vz, 0);
  std::vector<int64_t> queue;
  int64_t filled = 0;

  // Manifold test per pattern, computed once.
  uint8_t manifold[256];
  for (int b = 0; b < 256; ++b) manifold[b] = manifoldVoxelBlock(static_cast<uint8_t>(b));
  const int64_t sy = grid.dims[0], sz = static_cast<int64_t>(grid.dims[0]) * grid.dims[1];
  const int64_t offset[8] = {0, 1, sy, sy + 1, sz, sz + 1, sz + sy, sz + sy + 1};
  const auto process = [&](int i, int j, int k) {
    uint8_t block = 0, allowed = 0;
    if (i > 0 && j > 0 && k > 0 && i < vx - 1 && j < vy - 1 && k < vz - 1) {
      // Interior vertex: all 8 cells exist.
      const uint8_t* base = &grid.state[grid.index(i - 1, j - 1, k - 1)];
      for (int b = 0; b < 8; ++b) {
        const uint8_t s = base[offset[b]];
        block |= static_cast<uint8_t>((s == kFeature || s == kFilled) << b);
      }
      allowed = 255;
    } else {
      for (int b = 0; b < 8; ++b) {
        const int x = i - 1 + (b & 1), y = j - 1 + ((b >> 1) & 1), z = k - 1 + ((b >> 2) & 1);
        if (grid.inside(x, y, z)) allowed |= static_cast<uint8_t>(1u << b);
        if (grid.solid(x, y, z)) block |= static_cast<uint8_t>(1u << b);
      }
    }
    if (manifold[block]) return;
    uint8_t fill;
    if (allowed == 255) {
      if (table[block] < 0) table[block] = minimalFill(block, 255);
      fill = static_cast<uint8_t>(table[block]);
    } else {
      fill = minimalFill(block, allowed);  // cells outside the grid cannot be filled
    }
    for (int b = 0; b < 8; ++b) {
      if (!((fill >> b) & 1)) continue;
      const int x = i - 1 + (b & 1), y = j - 1 + ((b >> 1) & 1), z = k - 1 + ((b >> 2) & 1);
      grid.state[grid.index(x, y, z)] = kFilled;
      ++filled;
      // The 8 corners of a filled cell see a changed block.
      for (int c = 0; c < 8; ++c) {
        const int cx = x + (c & 1), cy = y + ((c >> 1) & 1), cz = z + ((c >> 2) & 1);
        const int64_t id = (static_cast<int64_t>(cz) * vy + cy) * vx + cx;
        if (!queued[id]) {
          queued[id] = 1;
          queue.push_back(id);
        }
      }
    }
  };

  for (int k = 0; k < vz; ++k)
    for (int j = 0; j < vy; ++j)
      for (int i = 0; i < vx; ++i) process(i, j, k);
  for (size_t head = 0; head < queue.size(); ++head) {
    const int64_t id = queue[head];
    queued[id] = 0;
    process(static_cast<int>(id % vx), static_cast<int>((id / vx) % vy), static_cast<int>(id / (static_cast<int64_t>(vx) * vy)));
  }
  return filled;
}

}  // namespace cagedeform
