// Accuracy of green_fast_math.h's kernels against long double references, over their whole
// input ranges: the kernel's solid angles and edge integrals are summed over hundreds of
// faces and partly cancel, so they must stay far below float32's rounding: within 2e-13
// relative (atan, the far-edge atanh), a few double roundings (the log ratio).
#include <gtest/gtest.h>

#include <cmath>

#include "green/green_fast_math.h"

namespace cagedeform::greenmath {
namespace {

using simd::f64x2;
using simd::i64x2;

double relative(long double value, long double exact) {
  return static_cast<double>(std::abs((value - exact) / exact));
}

TEST(GreenFastMath, AtanSmallIsAccurateUpToTanPiOverEight) {
  double worst = 0;
  for (int i = 1; i <= 20000; ++i) {
    const double a = 0.41421356237309503 * i / 20000.0;
    worst = std::max(worst, relative(atanSmall(a), std::atan(static_cast<long double>(a))));
  }
  EXPECT_LT(worst, 2e-13);
}

TEST(GreenFastMath, Atan2IsAccurateInEveryOctantAndAtTheSigns) {
  double worst = 0;
  for (int i = 0; i < 4000; ++i) {
    const double angle = -M_PI + 2 * M_PI * (i + 0.5) / 4000.0;
    const f64x2 y = {std::sin(angle), 1e-3 * std::sin(angle)}, x = {std::cos(angle), 1e-3 * std::cos(angle)};
    const f64x2 r = atan2<f64x2, i64x2>(y, x);
    for (int l = 0; l < 2; ++l) {
      const long double exact = std::atan2(static_cast<long double>(y[l]), static_cast<long double>(x[l]));
      worst = std::max(worst, static_cast<double>(std::abs(r[l] - exact)) / std::max(1e-300, std::abs(static_cast<double>(exact))));
    }
  }
  EXPECT_LT(worst, 2e-13);
  const f64x2 zero = atan2<f64x2, i64x2>(f64x2{0.0, 0.0}, f64x2{-1.0, 0.0});
  EXPECT_EQ(zero[0], M_PI);  // a zero y counts as positive
  EXPECT_EQ(zero[1], 0.0);   // atan2(0, 0)
}

TEST(GreenFastMath, HalfLogRatioIsAccurateFromNearOneToFarApart) {
  double worst = 0;
  for (int i = 1; i <= 20000; ++i) {
    // p / q from 1 + 1e-12 (far edges) to 1e30 and back below 1.
    const double p = std::exp(0.5 * std::sin(0.37 * i)) * std::pow(10.0, (i % 61) - 30);
    const double q = (i % 7 == 0) ? p * (1 + 1e-12 * i) : std::exp(std::cos(0.11 * i));
    const f64x2 r = halfLogRatio<f64x2, i64x2>(f64x2{p, q}, f64x2{q, p});
    // Near ratio 1, log1p of (p − q)/q, p − q being exact in long double: log of the rounded
    // quotient would err by more than the kernel.
    const long double d = (static_cast<long double>(p) - q) / q;
    const long double exact = std::abs(d) < 0.5L ? std::log1p(d) : std::log(static_cast<long double>(p) / q);
    if (exact == 0) continue;
    const double scale = std::abs(static_cast<double>(exact));
    worst = std::max(worst, static_cast<double>(std::abs(2 * r[0] - exact)) / scale);
    worst = std::max(worst, static_cast<double>(std::abs(2 * r[1] + exact)) / scale);
  }
  EXPECT_LT(worst, 2e-15);
}

TEST(GreenFastMath, AtanhSmallIsAccurateUpToItsLimit) {
  double worst = 0;
  for (int i = 1; i <= 20000; ++i) {
    const double w = kAtanhSeriesLimit * i / 20000.0;
    worst = std::max(worst, relative(atanhSmall(w), std::atanh(static_cast<long double>(w))));
  }
  EXPECT_LT(worst, 2e-13);
}

TEST(GreenFastMath, AtanhShiftedIsAccurateUpToItsLimit) {
  double worst = 0;
  for (int i = 1; i <= 20000; ++i) {
    // Both lanes of each call on the same side of kAtanhSeriesLimit and on opposite sides.
    const double w = kAtanhShiftedLimit * i / 20000.0, other = kAtanhShiftedLimit * (20001 - i) / 20000.0;
    const f64x2 r = atanhShifted<f64x2, i64x2>(f64x2{w, other});
    worst = std::max(worst, relative(r[0], std::atanh(static_cast<long double>(w))));
    worst = std::max(worst, relative(r[1], std::atanh(static_cast<long double>(other))));
  }
  EXPECT_LT(worst, 2e-13);
}

}  // namespace
}  // namespace cagedeform::greenmath
