// Branch-free atan2 and log kernels for the Green coordinates kernel, written for the SIMD
// vector-extension types of mvc/simd.h (any lane count) and for plain doubles in tests.
// Both are accurate to a few double roundings: the solid angles and edge integrals they
// feed are summed over hundreds of cage faces and partly cancel (front against back faces),
// so float32-level approximations would show in the coordinates.
#pragma once
#include <cstdint>

#include "mvc/simd.h"

namespace cagedeform::greenmath {

// Biased exponent (bits 52..62) of positive doubles' bit patterns, by a LOGICAL shift: wasm has
// i64x2.shr_u as one x86 instruction, while its arithmetic i64x2.shr_s is emulated.
inline simd::i64x2 exponentBits(simd::i64x2 bits) {
  typedef uint64_t u64x2 __attribute__((vector_size(16)));
  return (simd::i64x2)((u64x2)bits >> 52);
}
inline simd::i64x4 exponentBits(simd::i64x4 bits) {
  typedef uint64_t u64x4 __attribute__((vector_size(32)));
  return (simd::i64x4)((u64x4)bits >> 52);
}

// atan(a) = a + a·z·T(z), z = a², for |a| ≤ tan(π/8): T is the degree-9 interpolant of
// (atan(√z)/√z − 1)/z at Chebyshev nodes of [0, tan²(π/8)], fitted in long double;
// max relative error 1.4e-16 on atan.
template <class V> inline V atanCoreT(V z) {
  // Estrin's scheme: the triangle loop waits on this chain's latency, not its length.
  const V z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const V p01 = z * 0.19999999999898957 + -0.33333333333333248;
  const V p23 = z * 0.11111109638017827 + -0.14285714266136873;
  const V p45 = z * 0.076910555578244888 + -0.090908525884178928;
  const V p67 = z * 0.057363472285306173 + -0.066496168514520226;
  const V p89 = z * 0.022750974235310698 + -0.044833744244603888;
  return (p01 + z2 * p23) + z4 * (p45 + z2 * p67) + z8 * p89;
}

// atan(a) for |a| ≤ tan(π/8).
template <class V> inline V atanSmall(V a) {
  const V z = a * a;
  return a + a * z * atanCoreT(z);
}

// Lane-wise atan2(y, x) in (−π, π], with atan2(±0, x < 0) = +π (a zero y counts as
// positive) and atan2(0, 0) = 0. One division: the reduction to |a| ≤ tan(π/8) is folded
// into the quotient (min − max)/(min + max) where min > tan(π/8)·max.
template <class V, class M> inline V atan2(V y, V x) {
  const V ay = simd::abs(y), ax = simd::abs(x);
  const M swap = (M)(ay > ax);
  const V lo = simd::select(swap, ax, ay), hi = simd::select(swap, ay, ax);
  const M big = (M)(lo > 0.41421356237309503 * hi);
  const V numerator = simd::select(big, lo - hi, lo);
  V denominator = simd::select(big, lo + hi, hi);
  denominator = simd::select((M)(denominator > 1e-300), denominator, V{} + 1e-300);
  const V a = numerator / denominator;
  const V z = a * a;
  V r = a + a * z * atanCoreT(z) + simd::select(big, V{} + 0.78539816339744831, V{});
  r = simd::select(swap, 1.5707963267948966 - r, r);
  r = simd::select((M)(x < 0.0), 3.1415926535897932 - r, r);
  return simd::select((M)(y < 0.0), -r, r);
}

// (atanh(s)/s − 1)/s² = 1/3 + z/5 + … + z^8/19 with z = s², by Estrin's scheme (as atanCoreT).
template <class V> inline V atanhSeriesT(V z) {
  const V z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const V p01 = z * (1.0 / 5) + 1.0 / 3;
  const V p23 = z * (1.0 / 9) + 1.0 / 7;
  const V p45 = z * (1.0 / 13) + 1.0 / 11;
  const V p67 = z * (1.0 / 17) + 1.0 / 15;
  return (p01 + z2 * p23) + z4 * (p45 + z2 * p67) + z8 * (1.0 / 19);
}

// ln(p / q) for positive, finite, normal p and q. Each is split into 2^k · m with m in
// [1, 2) by bit manipulation; the mantissa ratio is brought into [1/√2, √2] and
// ln(m_p / m_q) = 2 atanh(s), s = (m_p − m_q)/(m_p + m_q), |s| ≤ 0.1716, by its series to
// s^19 (truncation below 3e-17 relative). One division, no transcendental call, and no
// cancellation when p / q is close to 1 (the far-away edges).
template <class V, class M> inline V logRatio(V p, V q) {
  const M mantissa = M{} + 0x000fffffffffffffLL;
  const M one = M{} + 0x3ff0000000000000LL;
  const M bp = (M)p, bq = (M)q;
  M k = exponentBits(bp) - exponentBits(bq);
  V mp = (V)((bp & mantissa) | one), mq = (V)((bq & mantissa) | one);
  const M up = (M)(mp > 1.4142135623730951 * mq);
  const M down = (M)(mq > 1.4142135623730951 * mp);
  mq = simd::select(up, mq + mq, mq);
  mp = simd::select(down, mp + mp, mp);
  k = k - up + down;  // masks are −1 where set
  const V s = (mp - mq) / (mp + mq);
  const V z = s * s;
  const V lnm = 2.0 * s + 2.0 * s * z * atanhSeriesT(z);
  // int64 → double for |k| < 2^51 without a conversion instruction (wasm has none for i64x2).
  const V kd = (V)(k + 0x4338000000000000LL) - 6755399441055744.0;
  return kd * 0.69314718055994529 + (kd * 2.3190468138462996e-17 + lnm);
}

// 2 atanh(w) = ln((1 + w)/(1 − w)) for 0 ≤ w ≤ kAtanhSeriesLimit by its series
// 2(w + w³/3 + … + w^19/19): truncation below 3e-17 relative (w² ≤ 0.0295).
constexpr double kAtanhSeriesLimit = 0.17157287525380990;  // 3 − 2√2, as in logRatio
template <class V> inline V twiceAtanhSmall(V w) {
  const V z = w * w;
  return 2.0 * w + 2.0 * w * z * atanhSeriesT(z);
}

}  // namespace cagedeform::greenmath
