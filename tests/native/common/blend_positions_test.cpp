// blendPositions, the playback pass between keys: it is the weighted sum of its sources (against
// a double-precision reference), keeps values on which every source agrees bit for bit, copies
// a single source exactly, and gives the same bits on any thread count (sizes not multiples of
// the block, so the last block is partial).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "common/blend_positions.h"
#include "common/parallel_for.h"

namespace cagedeform {
namespace {

constexpr size_t kValues = 3 * (kBlendBlock + 4321);

struct Sources {
  std::vector<std::vector<float>> data;
  std::vector<const float*> pointers;
  explicit Sources(int count, unsigned seed = 3) : data(count, std::vector<float>(kValues)) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(-50.0f, 50.0f);
    for (auto& d : data)
      for (auto& x : d) x = unit(random);
    for (auto& d : data) pointers.push_back(d.data());
  }
};

TEST(BlendPositions, IsTheWeightedSumOfItsSources) {
  // Spline-like weights (one negative, summing to 1) and linear ones.
  const std::vector<std::vector<double>> weightSets = {{0.7, 0.3}, {-0.05, 0.62, 0.49, -0.06}, {0.2, 0.5, 0.3}};
  for (const auto& weights : weightSets) {
    const int count = static_cast<int>(weights.size());
    Sources s(count);
    std::vector<float> out(kValues);
    blendPositions(s.pointers.data(), weights.data(), count, kValues, out.data());
    double worst = 0.0;
    for (size_t i = 0; i < kValues; ++i) {
      double reference = 0.0;
      for (int j = 0; j < count; ++j) reference += weights[j] * s.data[j][i];
      worst = std::max(worst, std::abs(out[i] - reference));
    }
    // Float32 rounding of values up to 50 in magnitude, a few operations each.
    EXPECT_LT(worst, 50.0 * 4 * 1.2e-7) << count << " sources";
  }
}

TEST(BlendPositions, KeepsValuesEverySourceAgreesOnAndCopiesOneSource) {
  Sources s(3);
  for (size_t i = 0; i < kValues; i += 7) s.data[1][i] = s.data[2][i] = s.data[0][i];
  const double weights[] = {0.1, 0.6, 0.3};
  std::vector<float> out(kValues);
  blendPositions(s.pointers.data(), weights, 3, kValues, out.data());
  for (size_t i = 0; i < kValues; i += 7) ASSERT_EQ(std::memcmp(&out[i], &s.data[0][i], sizeof(float)), 0) << i;
  const double one[] = {1.0};
  blendPositions(s.pointers.data() + 2, one, 1, kValues, out.data());
  EXPECT_EQ(std::memcmp(out.data(), s.data[2].data(), kValues * sizeof(float)), 0);
}

TEST(BlendPositions, IsBitIdenticalOnEveryThreadCount) {
  Sources s(4);
  const double weights[] = {-0.04, 0.58, 0.52, -0.06};
  std::vector<float> one(kValues);
  setThreadCount(1);
  blendPositions(s.pointers.data(), weights, 4, kValues, one.data());
  for (int threads : {2, 3, 8}) {
    ASSERT_EQ(setThreadCount(threads), threads);
    std::vector<float> many(kValues, -1.0f);
    blendPositions(s.pointers.data(), weights, 4, kValues, many.data());
    ASSERT_EQ(std::memcmp(one.data(), many.data(), kValues * sizeof(float)), 0) << threads << " threads";
  }
  setThreadCount(1);
}

}  // namespace
}  // namespace cagedeform
