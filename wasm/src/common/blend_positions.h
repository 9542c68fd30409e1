// A weighted blend of position arrays that share a length, the per-frame pass of playback
// between keys (web/core/animation/key_meshes.ts):
//
//   out[i] = s_0[i] + Σ_{j=1}^{count−1} w_j · (s_j[i] − s_0[i])
//
// which is Σ_j w_j · s_j[i] whenever the weights sum to 1 (the curve's partition of unity,
// web/core/animation/cage_curve.ts), so w_0 is not read. In this form a value on which every
// source agrees comes out as that value bit for bit, whatever the weights' rounding.
// Float32 arithmetic, one element at a time in a fixed order (j ascending), so the result does
// not depend on how the range is split: the pass runs over blocks of kBlendBlock values across the
// threads of parallel_for.h and gives the same bits on any thread count.
#pragma once

#include <cstddef>

namespace cagedeform {

constexpr int kBlendBlock = 1 << 14;
constexpr int kMaxBlendSources = 4;

// @param sources     count pointers to valueCount float32 each (1 ≤ count ≤ kMaxBlendSources)
// @param weights     count weights; weights[0] is not read (see above)
// @param out         valueCount float32 out; may be one of the sources only when count == 1
void blendPositions(const float* const* sources, const double* weights, int count, size_t valueCount, float* out);

}  // namespace cagedeform
