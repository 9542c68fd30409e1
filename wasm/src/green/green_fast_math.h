// Branch-free atan2 and log kernels for the Green coordinates kernel, written for the SIMD
// vector-extension types of mvc/simd.h (any lane count) and for plain doubles in tests.
// Accurate to about 1e-13 relative (atan, the far-edge atanh) or a few double roundings (the
// log ratio): the solid angles and edge integrals they feed are summed over hundreds of cage
// faces and partly cancel (front against back faces; within a far face the edge terms cancel
// to first order, by about distance / edge length), so float32-level approximations would
// show in the coordinates, while 1e-13 stays five orders below the float32 output's rounding
// (the oracle test's worst errors did not change in their three printed digits).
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

// atan(a) = a + a·z·T(z), z = a², for |a| ≤ tan(π/8): T is the degree-7 interpolant of
// (atan(√z)/√z − 1)/z at Chebyshev nodes of [0, tan²(π/8)], fitted in long double;
// max relative error 1.1e-13 on atan (degree 9 reaches 2e-16 for five more operations per
// triangle and lane pair).
template <class V> inline V atanCoreT(V z) {
  // Estrin's scheme: the triangle loop waits on this chain's latency, not its length.
  const V z2 = z * z, z4 = z2 * z2;
  const V p01 = z * 0.19999999949854852 + -0.33333333333266202;
  const V p23 = z * 0.11110819716768584 + -0.14285708110362136;
  const V p45 = z * 0.07604800046037706 + -0.090841018954725405;
  const V p67 = z * 0.032956795335738157 + -0.060273074579095497;
  return (p01 + z2 * p23) + z4 * (p45 + z2 * p67);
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

// (atanh(s)/s − 1)/s² = 1/3 + z/5 + … with z = s² ≤ (3 − 2√2)², by its degree-5 interpolant
// at Chebyshev nodes of that range (fitted in long double; the Taylor series needs degree 8
// for the same accuracy), Estrin's scheme (as atanCoreT).
template <class V> inline V atanhSeriesT(V z) {
  const V z2 = z * z, z4 = z2 * z2;
  const V p01 = z * 0.20000000005604229 + 0.33333333333331039;
  const V p23 = z * 0.11111431163340844 + 0.14285712068914527;
  const V p45 = z * 0.083109209842779821 + 0.090700959937794326;
  return (p01 + z2 * p23) + z4 * p45;
}

// ½ ln(p / q) for positive, finite, normal p and q (halved, as the kernel carries L/2). Each
// is split into 2^k · m with m in [1, 2) by bit manipulation; the mantissa ratio is brought
// into [1/√2, √2] and ½ ln(m_p / m_q) = atanh(s), s = (m_p − m_q)/(m_p + m_q), |s| ≤ 0.1716,
// by the degree-5 fit above (below 1e-15 relative). One division, no transcendental call, and
// no cancellation when p / q is close to 1 (the far-away edges).
template <class V, class M> inline V halfLogRatio(V p, V q) {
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
  const V halfLnm = s + s * z * atanhSeriesT(z);
  // int64 → double for |k| < 2^51 without a conversion instruction (wasm has none for i64x2).
  const V kd = (V)(k + 0x4338000000000000LL) - 6755399441055744.0;
  return kd * 0.34657359027997264 + (kd * 1.1595234069231498e-17 + halfLnm);  // ½ ln 2, hi + lo
}

// atanh(w) = ½ ln((1 + w)/(1 − w)) for 0 ≤ w ≤ kAtanhSeriesLimit as w + w·z·T(z), z = w²,
// T the degree-9 interpolant of (atanh(√z)/√z − 1)/z at Chebyshev nodes of [0, 0.5²] (fitted
// in long double): max relative error 8.4e-14. The limit is wide because the kernel's other
// form, the log ratio, costs about twice as much: with the coarse cages' long edges, 50–78% of
// the edges a batch of 4 mesh points sees have w > 3 − 2√2 (the limit of the plain series),
// 6–19% have w > 0.5 (bench/mvc_wasm's 102-vertex cages).
constexpr double kAtanhSeriesLimit = 0.5;
template <class V> inline V atanhWideT(V z) {
  const V z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const V p01 = z * 0.20000000022523412 + 0.33333333333305148;
  const V p23 = z * 0.11111260770350095 + 0.14285711330040599;
  const V p45 = z * 0.077479341021187864 + 0.090870854677395543;
  const V p67 = z * 0.084580881320291831 + 0.061803146300102953;
  const V p89 = z * 0.16811741020822882 + -0.026402624463485912;
  return (p01 + z2 * p23) + z4 * (p45 + z2 * p67) + z8 * p89;
}
template <class V> inline V atanhSmall(V w) {
  const V z = w * w;
  return w + w * z * atanhWideT(z);
}

// atanh(w) for 0 ≤ w ≤ kAtanhShiftedLimit: lanes above kAtanhSeriesLimit through
// atanh(w) = atanh(c) + atanh((w − c)/(1 − c w)), c = 3/4 (|quotient| ≤ 0.47), the others as
// atanhSmall (the quotient is w exactly there). One division more than atanhSmall, half the
// log ratio's cost; max relative error 4e-14.
constexpr double kAtanhShiftedLimit = 0.9;
template <class V, class M> inline V atanhShifted(V w) {
  const M shifted = (M)(w > kAtanhSeriesLimit);
  const V c = (V)(shifted & (M)(V{} + 0.75));
  const V base = (V)(shifted & (M)(V{} + 0.9729550745276566));  // atanh(3/4) = ½ ln 7
  return atanhSmall((w - c) / (1.0 - c * w)) + base;
}

}  // namespace cagedeform::greenmath
