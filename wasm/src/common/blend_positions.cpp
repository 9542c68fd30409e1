#include "common/blend_positions.h"

#include <algorithm>
#include <cstring>

#include "common/parallel_for.h"

namespace cagedeform {

namespace {

// out = s0 + w · (s − s0) over [0, n): the first term.
void blendFirst(const float* __restrict s0, const float* __restrict s, float w, size_t n, float* __restrict out) {
  for (size_t i = 0; i < n; ++i) out[i] = s0[i] + w * (s[i] - s0[i]);
}

// out += w · (s − s0) over [0, n): every further term.
void blendMore(const float* __restrict s0, const float* __restrict s, float w, size_t n, float* __restrict out) {
  for (size_t i = 0; i < n; ++i) out[i] += w * (s[i] - s0[i]);
}

}  // namespace

void blendPositions(const float* const* sources, const double* weights, int count, size_t valueCount, float* out) {
  if (count <= 0 || valueCount == 0) return;
  count = std::min(count, kMaxBlendSources);
  if (count == 1) {
    if (out != sources[0]) std::memcpy(out, sources[0], valueCount * sizeof(float));
    return;
  }
  float w[kMaxBlendSources];
  for (int j = 1; j < count; ++j) w[j] = static_cast<float>(weights[j]);
  const int blocks = static_cast<int>((valueCount + kBlendBlock - 1) / kBlendBlock);
  parallelFor(blocks, [&](int block) {
    const size_t first = static_cast<size_t>(block) * kBlendBlock;
    const size_t n = std::min<size_t>(kBlendBlock, valueCount - first);
    const float* s0 = sources[0] + first;
    float* o = out + first;
    blendFirst(s0, sources[1] + first, w[1], n, o);
    for (int j = 2; j < count; ++j) blendMore(s0, sources[j] + first, w[j], n, o);
  });
}

}  // namespace cagedeform
