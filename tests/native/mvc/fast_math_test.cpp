// Accuracy of the polynomial kernels in fast_math.h against long double references.
#include <gtest/gtest.h>

#include <cmath>

#include "mvc/fast_math.h"

namespace cagedeform::fastmath {
namespace {

TEST(MvcFastMath, ThetaOverSinIsAccurateUpToSixtyDegrees) {
  double worst = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double z = 0.25 * i / 20000.0;  // sin²(θ/2), θ ∈ [0, π/3]
    const long double s = std::sqrt(static_cast<long double>(z));
    const long double theta = 2 * std::asin(s), exact = i == 0 ? 1.0L : theta / std::sin(theta);
    const double got = 1.0 + z * thetaOverSinQ(z);
    // Relative to θ/sin θ − 1, the part the kernel needs without cancellation.
    if (i > 0) worst = std::max(worst, static_cast<double>(std::abs((got - exact) / (exact - 1))));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(MvcFastMath, ArcsineAndItsCoreAreAccurateUpToOneOverRootTwo) {
  double worstAsin = 0, worstCore = 0;
  for (int i = 1; i <= 20000; ++i) {
    const double x = 0.70710678118654752 * i / 20000.0;
    const long double exact = std::asin(static_cast<long double>(x));
    worstAsin = std::max(worstAsin, static_cast<double>(std::abs((asinSmall(x) - exact) / exact)));
    const long double core = (exact / x - 1) / (static_cast<long double>(x) * x);
    if (x > 1e-2) worstCore = std::max(worstCore, static_cast<double>(std::abs((asinCoreR(x * x) - core) / core)));
  }
  EXPECT_LT(worstAsin, 1e-10);
  EXPECT_LT(worstCore, 1e-9);
}

}  // namespace
}  // namespace cagedeform::fastmath
