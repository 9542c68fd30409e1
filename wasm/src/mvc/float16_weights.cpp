#include "mvc/float16_weights.h"

namespace cagedeform {

void floatsToWeights16(const float* in, size_t count, uint16_t* out) {
  size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    simd::f32x4 f;
    std::memcpy(&f, in + i, sizeof f);
    storeWeights16x4(out + i, f);
  }
  for (; i < count; ++i) out[i] = floatToWeight16(in[i]);
}

void weights16ToFloats(const uint16_t* in, size_t count, float* out) {
  size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    const simd::f32x4 f = loadWeights16x4(in + i);
    std::memcpy(out + i, &f, sizeof f);
  }
  for (; i < count; ++i) out[i] = weight16ToFloat(in[i]);
}

}  // namespace cagedeform
