#include "common/transpose.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace cagedeform {
namespace {

typedef float f32x4 __attribute__((vector_size(16)));

inline f32x4 load4(const float* p) { f32x4 v; std::memcpy(&v, p, sizeof v); return v; }
inline void store4(float* p, f32x4 v) { std::memcpy(p, &v, sizeof v); }

// The 4 × 4 block at in (row stride inStride) transposed to out (row stride outStride): four
// loads, eight interleaves (unpack low/high of 32- then 64-bit lanes), four stores.
inline void transpose4x4(const float* in, size_t inStride, float* out, size_t outStride) {
  const f32x4 a = load4(in), b = load4(in + inStride), c = load4(in + 2 * inStride), d = load4(in + 3 * inStride);
  const f32x4 ab0 = __builtin_shufflevector(a, b, 0, 4, 1, 5), ab1 = __builtin_shufflevector(a, b, 2, 6, 3, 7);
  const f32x4 cd0 = __builtin_shufflevector(c, d, 0, 4, 1, 5), cd1 = __builtin_shufflevector(c, d, 2, 6, 3, 7);
  store4(out, __builtin_shufflevector(ab0, cd0, 0, 1, 4, 5));
  store4(out + outStride, __builtin_shufflevector(ab0, cd0, 2, 3, 6, 7));
  store4(out + 2 * outStride, __builtin_shufflevector(ab1, cd1, 0, 1, 4, 5));
  store4(out + 3 * outStride, __builtin_shufflevector(ab1, cd1, 2, 3, 6, 7));
}

}  // namespace

void transposeFloats(const float* in, int rows, int cols, float* out, int64_t inStride) {
  if (rows <= 0 || cols <= 0 || (inStride != 0 && inStride < cols)) return;
  // 32 × 32 floats per tile (4 KB read, 4 KB written, 32 cache lines each side), in 4 × 4
  // blocks; the rows and columns past the last multiple of 4 one value at a time.
  constexpr int kTile = 32;
  const size_t R = static_cast<size_t>(rows), C = static_cast<size_t>(cols);
  const size_t S = inStride != 0 ? static_cast<size_t>(inStride) : C;
  const int rows4 = rows & ~3, cols4 = cols & ~3;
  for (int r0 = 0; r0 < rows4; r0 += kTile) {
    const int r1 = std::min(rows4, r0 + kTile);
    for (int c0 = 0; c0 < cols4; c0 += kTile) {
      const int c1 = std::min(cols4, c0 + kTile);
      for (int c = c0; c < c1; c += 4)
        for (int r = r0; r < r1; r += 4) transpose4x4(in + r * S + c, S, out + c * R + r, R);
    }
  }
  for (size_t r = static_cast<size_t>(rows4); r < R; ++r)
    for (size_t c = 0; c < C; ++c) out[c * R + r] = in[r * S + c];
  for (size_t c = static_cast<size_t>(cols4); c < C; ++c)
    for (size_t r = 0; r < static_cast<size_t>(rows4); ++r) out[c * R + r] = in[r * S + c];
}

}  // namespace cagedeform
