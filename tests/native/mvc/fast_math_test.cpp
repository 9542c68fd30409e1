// Accuracy of the polynomial kernels in fast_math.h against long double references: near
// double rounding, which the kernel needs near triangle planes (see fast_math.h).
#include <gtest/gtest.h>

#include <cmath>

#include "mvc/fast_math.h"

namespace cagedeform::fastmath {
namespace {

// θ/sin θ − 1 as a function of z = sin²(θ/2), in long double: from the series
// Σ_{n≥1} 4^n (n!)² / (2n+1)! z^n for small z (no cancellation), else directly.
long double thetaOverSinMinusOne(long double z) {
  if (z < 0.05L) {
    long double sum = 0, term = 1, power = z;
    for (int n = 1; n < 60; ++n) {
      term *= static_cast<long double>(2 * n) / (2 * n + 1);
      sum += term * power;
      power *= z;
    }
    return sum;
  }
  const long double theta = 2 * std::asin(std::sqrt(z));
  return theta / std::sin(theta) - 1;
}

TEST(MvcFastMath, ThetaOverSinIsAccurateUpToSixtyDegrees) {
  double worst = 0;
  for (int i = 1; i <= 20000; ++i) {
    const double z = 0.25 * i / 20000.0;  // sin²(θ/2), θ ∈ (0, π/3]
    const long double exact = thetaOverSinMinusOne(z);
    worst = std::max(worst, static_cast<double>(std::abs((z * thetaOverSinQ(z) - exact) / exact)));
  }
  EXPECT_LT(worst, 3e-15);
}

TEST(MvcFastMath, ArcsineAndItsCoreAreAccurateUpToOneOverRootTwo) {
  double worstAsin = 0, worstCore = 0;
  for (int i = 1; i <= 20000; ++i) {
    const double x = 0.70710678118654752 * i / 20000.0;
    const long double exact = std::asin(static_cast<long double>(x));
    worstAsin = std::max(worstAsin, static_cast<double>(std::abs((asinSmall(x) - exact) / exact)));
    const long double core = (exact / x - 1) / (static_cast<long double>(x) * x);
    if (x > 0.1) worstCore = std::max(worstCore, static_cast<double>(std::abs((asinCoreR(x * x) - core) / core)));
  }
  EXPECT_LT(worstAsin, 4e-16);
  EXPECT_LT(worstCore, 5e-15);
}

}  // namespace
}  // namespace cagedeform::fastmath
