#include "common/transpose.h"

#include <algorithm>
#include <cstddef>

namespace cagedeform {

void transposeFloats(const float* in, int rows, int cols, float* out) {
  // 32 × 32 floats per tile: 4 KB read, 4 KB written, 32 cache lines each side.
  constexpr int kTile = 32;
  for (int r0 = 0; r0 < rows; r0 += kTile) {
    const int r1 = std::min(rows, r0 + kTile);
    for (int c0 = 0; c0 < cols; c0 += kTile) {
      const int c1 = std::min(cols, c0 + kTile);
      for (int c = c0; c < c1; ++c) {
        float* o = out + static_cast<size_t>(c) * rows;
        for (int r = r0; r < r1; ++r) o[r] = in[static_cast<size_t>(r) * cols + c];
      }
    }
  }
}

}  // namespace cagedeform
