// Polynomial arcsine kernels for the MVC kernel, written for scalars and vector-extension types.
//
// asin(x) = x + x·z·R(z) with z = x², for 0 ≤ x ≤ 1/√2. R is a degree-10 polynomial
// (Chebyshev interpolant of (asin(√z)/√z − 1)/z on [0, 1/2], fitted in long double):
// max relative error 2.7e-10 on R and 2.7e-11 on asin. The kernel uses R directly, not only
// asin, to evaluate θ/sin θ − 1 without cancellation for small angles (see
// mean_value_coordinates.cpp), so the error that matters is R's relative error.
#pragma once
#include "mvc/simd.h"  // (for its GCC ABI-note pragma; the templates take any V)

namespace cagedeform::fastmath {

// R(z) for z in [0, 1/2]; V is double or a vector of doubles.
template <class V> inline V asinCoreR(V z) {
  V r = z * 0.1516779207458967 + -0.24878661427254656;
  r = r * z + 0.22079267841255756;
  r = r * z + -0.087814209483242145;
  r = r * z + 0.042815858569322796;
  r = r * z + 0.012104973902119023;
  r = r * z + 0.0229573293791977;
  r = r * z + 0.030344346025627841;
  r = r * z + 0.044644083987431617;
  r = r * z + 0.074999984516978285;
  r = r * z + 0.16666666669871685;
  return r;
}

// Q(z) = (asin(√z) / (√z √(1 − z)) − 1) / z for z in [0, 1/4], so that for an angle θ ≤ π/3
// with z = sin²(θ/2):  θ / sin θ = 1 + z Q(z)  — no square root, no division, no cancellation.
// Degree 8 Chebyshev interpolant (long double fit): max relative error 4.1e-11.
template <class V> inline V thetaOverSinQ(V z) {
  V q = z * 0.92922206030561938 + -0.070505013891306589;
  q = q * z + 0.42138417536034467;
  q = q * z + 0.32491013956952486;
  q = q * z + 0.37085106789209887;
  q = q * z + 0.40627742686121382;
  q = q * z + 0.4571446304089638;
  q = q * z + 0.53333331658297689;
  q = q * z + 0.66666666669255437;
  return q;
}

// asin(x) for x in [0, 1/√2].
template <class V> inline V asinSmall(V x) {
  const V z = x * x;
  return x + x * z * asinCoreR(z);
}

}  // namespace cagedeform::fastmath
