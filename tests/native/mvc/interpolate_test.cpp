// Per-frame interpolation kernels (displacement form, float32 and float16 stores) against a
// naive double loop over the same stored weights, the moved-vertices update against a full
// recompute, the exact rest pose, and which columns each kernel reads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "mvc/float16_weights.h"
#include "mvc/interpolate.h"

namespace cagedeform {
namespace {

// Weights in one store: float32 as given, or their 16-bit codes.
struct Stored {
  WeightStore store;
  std::vector<float> f32;
  std::vector<uint16_t> f16;
  const void* data() const { return store == WeightStore::Float16 ? static_cast<const void*>(f16.data()) : f32.data(); }
  double at(size_t i) const { return store == WeightStore::Float16 ? weight16ToFloat(f16[i]) : f32[i]; }
  void poison(size_t from, size_t to) {  // NaN or 127.9 (the largest code): reading one shows
    for (size_t i = from; i < to; ++i) f32[i] = NAN, f16[i] = 0x7fff;
  }
};

struct Problem {
  int n, c;
  Stored weights;              // #C by #P, each point's weights sum to 1
  std::vector<float> base;     // #P by 3, far from the origin
  std::vector<double> vectors; // #C by 3
};

Problem makeProblem(int n, int c, uint32_t seed, WeightStore store) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Problem pr{n, c, {store, std::vector<float>(static_cast<size_t>(n) * c), {}}, std::vector<float>(3 * n), std::vector<double>(3 * c)};
  for (int p = 0; p < n; ++p) {
    std::vector<double> w(c);
    double sum = 0;
    for (double& wi : w) wi = unit(rng) - 0.1, sum += wi;  // some negative, as MVC can be
    for (int v = 0; v < c; ++v) pr.weights.f32[static_cast<size_t>(v) * n + p] = static_cast<float>(w[v] / sum);
  }
  pr.weights.f16.resize(pr.weights.f32.size());
  floatsToWeights16(pr.weights.f32.data(), pr.weights.f32.size(), pr.weights.f16.data());
  for (int i = 0; i < 3 * n; ++i) pr.base[i] = static_cast<float>(1000.0 * (i % 3 + 1) + 50.0 * unit(rng));
  for (double& v : pr.vectors) v = 20.0 * (unit(rng) - 0.5);
  return pr;
}

// base + Σ_c w[c][p] · vectors_c in double, from the same stored weights.
std::vector<double> naive(const Problem& pr, const std::vector<double>& vectors) {
  std::vector<double> out(pr.base.begin(), pr.base.end());
  for (int v = 0; v < pr.c; ++v)
    for (int p = 0; p < pr.n; ++p)
      for (int k = 0; k < 3; ++k) out[3 * p + k] += pr.weights.at(static_cast<size_t>(v) * pr.n + p) * vectors[3 * v + k];
  return out;
}

double worstDifference(const std::vector<float>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

class Interpolate : public ::testing::TestWithParam<WeightStore> {};

TEST_P(Interpolate, FullMatchesANaiveDoubleLoopSeed11) {
  // Sizes around the SIMD width, the column group and the point block.
  for (auto [n, c] : {std::pair{1, 1}, {3, 5}, {4, 4}, {7, 9}, {2049, 13}, {5003, 37}}) {
    const Problem pr = makeProblem(n, c, 11, GetParam());
    std::vector<float> out(3 * n, -1.0f);
    interpolateFull(pr.weights.data(), GetParam(), n, c, pr.vectors.data(), pr.base.data(), out.data());
    // Positions near 1000–3000 (float32 spacing 1.2e-4–2.4e-4), displacements below 10·Σ|w|:
    // about one rounding of the sum plus the float32 accumulation of the displacement.
    EXPECT_LT(worstDifference(out, naive(pr, pr.vectors)), 3e-4) << n << " x " << c;
  }
}

TEST_P(Interpolate, RestPoseIsTheBaseBitForBit) {
  Problem pr = makeProblem(2051, 19, 12, GetParam());
  pr.base[0] = -0.0f, pr.base[1] = 1e-40f, pr.base[2] = 3.0e38f;  // sign of zero, subnormal, huge
  std::vector<double> zero(3 * pr.c, 0.0);
  zero[5] = -0.0;
  std::vector<float> out(3 * pr.n, 7.0f);
  interpolateFull(pr.weights.data(), GetParam(), pr.n, pr.c, zero.data(), pr.base.data(), out.data());
  EXPECT_EQ(std::memcmp(out.data(), pr.base.data(), out.size() * sizeof(float)), 0);
  // In place, too.
  std::vector<float> inPlace = pr.base;
  interpolateFull(pr.weights.data(), GetParam(), pr.n, pr.c, zero.data(), inPlace.data(), inPlace.data());
  EXPECT_EQ(std::memcmp(inPlace.data(), pr.base.data(), out.size() * sizeof(float)), 0);
}

TEST_P(Interpolate, FullSkipsColumnsThatDidNotMove) {
  Problem pr = makeProblem(1500, 23, 13, GetParam());
  for (int v : {0, 1, 2, 9, 10, 17, 22})  // first, last and a run of columns stay put
    for (int k = 0; k < 3; ++k) pr.vectors[3 * v + k] = 0.0;
  const std::vector<double> expected = naive(pr, pr.vectors);
  for (int v : {0, 1, 2, 9, 10, 17, 22}) pr.weights.poison(static_cast<size_t>(v) * pr.n, static_cast<size_t>(v + 1) * pr.n);
  std::vector<float> out(3 * pr.n);
  interpolateFull(pr.weights.data(), GetParam(), pr.n, pr.c, pr.vectors.data(), pr.base.data(), out.data());
  EXPECT_LT(worstDifference(out, expected), 3e-4);
}

TEST_P(Interpolate, MovedMatchesAFullRecomputeSeed22) {
  const WeightStore store = GetParam();
  const Problem pr = makeProblem(4099, 30, 22, store);
  std::vector<float> before(3 * pr.n);
  interpolateFull(pr.weights.data(), store, pr.n, pr.c, pr.vectors.data(), pr.base.data(), before.data());
  const std::vector<int32_t> moved = {3, 17, 18, 29, 0};
  std::vector<double> delta, vectors = pr.vectors;
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> shift(-20.0, 20.0);
  for (int32_t v : moved)
    for (int k = 0; k < 3; ++k) {
      delta.push_back(shift(rng));
      vectors[3 * v + k] += delta.back();
    }
  std::vector<float> out(3 * pr.n);
  interpolateMoved(pr.weights.data(), store, pr.n, moved.data(), static_cast<int>(moved.size()), delta.data(),
                   before.data(), out.data());
  EXPECT_LT(worstDifference(out, naive(pr, vectors)), 6e-4);
  // In place (base == out) gives the same result.
  std::vector<float> inPlace = before;
  interpolateMoved(pr.weights.data(), store, pr.n, moved.data(), static_cast<int>(moved.size()), delta.data(),
                   inPlace.data(), inPlace.data());
  EXPECT_EQ(inPlace, out);
}

TEST_P(Interpolate, MovedReadsOnlyTheMovedColumns) {
  const WeightStore store = GetParam();
  Problem pr = makeProblem(1000, 12, 33, store);
  const std::vector<int32_t> moved = {5, 6};
  const std::vector<double> delta = {1.0, -2.0, 0.5, 3.0, 0.0, -1.0};
  std::vector<float> base(3 * pr.n, 7.0f), expected(3 * pr.n);
  for (int p = 0; p < pr.n; ++p)
    for (int k = 0; k < 3; ++k)
      expected[3 * p + k] = static_cast<float>(7.0 + pr.weights.at(5 * pr.n + p) * delta[k] + pr.weights.at(6 * pr.n + p) * delta[3 + k]);
  for (int v = 0; v < pr.c; ++v)
    if (v != 5 && v != 6) pr.weights.poison(static_cast<size_t>(v) * pr.n, static_cast<size_t>(v + 1) * pr.n);
  std::vector<float> out(3 * pr.n);
  interpolateMoved(pr.weights.data(), store, pr.n, moved.data(), 2, delta.data(), base.data(), out.data());
  for (int i = 0; i < 3 * pr.n; ++i) ASSERT_NEAR(out[i], expected[i], 1e-5f) << i;
  // Nothing moved: out = base.
  interpolateMoved(pr.weights.data(), store, pr.n, moved.data(), 0, delta.data(), base.data(), out.data());
  EXPECT_EQ(out, base);
}

INSTANTIATE_TEST_SUITE_P(Stores, Interpolate, ::testing::Values(WeightStore::Float32, WeightStore::Float16),
                         [](const ::testing::TestParamInfo<WeightStore>& info) {
                           return info.param == WeightStore::Float16 ? "Float16" : "Float32";
                         });

}  // namespace
}  // namespace cagedeform
