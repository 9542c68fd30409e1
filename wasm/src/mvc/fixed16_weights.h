// The fixed16 store of coordinate rows (MVC weights: one row per cage vertex; Green
// coordinates: φ rows then ψ rows) — 16-bit fixed point with one scale per (block of
// kFixed16BlockPoints points, row) — and its per-frame pass with integer dot products. A float
// pass reads a value and spends a multiply and an add per axis on it (no FMA in wasm SIMD); here
// one i32x4.dot_i16x8_s multiplies two rows at four points per axis, and there is nothing to
// decode: about half the instructions per value of float16 (float16_weights.h) in as many bytes.
//
// Store. Rows go in pairs (2q, 2q + 1); pair row q holds, for every point p, the two codes side
// by side: codes[q · 2N + 2p + j] for row 2q + j (so one 16-byte load feeds the dot product of
// four points; separate rows interleaved in registers ran the pass 1.7–2.1× slower in Node's
// V8). Point p is in block b = p / kFixed16BlockPoints; scales[b · R + r] =
// M_br / 32767 (rounded up to float32) with M_br = max over the block's points of |row r|, and
// code = round(value / scale) ∈ [−32767, 32767]. So for every point
//     |valuê − value| ≤ scale_br / 2 ≈ 2^-16 · M_br.
// The scale comes from the block's own values: points outside the cage (where Green's exterior
// extension breaks |ψ_t| ≤ √(A_t/4π)) need no special case; a row that is 0 over a block has
// scale 0 there. Because a block's scales depend on its points only, whoever computed a block
// (a worker) can quantize it. An odd R leaves the codes of row R (the missing partner) 0.
//
// Pass. out = base + Σ_r value_r · vector_r over a list of pairs (displacement form: vectors
// are v'_c − v_c for MVC and φ rows, s_t n'_t − n_t for ψ rows, green_interpolate.h; pairs
// whose vectors are all 0 read nothing, so the rest pose is base bit for bit). A drag that moves
// one row of a pair still reads the pair's codes (twice the bytes of that row alone). Per block
// and per group of up to G = 4 pairs, the coefficients c_r = scale_br · vector_r (per axis) are rounded to int16 after
// a multiply by σ (one per block, group and axis), the largest with max|c| σ ≤ 32767 and
// Σ_group |c| σ ≤ 65538 − 2G; then |Σ_group code · round(c σ)| ≤ 32767 · 65538 < 2^31, so the
// int32 sums cannot overflow. They are converted to float and times 1/σ once per group.
//
// Error bound, per point and axis, from the two roundings: a value is off by at most
// scale/2 ≤ 2^-16 M_br; 1/σ ≤ Σ_group |c| / 32767, so a coefficient is off by at most
// Σ_group |c| / 65534 per code unit, i.e. code · that ≤ 2^-16 Σ_group M_br |vector_r| for each
// of the group's 2G rows. In all
//     |Δout| ≤ (2^-16 + 2G · 2^-16) Σ_r M_br |vector_r| = (2^-16 + 2^-13) Σ_r M_br |vector_r|
// plus float32 rounding of the sums (relative 2^-24 per addition) and of 1/σ. The coefficient
// term needs every rounding in a group to go the same way; random ones give about √(2G) of
// the 2G. For points inside the cage Σ_r M_br |vector_r| is of the order of the cage's
// displacement (Σ w = 1, and for Green Σ |ψ_t| ~ the cage's size times |s n' − n|), so the
// bound is about 1.4e-4 of the displacement — a quarter of the float16 store's 2^-11 per
// value, relative to the block's largest value instead of each value.
//
// Why G = 4: a group's 3 · G coefficient vectors stay in registers in V8's code; with G = 16
// they are spilled and reloaded at every step. Measured on a 2-core AMD EPYC, both builds in one
// process, alternating (CPU time): G = 4 against G = 16, 0.30× for a cache-resident block
// (4,096 points × 896 rows), 0.77× for a 1M × 200 full frame, 0.80× for 20 scattered rows of it;
// the Green 100k × 896 full frame 1.71× the MVC float32 frame instead of 2.04–2.14× (the
// bench's same-run ratio). On an earlier machine G = 16 had measured best (a larger group
// converts and adds its sums less often).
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
constexpr int kFixed16PairsPerFlush = 4;

// int16 codes of the store for N points and R rows: 2 · ceil(R/2) · N.
inline int64_t fixed16CodeCount(int pointCount, int rowCount) { return 2 * int64_t((rowCount + 1) / 2) * pointCount; }
// float scales: ceil(N / kFixed16BlockPoints) · R.
inline int64_t fixed16ScaleCount(int pointCount, int rowCount) {
  return int64_t((pointCount + kFixed16BlockPoints - 1) / kFixed16BlockPoints) * rowCount;
}

// Quantizes rows [firstRow, firstRow + rows) of R of `count` points whose first point starts a
// block (a multiple of kFixed16BlockPoints; the caller checks): values[k · valueStride + i]
// (row r = firstRow + k) becomes codes[(r / 2) · pairStride + 2i + (r & 1)], and row r's scale
// over the range's b-th block scales[b · scaleStride + r]. Into the store at point F: codes + 2F,
// pairStride 2N, scales + (F / 1024) · R, scaleStride R; into a chunk of its own (a worker's):
// pairStride 2 · count, scaleStride R. Row R − 1 of an odd R zeroes its missing partner.
// With `order` (R source rows, a permutation: web/core/row_pairing.ts pairs edge-adjacent cage
// elements so a drag reads fewer pairs), store row r takes values row order[r] (values then hold
// every row, in their own order); without it, store row firstRow + k takes values row k.
void quantizeFixed16(const float* values, int64_t valueStride, int firstRow, int rows, int rowCount, int count,
                     int16_t* codes, int64_t pairStride, float* scales, int64_t scaleStride,
                     const int32_t* order = nullptr);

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
