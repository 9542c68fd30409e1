// The fixed16 store of Green coordinates: every row (φ of each cage vertex, then ψ of each cage
// face: R = C + T rows) in 16-bit fixed point with one scale per (block of kFixed16BlockPoints
// points, row), and its per-frame pass with integer dot products. In float, the Green pass is
// arithmetic-bound (3 multiplies + 3 adds per 4 values, no FMA in wasm SIMD, (C + T)/C ≈ 3×
// MVC's values per point); here one i32x4.dot_i16x8_s multiplies two rows at four points per
// axis, about half the instructions per value.
//
// Store. Rows go in pairs (2q, 2q + 1); pair row q holds, for every point p, the two codes side
// by side: codes[q · 2N + 2p + j] for row 2q + j. Point p is in block b = p / kFixed16BlockPoints;
// scales[b · R + r] = M_br / 32767 (rounded up to float32) with M_br = max over the block's
// points of |row r|, and code = round(value / scale) ∈ [−32767, 32767]. So for every point
//     |valuê − value| ≤ scale_br / 2 ≈ 2^-16 · M_br.
// The scale comes from the block's own values: points outside the cage (where the exterior
// extension breaks |ψ_t| ≤ √(A_t/4π)) need no special case; a row that is 0 over a block has
// scale 0 there. An odd R leaves the codes of row R (the missing partner) 0.
//
// Pass. out = base + Σ_r value_r · vector_r (displacement form: vectors are v'_c − v_c for φ
// rows and s_t n'_t − n_t for ψ rows, green_interpolate.h; pairs whose vectors are all 0 read
// nothing, so the rest pose is base bit for bit). Per block and per group of up to G = 16 pairs,
// the coefficients c_r = scale_br · vector_r (per axis) are rounded to int16 after a multiply
// by σ (one per block, group and axis), the largest with max|c| σ ≤ 32767 and
// Σ_group |c| σ ≤ 65538 − 2G; then |Σ_group code · round(c σ)| ≤ 32767 · 65538 < 2^31, so the
// int32 sums cannot overflow. They are converted to float and times 1/σ once per group.
//
// Error bound, per point and axis, from the two roundings: a value is off by at most
// scale/2 ≤ 2^-16 M_br; 1/σ ≤ Σ_group |c| / 32767, so a coefficient is off by at most
// Σ_group |c| / 65534 per code unit, i.e. code · that ≤ 2^-16 Σ_group M_br |vector_r| for each
// of the group's 2G rows. In all
//     |Δout| ≤ (2^-16 + 2G · 2^-16) Σ_r M_br |vector_r| = (2^-16 + 2^-11) Σ_r M_br |vector_r|
// plus float32 rounding of the sums (relative 2^-24 per addition) and of 1/σ. The coefficient
// term needs every rounding in a group to go the same way; random ones give about √(2G) of
// the 2G. For points inside, Σ_r M_br |vector_r| is of the order of the cage's displacement
// (Σ φ = 1, Σ |ψ_t| ~ the cage's size times |s n' − n|), so the bound is about
// 5e-4 of the displacement — the float16 store's 2^-11 per coordinate (mvc/float16_weights.h)
// relative to the block's largest value instead of each value.
//
// Arguments are trusted (the C ABI passes them straight through): non-null unless stated,
// counts ≥ 0, indices in range, vectors finite. No function allocates.
#pragma once
#include <cstdint>

namespace cagedeform {

// Points per scale block: the smallest chunk a bind request has (web/app/scene_builder.ts
// bindChunkPoints rounds chunks to multiples of it), so each chunk quantizes its own blocks.
constexpr int kFixed16BlockPoints = 1024;
// Pairs summed in int32 before one conversion to float (G above).
constexpr int kFixed16PairsPerFlush = 16;

// int16 codes of the store for N points and R rows: 2 · ceil(R/2) · N.
inline int64_t fixed16CodeCount(int pointCount, int rowCount) { return 2 * int64_t((rowCount + 1) / 2) * pointCount; }
// float scales: ceil(N / kFixed16BlockPoints) · R.
inline int64_t fixed16ScaleCount(int pointCount, int rowCount) {
  return int64_t((pointCount + kFixed16BlockPoints - 1) / kFixed16BlockPoints) * rowCount;
}

// Quantizes rows [firstRow, firstRow + rows) of points [firstPoint, firstPoint + count) into the
// store. Blocks hold the maximum of their own points, so every block must come whole:
// @param[in] values      `rows` rows of `count` float32: values[k · rowStride + i] is row
//                        firstRow + k at point firstPoint + i (finite)
// @param[in] firstPoint  a multiple of kFixed16BlockPoints
// @param[in] count       a multiple of kFixed16BlockPoints, or firstPoint + count = pointCount
// @param[out] codes, scales  the store of pointCount points and rowCount rows
// @return false (nothing written) when firstPoint / count break the block alignment or the
//         ranges do not fit
bool quantizeFixed16(const float* values, int rowStride, int firstRow, int rows, int firstPoint, int count,
                     int pointCount, int rowCount, int16_t* codes, float* scales);

// The stored value of row r at point p for r in [firstRow, firstRow + rows), all points:
// out[(r − firstRow) · N + p].
void dequantizeFixed16(const int16_t* codes, const float* scales, int pointCount, int rowCount, int firstRow, int rows,
                       float* out);

// out = base + Σ_k Σ_j value_{2 pairs[k] + j} · vectors[6k + 3j .. 6k + 3j + 2] for every point.
// Pairs whose six numbers are all 0 are skipped (their rows are not read); with none left, out
// is base. base may equal out.
// @param[in] pairs    #K pair indices in [0, ceil(R/2)), each at most once, or null for 0..#K−1
// @param[in] vectors  #K by 6 double: the vector of row 2q, then of row 2q + 1 (0 when 2q + 1 = R)
// @param[in] base     #P by 3 float32, interleaved xyz
// @param[out] out     #P by 3 float32
void addFixed16Pairs(const int16_t* codes, const float* scales, int pointCount, int rowCount, const int32_t* pairs,
                     int pairCount, const double* vectors, const float* base, float* out);

}  // namespace cagedeform
