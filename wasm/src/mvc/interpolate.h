// Per-frame deformation with precomputed MVC weights (cage-vertex-major float32, as written by
// meanValueCoordinates): the deformed point p is Σ_c W[c][p] · cage_c. Both kernels are
// allocation-free and SIMD (f32x4), and walk the points in blocks whose accumulators stay in
// L1 while whole weight columns stream through. Arguments are trusted (the C ABI passes
// them straight through): non-null, counts ≥ 0, moved indices in [0, #C).
#pragma once
#include <cstdint>

namespace cagedeform {

// out = W · cage for every point. Accumulates W · (cage − centre) and adds the centre
// (the weights sum to 1), which keeps float32 accuracy for cages far from the origin.
// @param[in] weights          #C by #P float32, weights[c * pointCount + p]
// @param[in] pointCount       #P
// @param[in] cageVertexCount  #C
// @param[in] cage             #C by 3 double deformed cage positions
// @param[out] out             #P by 3 float32, interleaved xyz
void interpolateFull(const float* weights, int pointCount, int cageVertexCount, const double* cage, float* out);

// out = base + Σ_k W[:, moved[k]] · delta[k]: the update when only some cage vertices moved
// (by delta, relative to the cage that produced base). Reads only the moved columns, so the
// cost follows movedCount. base may equal out.
// @param[in] weights     #C by #P float32, weights[c * pointCount + p]
// @param[in] moved       #K indices of the moved cage vertices
// @param[in] movedCount  #K
// @param[in] delta       #K by 3 double displacement of each moved vertex
// @param[in] base        #P by 3 float32 positions for the cage before the move
// @param[out] out        #P by 3 float32
void interpolateMoved(const float* weights, int pointCount, int cageVertexCount, const int32_t* moved,
                      int movedCount, const double* delta, const float* base, float* out);

}  // namespace cagedeform
