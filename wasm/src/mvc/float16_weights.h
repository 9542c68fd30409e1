// The 16-bit float the compact weight store uses: IEEE binary16's layout (1 sign bit, 5
// exponent bits, 10 mantissa bits) with the exponent range moved to where weights live,
//
//     code (s, e, m)  →  (−1)^s · 2^(e − 25) · (1 + m/1024),   e = 0…31,
//
// i.e. magnitudes from 2^-25 (≈ 3.0e-8) to 127.94, all normal: no subnormals, no zero, no
// infinities. Encoding rounds to nearest, ties to even; magnitudes below 2^-25 (zero
// included) become ±2^-25 and magnitudes from 127.97 up (also infinities and NaN) saturate to
// ±127.94. So for every weight w with |w| < 127.97 the stored value ŵ satisfies
//
//     |ŵ − w| ≤ max(2^-11 · |w|, 2^-25),
//
// the same relative precision as binary16 but down to 2^-25 instead of 2^-14 (binary16 goes
// subnormal there; mean value weights far from a cage vertex are often that small). MVC
// weights of points inside a cage are of order 1.
//
// Why not binary16 itself: wasm SIMD (clang 14) has no half conversions, and the bit trick
// that widens binary16 with one float multiply by 2^112 feeds subnormal floats to the
// multiplier for every weight below 2^-14, which Intel cores execute about 100× slower.
// Here decoding is exact, purely integer and four instructions: a sign-extending 16→32-bit
// load, a shift left by 13 (sign copies at bits 31..28, exponent and mantissa under
// float32's), and a mask and an or that set bits 30..28 to 011. The float32 exponent field is
// then e + 96, i.e. the weight times 2^-6 (kWeight16Scale), which the kernel folds into the
// vectors the weights multiply (an exact power of two).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "mvc/simd.h"


namespace cagedeform {

namespace weights16_detail {
typedef uint32_t u32x4 __attribute__((vector_size(16)));
typedef int32_t i32x4 __attribute__((vector_size(16)));
typedef uint16_t u16x4 __attribute__((vector_size(8)));
typedef int16_t i16x4 __attribute__((vector_size(8)));
constexpr uint32_t kRebias = 102u << 23;       // true value: float32 exponent field = e + 102
constexpr uint32_t kSmallest = 102u << 23;     // bits of 2^-25
constexpr uint32_t kSaturate = 0x42fff000u;    // bits of 127.96875 = 2^6 · (2 − 2^-11)
}  // namespace weights16_detail

// loadWeights16x4Scaled returns the weights times this.
constexpr float kWeight16Scale = 0x1p-6f;

// Four codes from p (no alignment needed) as float32 times 2^-6, exactly.
inline simd::f32x4 loadWeights16x4Scaled(const uint16_t* p) {
  using namespace weights16_detail;
  i16x4 h;
  std::memcpy(&h, p, sizeof h);
  const u32x4 shifted = (u32x4)__builtin_convertvector(h, i32x4) << 13;
  // An and plus an or rather than one v128.bitselect: V8 lowers bitselect to three x86 instructions.
  const u32x4 bits = (shifted & 0x8fffffffu) | 0x30000000u;
  simd::f32x4 f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// Four codes from p as float32, exactly.
inline simd::f32x4 loadWeights16x4(const uint16_t* p) { return loadWeights16x4Scaled(p) * (1.0f / kWeight16Scale); }

// Four float32 rounded to codes (nearest, ties to even; see the top of this file).
inline void storeWeights16x4(uint16_t* p, simd::f32x4 f) {
  using namespace weights16_detail;
  u32x4 bits;
  std::memcpy(&bits, &f, sizeof bits);
  const u32x4 sign = bits & 0x80000000u;
  const u32x4 magnitude = bits ^ sign;
  // Drop 13 mantissa bits rounding to nearest even (adding 0xfff plus the lowest kept bit
  // carries into the exponent when it should), then rebase the exponent.
  const u32x4 rounded = (magnitude + (0xfffu + ((magnitude >> 13) & 1u)) - kRebias) >> 13;
  const u32x4 tooSmall = (u32x4)(magnitude < kSmallest);
  const u32x4 tooLarge = (u32x4)(magnitude >= kSaturate);
  const u32x4 code = (~tooSmall & ~tooLarge & rounded) | (tooLarge & 0x7fffu) | (sign >> 16);
  const u16x4 h = __builtin_convertvector(code, u16x4);
  std::memcpy(p, &h, sizeof h);
}

// The same one value at a time (for the tails of arrays, and for tests).
inline float weight16ToFloat(uint16_t code) {
  uint16_t four[4] = {code, 0, 0, 0};
  return loadWeights16x4(four)[0];
}
inline uint16_t floatToWeight16(float f) {
  uint16_t four[4];
  storeWeights16x4(four, simd::f32x4{f, 0, 0, 0});
  return four[0];
}

// out[i] = code(in[i]) for i in [0, count). in and out must not overlap.
void floatsToWeights16(const float* in, size_t count, uint16_t* out);
// out[i] = the value of code in[i], exactly.
void weights16ToFloats(const uint16_t* in, size_t count, float* out);

}  // namespace cagedeform
