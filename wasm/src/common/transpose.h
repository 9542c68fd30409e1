// Row-major ↔ column-major for blocks of float32: the binding kernels write one row per cage
// element (element-major), the CLI's file wants one row per point (point-major). Done in tiles
// that fit L1 on both sides, so neither the reads nor the strided writes miss the cache.
#pragma once

#include <cstdint>

namespace cagedeform {

// out[c * rows + r] = in[r * inStride + c] for r in [0, rows), c in [0, cols).
// @param[in] in        rows by cols, row-major, rows inStride floats apart (0: cols, packed;
//                      the binding kernels' padded stride, web/core/cage_kernel.ts, otherwise)
// @param[out] out      cols by rows, row-major, packed; must not overlap in
// Counts ≤ 0, and a stride below cols, write nothing.
void transposeFloats(const float* in, int rows, int cols, float* out, int64_t inStride = 0);

}  // namespace cagedeform
