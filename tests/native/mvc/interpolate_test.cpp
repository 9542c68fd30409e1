// Per-frame interpolation kernels against a naive double loop, and the moved-vertices update
// against a full recompute.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mvc/interpolate.h"

namespace cagedeform {
namespace {

struct Problem {
  int n, c;
  std::vector<float> weights;  // #C by #P, each point's weights sum to 1
  std::vector<double> cage;    // #C by 3, far from the origin
};

Problem makeProblem(int n, int c, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Problem pr{n, c, std::vector<float>(static_cast<size_t>(n) * c), std::vector<double>(3 * c)};
  for (int p = 0; p < n; ++p) {
    std::vector<double> w(c);
    double sum = 0;
    for (double& wi : w) wi = unit(rng) - 0.1, sum += wi;  // some negative, as MVC can be
    for (int v = 0; v < c; ++v) pr.weights[static_cast<size_t>(v) * n + p] = static_cast<float>(w[v] / sum);
  }
  for (int v = 0; v < c; ++v)
    for (int k = 0; k < 3; ++k) pr.cage[3 * v + k] = 1000.0 * (k + 1) + 50.0 * unit(rng);
  return pr;
}

// Σ_c w[c][p] · cage_c in double, from the same float weights.
std::vector<double> naive(const Problem& pr, const std::vector<double>& cage) {
  std::vector<double> out(3 * pr.n, 0.0);
  for (int v = 0; v < pr.c; ++v)
    for (int p = 0; p < pr.n; ++p)
      for (int k = 0; k < 3; ++k) out[3 * p + k] += pr.weights[static_cast<size_t>(v) * pr.n + p] * cage[3 * v + k];
  return out;
}

double worstDifference(const std::vector<float>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(MvcInterpolate, FullMatchesANaiveDoubleLoopSeed11) {
  // Sizes around the SIMD width, the column group and the point block.
  for (auto [n, c] : {std::pair{1, 1}, {3, 5}, {4, 4}, {7, 9}, {2049, 13}, {5003, 37}}) {
    const Problem pr = makeProblem(n, c, 11);
    std::vector<float> out(3 * n, -1.0f);
    interpolateFull(pr.weights.data(), n, c, pr.cage.data(), out.data());
    // Coordinates near 1000–3000: float32 spacing 1.2e-4–2.4e-4. Subtracting the centre keeps
    // the error at about one spacing; accumulating the raw positions would not.
    EXPECT_LT(worstDifference(out, naive(pr, pr.cage)), 3e-4) << n << " x " << c;
  }
}

TEST(MvcInterpolate, MovedMatchesAFullRecomputeSeed22) {
  const Problem pr = makeProblem(4099, 30, 22);
  std::vector<float> base(3 * pr.n);
  interpolateFull(pr.weights.data(), pr.n, pr.c, pr.cage.data(), base.data());
  const std::vector<int32_t> moved = {3, 17, 18, 29, 0};
  std::vector<double> delta, cage = pr.cage;
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> shift(-20.0, 20.0);
  for (int32_t v : moved)
    for (int k = 0; k < 3; ++k) {
      delta.push_back(shift(rng));
      cage[3 * v + k] += delta.back();
    }
  std::vector<float> out(3 * pr.n), full(3 * pr.n);
  interpolateMoved(pr.weights.data(), pr.n, pr.c, moved.data(), static_cast<int>(moved.size()), delta.data(),
                   base.data(), out.data());
  interpolateFull(pr.weights.data(), pr.n, pr.c, cage.data(), full.data());
  const std::vector<double> expected = naive(pr, cage);
  EXPECT_LT(worstDifference(out, expected), 6e-4);
  // In place (base == out) gives the same result.
  std::vector<float> inPlace = base;
  interpolateMoved(pr.weights.data(), pr.n, pr.c, moved.data(), static_cast<int>(moved.size()), delta.data(),
                   inPlace.data(), inPlace.data());
  EXPECT_EQ(inPlace, out);
}

TEST(MvcInterpolate, MovedReadsOnlyTheMovedColumns) {
  Problem pr = makeProblem(1000, 12, 33);
  const std::vector<int32_t> moved = {5, 6};
  const std::vector<double> delta = {1.0, -2.0, 0.5, 3.0, 0.0, -1.0};
  std::vector<float> base(3 * pr.n, 7.0f), expected(3 * pr.n);
  for (int p = 0; p < pr.n; ++p)
    for (int k = 0; k < 3; ++k)
      expected[3 * p + k] = 7.0f + pr.weights[5 * pr.n + p] * static_cast<float>(delta[k]) +
                            pr.weights[6 * pr.n + p] * static_cast<float>(delta[3 + k]);
  // Poison every other column: reading one would make the result NaN.
  for (int v = 0; v < pr.c; ++v)
    if (v != 5 && v != 6) std::fill(pr.weights.begin() + v * pr.n, pr.weights.begin() + (v + 1) * pr.n, NAN);
  std::vector<float> out(3 * pr.n);
  interpolateMoved(pr.weights.data(), pr.n, pr.c, moved.data(), 2, delta.data(), base.data(), out.data());
  for (int i = 0; i < 3 * pr.n; ++i) ASSERT_NEAR(out[i], expected[i], 1e-5f) << i;
  // Nothing moved: out = base.
  interpolateMoved(pr.weights.data(), pr.n, pr.c, moved.data(), 0, delta.data(), base.data(), out.data());
  EXPECT_EQ(out, base);
}

}  // namespace
}  // namespace cagedeform
