// Per-frame deformation with precomputed weights in DISPLACEMENT FORM:
//
//     out_p = base_p + Σ_c W[c][p] · v_c
//
// With base = the rest positions and v_c = cage_c − restCage_c this is the MVC deformation
// (Σ_c W[c][p] · restCage_c = rest_p by linear precision), arranged so that
//   - the rest pose is exact: when every v_c is zero, out is base bit for bit, whatever the
//     weight precision (zero columns are skipped, and with none left base is copied);
//   - errors scale with how far the cage moved: a weight error δw adds δw · v_c, not
//     δw · cage_c, so 16-bit weights are good enough (see float16_weights.h for δw and the
//     docs/memory-and-precision.md for the bound on the mesh).
// The same pass serves any other block of per-point coefficients times per-column vectors
// (e.g. a second block whose vectors are recomputed from the cage each frame): call it again
// with base == out.
//
// Weights are cage-vertex-major (W[c][p] at c * pointCount + p), float32 or 16-bit floats
// (float16_weights.h). Both kernels are allocation-free and SIMD (f32x4, 16-bit codes widened
// in registers), and walk the points in blocks whose accumulators stay in L1 while whole weight
// columns stream through. Arguments are trusted (the C ABI passes them straight through):
// non-null, counts ≥ 0, column indices in [0, #C).
#pragma once
#include <cstdint>

namespace cagedeform {

enum class WeightStore : int32_t {
  Float32 = 0,  // 4 bytes per weight
  Float16 = 1,  // 2 bytes per weight, the 16-bit float of float16_weights.h
};

// out = base + Σ_c W[c] · vectors_c over every column, skipping columns whose vector is
// exactly (0, 0, 0) (they read no weights). base may equal out.
// @param[in] weights      #C by #P in `store` format, weights[c * pointCount + p]
// @param[in] vectors      #C by 3 double, e.g. cage − restCage
// @param[in] base         #P by 3 float32, interleaved xyz (e.g. the rest positions)
// @param[out] out         #P by 3 float32
void interpolateFull(const void* weights, WeightStore store, int pointCount, int columnCount, const double* vectors,
                     const float* base, float* out);

// out = base + Σ_k W[moved[k]] · vectors_k: the update when only some cage vertices moved
// (by vectors_k, relative to the cage that produced base). Reads only the moved columns, so
// the cost follows movedCount; with movedCount 0, out = base. base may equal out.
// @param[in] moved        #K column indices
// @param[in] vectors      #K by 3 double
void interpolateMoved(const void* weights, WeightStore store, int pointCount, const int32_t* moved, int movedCount,
                      const double* vectors, const float* base, float* out);

}  // namespace cagedeform
