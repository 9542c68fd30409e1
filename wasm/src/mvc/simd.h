// Minimal portable SIMD layer over GCC/Clang vector extensions. Arithmetic (+ - * /) and
// comparisons come from the extensions themselves; the few operations they lack (sqrt, min,
// abs, bit select, "any lane set") map to wasm_simd128.h under -msimd128, to SSE2 on x86-64,
// and to per-lane loops elsewhere. f64x4 is two f64x2 halves for the compiler to schedule.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#define CD_SIMD_WASM 1
#elif defined(__SSE2__)
#include <emmintrin.h>
#define CD_SIMD_SSE2 1
#endif

// f64x4 values pass through inline helpers only; GCC's note about their ABI without AVX is moot.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace cagedeform::simd {

typedef double f64x2 __attribute__((vector_size(16)));
typedef int64_t i64x2 __attribute__((vector_size(16)));
typedef double f64x4 __attribute__((vector_size(32)));
typedef int64_t i64x4 __attribute__((vector_size(32)));
typedef float f32x4 __attribute__((vector_size(16)));
typedef int16_t i16x8 __attribute__((vector_size(16)));
typedef int32_t i32x4 __attribute__((vector_size(16)));

template <class V> struct Traits;
template <> struct Traits<f64x2> { using Mask = i64x2; static constexpr int lanes = 2; };
template <> struct Traits<f64x4> { using Mask = i64x4; static constexpr int lanes = 4; };

template <class V> inline V splat(double x) {
  V v;
  for (int i = 0; i < Traits<V>::lanes; ++i) v[i] = x;
  return v;
}

// x splatted, as a value the compiler cannot fold back into a constant (it comes through a
// volatile): a loop using it reads a local instead of a v128.const written in its body. The
// volatile is the whole vector: clang 14 turns a splat of a volatile double into a plain
// load64_splat and merges those of one stack slot, giving every constant the same value.
template <class V> inline V opaqueSplat(double x) {
  volatile V v = splat<V>(x);
  return v;
}

// Loads/stores that do not assume alignment.
template <class V> inline V load(const double* p) { V v; std::memcpy(&v, p, sizeof(V)); return v; }
template <class V> inline void store(double* p, V v) { std::memcpy(p, &v, sizeof(V)); }

inline f64x2 sqrt(f64x2 a) {
#if CD_SIMD_WASM
  return (f64x2)wasm_f64x2_sqrt((v128_t)a);
#elif CD_SIMD_SSE2
  return (f64x2)_mm_sqrt_pd((__m128d)a);
#else
  return f64x2{std::sqrt(a[0]), std::sqrt(a[1])};
#endif
}

// min(a, b) for non-NaN inputs (returns a when either is NaN: callers flag such lanes).
inline f64x2 min(f64x2 a, f64x2 b) {
#if CD_SIMD_WASM
  return (f64x2)wasm_f64x2_pmin((v128_t)b, (v128_t)a);
#elif CD_SIMD_SSE2
  return (f64x2)_mm_min_pd((__m128d)b, (__m128d)a);
#else
  return f64x2{b[0] < a[0] ? b[0] : a[0], b[1] < a[1] ? b[1] : a[1]};
#endif
}

inline f64x2 abs(f64x2 a) {
  const i64x2 magnitude = {INT64_MAX, INT64_MAX};
  return (f64x2)((i64x2)a & magnitude);
}

// Lane-wise mask ? a : b, with mask lanes all-ones or all-zeros (as comparisons produce).
inline f64x2 select(i64x2 mask, f64x2 a, f64x2 b) {
  return (f64x2)((mask & (i64x2)a) | (~mask & (i64x2)b));
}

inline bool any(i64x2 mask) {
#if CD_SIMD_WASM
  return wasm_v128_any_true((v128_t)mask);
#else
  return (mask[0] | mask[1]) != 0;
#endif
}

// Lane i of the result is a[2i]·b[2i] + a[2i+1]·b[2i+1], exact in int32 (it overflows only
// for a = b = (−32768, −32768)): wasm i32x4.dot_i16x8_s, SSE2 pmaddwd.
inline i32x4 dotPairs(i16x8 a, i16x8 b) {
#if CD_SIMD_WASM
  return (i32x4)wasm_i32x4_dot_i16x8((v128_t)a, (v128_t)b);
#elif CD_SIMD_SSE2
  return (i32x4)_mm_madd_epi16((__m128i)a, (__m128i)b);
#else
  i32x4 r;
  for (int i = 0; i < 4; ++i) r[i] = int32_t(a[2 * i]) * b[2 * i] + int32_t(a[2 * i + 1]) * b[2 * i + 1];
  return r;
#endif
}

inline f32x4 toFloat(i32x4 a) { return __builtin_convertvector(a, f32x4); }

// f64x4 helpers: split into halves, apply the f64x2 operation, join.
inline f64x2 lo(f64x4 a) { f64x2 h; std::memcpy(&h, &a, 16); return h; }
inline f64x2 hi(f64x4 a) { f64x2 h; std::memcpy(&h, reinterpret_cast<const char*>(&a) + 16, 16); return h; }
inline i64x2 lo(i64x4 a) { i64x2 h; std::memcpy(&h, &a, 16); return h; }
inline i64x2 hi(i64x4 a) { i64x2 h; std::memcpy(&h, reinterpret_cast<const char*>(&a) + 16, 16); return h; }
inline f64x4 join(f64x2 a, f64x2 b) {
  f64x4 r;
  std::memcpy(&r, &a, 16);
  std::memcpy(reinterpret_cast<char*>(&r) + 16, &b, 16);
  return r;
}

// Stores the lanes as float32 (rounded to nearest), L consecutive floats.
inline void storeFloats(float* out, f64x2 a) {
  typedef float f32x2 __attribute__((vector_size(8)));
  const f32x2 f = __builtin_convertvector(a, f32x2);
  std::memcpy(out, &f, sizeof f);
}

inline f64x4 sqrt(f64x4 a) { return join(sqrt(lo(a)), sqrt(hi(a))); }
inline f64x4 min(f64x4 a, f64x4 b) { return join(min(lo(a), lo(b)), min(hi(a), hi(b))); }
inline f64x4 abs(f64x4 a) {
  const i64x4 magnitude = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
  return (f64x4)((i64x4)a & magnitude);
}
inline f64x4 select(i64x4 mask, f64x4 a, f64x4 b) {
  return (f64x4)((mask & (i64x4)a) | (~mask & (i64x4)b));
}
inline bool any(i64x4 mask) { return any(lo(mask) | hi(mask)); }
inline void storeFloats(float* out, f64x4 a) {
  const f32x4 f = __builtin_convertvector(a, f32x4);
  std::memcpy(out, &f, sizeof f);
}

}  // namespace cagedeform::simd
