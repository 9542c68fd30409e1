// Row-major ↔ column-major for blocks of float32: the binding kernels write one row per cage
// element (element-major), the CLI's file wants one row per point (point-major). Done in tiles
// that fit L1 on both sides, so neither the reads nor the strided writes miss the cache.
#pragma once

namespace cagedeform {

// out[c * rows + r] = in[r * cols + c] for r in [0, rows), c in [0, cols).
// @param[in] in    rows by cols, row-major
// @param[out] out  cols by rows, row-major; must not overlap in
// Counts ≤ 0 write nothing.
void transposeFloats(const float* in, int rows, int cols, float* out);

}  // namespace cagedeform
