// Polynomial arcsine kernels for the MVC kernel, written for scalars and vector-extension
// types. Both are Chebyshev interpolants fitted in long double and accurate to about one
// double rounding: the kernel needs near-double accuracy because, for a point close to a
// triangle's plane but outside the triangle, the three edge angles cancel
// (θ_c ≈ θ_a + θ_b) and any error in them is amplified by 1 / (distance to the plane).
#pragma once
#include "mvc/simd.h"  // (for its GCC ABI-note pragma; the templates take any V)

namespace cagedeform::fastmath {

// asin(x) = x + x·z·R(z) with z = x², for 0 ≤ x ≤ 1/√2: R on [0, 1/2], degree 17, max
// relative error 1.5e-16 on asin(x). The kernel also uses R directly, to evaluate
// θ/sin θ − 1 without cancellation (see mean_value_coordinates.cpp). Coefficients lowest
// degree first; a caller may pass them as vectors it holds (mean_value_coordinates.cpp says why).
inline constexpr double kAsinCoreR[18] = {
    0.16666666666666663,  0.07500000000007853,  0.04464285712458568, 0.030381946032534444, 0.022372087557243816,
    0.0173547078192139,   0.013930114985012565, 0.011982885181973879, 0.005910172231876842, 0.033730776820512176,
    -0.11711718051083153, 0.4647496644402054,   -1.2563365724126925, 2.5696734263619874,  -3.7371005383320153,
    3.7280681002885103,   -2.276261180639267,   0.6625646352767944};
template <class V, class C = double> inline V asinCoreR(V z, const C* c = kAsinCoreR) {
  V r = z * c[17] + c[16];
  for (int i = 15; i >= 0; --i) r = r * z + c[i];
  return r;
}

// Q(z) = (asin(√z) / (√z √(1 − z)) − 1) / z for z in [0, 1/4], so that for an angle θ ≤ π/3
// with z = sin²(θ/2):  θ / sin θ = 1 + z Q(z)  — no square root, no division, no cancellation.
// Degree 12, max relative error 1.1e-15 on Q, so 1.3e-16 absolute on θ / (2 sin θ).
// Estrin's scheme: the kernel's edge loop is bound by this chain's latency, not its length.
inline constexpr double kThetaOverSinQ[13] = {
    0.6666666666666673,  0.5333333333325433,  0.45714285731919174, 0.40634919093512856, 0.36940906693165554,
    0.3409736380059334,  0.31857964116019843, 0.29589378187665716, 0.31187867686821846, 0.1238106696982868,
    0.760089535266161,   -0.8033023923635483, 1.3588733673095703};
template <class V, class C = double> inline V thetaOverSinQ(V z, const C* q = kThetaOverSinQ) {
  const V z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const V a = (q[0] + q[1] * z) + z2 * (q[2] + q[3] * z);
  const V b = (q[4] + q[5] * z) + z2 * (q[6] + q[7] * z);
  const V d = (q[8] + q[9] * z) + z2 * (q[10] + q[11] * z) + z4 * q[12];
  return a + z4 * b + z8 * d;
}

// asin(x) for x in [0, 1/√2].
template <class V> inline V asinSmall(V x) {
  const V z = x * x;
  return x + x * z * asinCoreR(z);
}

}  // namespace cagedeform::fastmath
