// Green coordinates whose values leave float32's range: ψ has the unit of length, so a cage
// 1e300 wide has ψ near 1e300, and the exterior extension of a point 1e300 away has φ of that
// size. The kernel promises finite output (green_coordinates.h): such values saturate to
// ±FLT_MAX, the rest are unchanged. (Found by tests/fuzz/green_fuzz.cpp.)
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <vector>

#include "green/green_coordinates.h"

namespace cagedeform {
namespace {

const double kBox[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const int32_t kBoxFaces[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                               1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};

std::vector<float> coordinatesOf(double scale, const std::vector<double>& points) {
  std::vector<double> cage;
  for (const auto& v : kBox)
    for (double x : v) cage.push_back(scale * x);
  const int n = static_cast<int>(points.size() / 3);
  std::vector<float> out(static_cast<size_t>(n) * (8 + 12));
  EXPECT_EQ(greenCoordinates(points.data(), n, cage.data(), 8, kBoxFaces, 12, out.data()), Status::Ok);
  return out;
}

TEST(GreenRange, PsiOfACage1e300WideSaturatesAndPhiIsUnchanged) {
  // Four points (a full SIMD batch) and one more (the per-point path), inside.
  const std::vector<double> unit = {0.1, 0.2, 0.3, -0.5, 0.1, 0.2, 0.7, -0.6, 0.1, 0, 0, 0, 0.3, 0.3, -0.4};
  std::vector<double> huge;
  for (double x : unit) huge.push_back(1e300 * x);
  const std::vector<float> small = coordinatesOf(1, unit), big = coordinatesOf(1e300, huge);
  const size_t n = unit.size() / 3;
  bool saturated = false;
  for (size_t i = 0; i < big.size(); ++i) {
    ASSERT_TRUE(std::isfinite(big[i])) << i;
    if (i < 8 * n) {
      EXPECT_NEAR(big[i], small[i], 1e-6) << "φ is scale-invariant";
    } else if (small[i] != 0) {
      EXPECT_EQ(std::fabs(big[i]), FLT_MAX) << "ψ ≈ 1e300 · " << small[i];
      EXPECT_EQ(std::signbit(big[i]), std::signbit(small[i]));
      saturated = true;
    }
  }
  EXPECT_TRUE(saturated);
}

TEST(GreenRange, ExteriorExtensionOfAPoint1e300AwayIsFinite) {
  const std::vector<float> out = coordinatesOf(1, {1e300, 2e299, -3e299, 0.1, 0.1, 0.1});
  for (size_t i = 0; i < out.size(); ++i) ASSERT_TRUE(std::isfinite(out[i])) << i;
  double sum = 0;
  for (int c = 0; c < 8; ++c) sum += out[2 * c + 1];  // the inside point (second column)
  EXPECT_NEAR(sum, 1.0, 1e-6);
}

}  // namespace
}  // namespace cagedeform
