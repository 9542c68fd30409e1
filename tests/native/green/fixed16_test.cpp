// The fixed16 store with Green coordinates (mvc/fixed16_weights.h): the stated error bound on
// every fixture pair under seeded random cage moves (full and partial updates) against a
// float64 evaluation of the same coordinates and against the float64 reference coordinates,
// the rest pose bit for bit, no int32 overflow at the extremes, chunks quantized on their own
// (as workers do) equal to the store quantized in place, and an odd row count's padding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "mvc/fixed16_weights.h"
#include "green_test_util.h"

namespace cagedeform::testing {
namespace {

constexpr double kBoundFactor = (1 + 2 * kFixed16PairsPerFlush) * 0x1p-16;  // the header's (2^-16 + 2G · 2^-16)

struct Store {
  int n = 0, rows = 0;
  std::vector<int16_t> codes;
  std::vector<float> scales;
  Store(int pointCount, int rowCount)
      : n(pointCount), rows(rowCount), codes(fixed16CodeCount(pointCount, rowCount)),
        scales(fixed16ScaleCount(pointCount, rowCount)) {}
  float scale(int p, int r) const { return scales[static_cast<size_t>(p / kFixed16BlockPoints) * rows + r]; }
};

// Quantizes (rows) × n values given row-major in chunks of `chunk` points (a multiple of a
// block), as workers deliver them: even chunks into the store in place, in two row ranges
// (the first odd-sized when rows / 2 is, as a caller converting through a small scratch may);
// odd chunks on their own, then copied in by pair row (as a worker quantizes its chunk and
// the page copies it in: web/core/fixed16_rows.ts).
Store quantize(const std::vector<float>& values, int n, int rows, int chunk) {
  Store s(n, rows);
  std::vector<float> block;
  std::vector<int16_t> chunkCodes;
  std::vector<float> chunkScales;
  for (int first = 0, index = 0; first < n; first += chunk, ++index) {
    const int count = std::min(chunk, n - first);
    float* scales = s.scales.data() + static_cast<size_t>(first / kFixed16BlockPoints) * rows;
    block.assign(static_cast<size_t>(rows) * count, 0.0f);
    for (int r = 0; r < rows; ++r)
      std::copy_n(values.begin() + static_cast<size_t>(r) * n + first, count, block.begin() + static_cast<size_t>(r) * count);
    if (index % 2 == 0) {
      const int half = rows / 2;
      quantizeFixed16(block.data(), count, 0, half, rows, count, s.codes.data() + 2 * first, 2 * n, scales, rows);
      quantizeFixed16(block.data() + static_cast<size_t>(half) * count, count, half, rows - half, rows, count,
                      s.codes.data() + 2 * first, 2 * n, scales, rows);
      continue;
    }
    chunkCodes.assign(fixed16CodeCount(count, rows), -1);
    chunkScales.assign(fixed16ScaleCount(count, rows), -1.0f);
    quantizeFixed16(block.data(), count, 0, rows, rows, count, chunkCodes.data(), 2 * count, chunkScales.data(), rows);
    for (int q = 0; q < (rows + 1) / 2; ++q)
      std::copy_n(chunkCodes.begin() + 2 * static_cast<size_t>(q) * count, 2 * count,
                  s.codes.begin() + 2 * (static_cast<size_t>(q) * n + first));
    std::copy(chunkScales.begin(), chunkScales.end(), scales);
  }
  return s;
}

// Row vectors padded to whole pairs: 6 doubles per pair.
std::vector<double> pairVectors(const std::vector<double>& rowVectors, int rows) {
  std::vector<double> v(6 * static_cast<size_t>((rows + 1) / 2), 0.0);
  std::copy(rowVectors.begin(), rowVectors.end(), v.begin());
  return v;
}

std::vector<float> run(const Store& s, const std::vector<int32_t>* pairs, const std::vector<double>& vectors,
                       const std::vector<float>& base) {
  std::vector<float> out(base.size(), -1.0f);
  const int count = pairs ? static_cast<int>(pairs->size()) : (s.rows + 1) / 2;
  addFixed16Pairs(s.codes.data(), s.scales.data(), s.n, s.rows, pairs ? pairs->data() : nullptr, count, vectors.data(),
                  base.data(), out.data());
  return out;
}

// Checks out against base + Σ_r value_r · vector_r in float64 on the float32 `values`, within
// the bound of the header for every point and axis; returns the worst error / bound.
double checkBound(const Store& s, const std::vector<float>& values, const std::vector<double>& rowVectors,
                  const std::vector<float>& base, const std::vector<float>& out, const std::vector<char>* rowsUsed = nullptr) {
  double worstRatio = 0;
  for (int p = 0; p < s.n; ++p)
    for (int k = 0; k < 3; ++k) {
      double exact = base[3 * p + k], bound = 0, magnitude = std::abs(base[3 * p + k]);
      for (int r = 0; r < s.rows; ++r) {
        if (rowsUsed && !(*rowsUsed)[r]) continue;
        const double v = rowVectors[3 * r + k];
        exact += static_cast<double>(values[static_cast<size_t>(r) * s.n + p]) * v;
        const double blockMax = static_cast<double>(s.scale(p, r)) * 32767;
        bound += blockMax * std::abs(v);
      }
      magnitude += bound;
      // The bound, plus float32 rounding of the sums (≈ 60 additions) and of the scales.
      const double allowed = kBoundFactor * bound * (1 + 1e-4) + 64 * 0x1p-24 * magnitude;
      const double error = std::abs(out[3 * p + k] - exact);
      EXPECT_LE(error, allowed) << "point " << p << " axis " << k;
      if (error > allowed) return error / allowed;
      if (allowed > 0) worstRatio = std::max(worstRatio, error / allowed);
    }
  return worstRatio;
}

class Fixed16Fixture : public ::testing::TestWithParam<MeshCagePair> {};

TEST_P(Fixed16Fixture, RandomCageMovesStayWithinTheStatedBound) {
  const TriangleMesh mesh = readObj(fixturePath(std::string(GetParam().mesh) + ".obj"));
  const TriangleMesh cage = readObj(fixturePath(std::string(GetParam().cage) + ".obj"));
  const int n = mesh.vertexCount(), c = cage.vertexCount(), t = cage.triangleCount(), rows = c + t;
  const std::vector<float> values = greenFast(mesh.vertices, cage);
  ASSERT_EQ(values.size(), static_cast<size_t>(n) * rows);
  // The float64 reference coordinates (the paper's formulas) at up to 400 of the points.
  const int step = std::max(1, n / 400);
  std::vector<double> sample;
  for (int p = 0; p < n; p += step) sample.insert(sample.end(), &mesh.vertices[3 * p], &mesh.vertices[3 * p] + 3);
  const int m = static_cast<int>(sample.size() / 3);
  const std::vector<double> reference = greenReference(sample, cage);
  ASSERT_EQ(reference.size(), static_cast<size_t>(m) * rows);
  const double diagonal = boundingBoxDiagonal(mesh.vertices);
  // Chunks of 2 blocks, as the page's bind requests are multiples of a block.
  const Store s = quantize(values, n, rows, 2 * kFixed16BlockPoints);
  // Every stored value within scale/2 of the float32 one, and the whole-set quantization equal.
  std::vector<float> back(values.size());
  dequantizeFixed16(s.codes.data(), s.scales.data(), n, rows, 0, rows, back.data());
  for (int r = 0; r < rows; ++r)
    for (int p = 0; p < n; ++p) {
      const size_t i = static_cast<size_t>(r) * n + p;
      ASSERT_LE(std::abs(double(back[i]) - values[i]), 0.5 * s.scale(p, r) * (1 + 1e-6) + 0x1p-24 * std::abs(back[i])) << r << " " << p;
    }
  EXPECT_EQ(quantize(values, n, rows, n).codes, s.codes);
  // One row per call (the scalar path) gives the same codes as pairs in one pass (the SIMD one).
  Store single(n, rows);
  for (int r = 0; r < rows; ++r)
    quantizeFixed16(values.data() + static_cast<size_t>(r) * n, n, r, 1, rows, n, single.codes.data(), 2 * n,
                    single.scales.data(), rows);
  EXPECT_EQ(single.codes, s.codes);
  EXPECT_EQ(single.scales, s.scales);

  std::vector<float> base(mesh.vertices.begin(), mesh.vertices.end());
  const int orientation = greenCageOrientation(cage.vertices.data(), cage.triangles.data(), t);
  std::mt19937 random(20261215);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worstRatio = 0, worstTruth = 0;
  for (int trial = 0; trial < 3; ++trial) {
    // Every cage vertex moved by up to 0.2 of the diagonal in a random direction.
    std::vector<double> posed = cage.vertices;
    for (int v = 0; v < c; ++v) {
      const double z = 2 * unit(random) - 1, a = 2 * M_PI * unit(random), r = std::sqrt(1 - z * z);
      const double m = 0.2 * diagonal * unit(random);
      posed[3 * v] += m * r * std::cos(a), posed[3 * v + 1] += m * r * std::sin(a), posed[3 * v + 2] += m * z;
    }
    std::vector<double> rowVectors(3 * static_cast<size_t>(rows));
    for (int i = 0; i < 3 * c; ++i) rowVectors[i] = posed[i] - cage.vertices[i];
    greenFaceVectors(cage.vertices.data(), posed.data(), cage.vertices.data(), cage.triangles.data(), orientation,
                     nullptr, t, rowVectors.data() + 3 * c);
    const std::vector<float> out = run(s, nullptr, pairVectors(rowVectors, rows), base);
    worstRatio = std::max(worstRatio, checkBound(s, values, rowVectors, base, out));
    // Against Σ φ v' + Σ ψ s n' on the float64 reference coordinates.
    const std::vector<double> now = faceVectors(cage, posed);
    for (int i = 0; i < m; ++i) {
      double x[3];
      combineGreen(reference, m, i, posed, now, x);
      for (int k = 0; k < 3; ++k) worstTruth = std::max(worstTruth, std::abs(x[k] - out[3 * i * step + k]));
    }

    // A partial update: the pairs of a few rows only (as a drag of some vertices does).
    std::vector<char> used(rows, 0);
    std::vector<int32_t> pairs;
    std::vector<double> partial;
    for (int r = static_cast<int>(trial); r < rows; r += 7) {
      const int q = r / 2;
      if (!pairs.empty() && pairs.back() == q) continue;
      pairs.push_back(q);
      for (int j = 0; j < 2; ++j) {
        const int row = 2 * q + j;
        const bool take = row < rows && (row == r || unit(random) < 0.5);
        if (take) used[row] = 1;
        for (int k = 0; k < 3; ++k) partial.push_back(take ? rowVectors[3 * row + k] : 0.0);
      }
    }
    const std::vector<float> partialOut = run(s, &pairs, partial, base);
    worstRatio = std::max(worstRatio, checkBound(s, values, rowVectors, base, partialOut, &used));
  }
  std::printf("[ fixed16  ] %s: worst error / stated bound %.3f; worst error vs float64 reference %.2e of the diagonal\n",
              GetParam().cage, worstRatio, worstTruth / diagonal);
  // The float16 store's tolerance on the same moves (tests/unit/green.test.ts).
  EXPECT_LT(worstTruth, 1e-4 * diagonal);
}

TEST_P(Fixed16Fixture, RestPoseIsTheBaseBitForBit) {
  const TriangleMesh mesh = readObj(fixturePath(std::string(GetParam().mesh) + ".obj"));
  const TriangleMesh cage = readObj(fixturePath(std::string(GetParam().cage) + ".obj"));
  const int n = mesh.vertexCount(), rows = cage.vertexCount() + cage.triangleCount();
  const Store s = quantize(greenFast(mesh.vertices, cage), n, rows, n);
  std::vector<float> base(mesh.vertices.begin(), mesh.vertices.end());
  const std::vector<double> zero(6 * static_cast<size_t>((rows + 1) / 2), 0.0);
  const std::vector<float> out = run(s, nullptr, zero, base);
  EXPECT_EQ(std::memcmp(out.data(), base.data(), 4 * base.size()), 0);
  const std::vector<int32_t> pairs = {0, 3, 5};
  const std::vector<float> some = run(s, &pairs, zero, base);
  EXPECT_EQ(std::memcmp(some.data(), base.data(), 4 * base.size()), 0);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Fixed16Fixture, ::testing::ValuesIn(fixturePairs()),
                         [](const auto& info) { return std::string(info.param.cage); });

// Extreme codes and coefficients: every value at its block's maximum (code ±32767) and
// vectors that put the group sums at their limit; int64 arithmetic on the same codes and
// rounded coefficients is the truth, so any int32 wrap-around would show as a huge error.
TEST(Fixed16, GroupSumsAtTheLimitDoNotOverflow) {
  const int n = kFixed16BlockPoints + 13, rows = 2 * kFixed16PairsPerFlush + 3;  // a partial block and group
  for (int sign : {1, -1}) {
    std::vector<float> values(static_cast<size_t>(rows) * n);
    for (int r = 0; r < rows; ++r)
      for (int p = 0; p < n; ++p) values[static_cast<size_t>(r) * n + p] = (r % 3 == 0 ? sign : 1) * 0.75f;
    const Store s = quantize(values, n, rows, kFixed16BlockPoints);
    std::vector<double> rowVectors(3 * rows);
    for (int r = 0; r < rows; ++r)
      rowVectors[3 * r] = 1e6, rowVectors[3 * r + 1] = (r % 2 ? -1 : 1) * 3e5, rowVectors[3 * r + 2] = r == 0 ? 1.0 : 1e-9;
    const std::vector<float> base(3 * n, 0.0f);
    const std::vector<float> out = run(s, nullptr, pairVectors(rowVectors, rows), base);
    for (int p = 0; p < n; ++p) {
      double exact[3] = {0, 0, 0};
      for (int r = 0; r < rows; ++r)
        for (int k = 0; k < 3; ++k) exact[k] += values[static_cast<size_t>(r) * n + p] * rowVectors[3 * r + k];
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(out[3 * p + k], exact[k], kBoundFactor * 0.75 * rows * 1e6 + 1.0) << p;
    }
    checkBound(s, values, rowVectors, base, out);
  }
}

// An odd row count over a partial last block, quantized in chunks both ways: the missing
// partner's codes are 0 (not what the chunk buffer held), the last row's scale 1/32767 (values 1).
TEST(Fixed16, OddRowCountsPadWithZeros) {
  const int n = 3 * kFixed16BlockPoints + 5, rows = 3;
  const Store s = quantize(std::vector<float>(static_cast<size_t>(rows) * n, 1.0f), n, rows, kFixed16BlockPoints);
  for (int p = 0; p < n; ++p) ASSERT_EQ(s.codes[2 * static_cast<size_t>(n) + 2 * p + 1], 0) << p;
  EXPECT_FLOAT_EQ(s.scale(n - 1, 2) * 32767, 1.0f);
}

// A row order (store row r from values row order[r]) gives exactly the store of the values
// permuted by hand: codes and scales alike.
TEST(Fixed16, RowOrderPicksTheSourceRows) {
  const int n = 2 * kFixed16BlockPoints + 7, rows = 5;
  std::vector<float> values(static_cast<size_t>(rows) * n);
  for (size_t i = 0; i < values.size(); ++i) values[i] = std::sin(0.37 * static_cast<double>(i)) * (1 + i % 5);
  const std::vector<int32_t> order = {3, 0, 4, 1, 2};
  std::vector<float> permuted(values.size());
  for (int r = 0; r < rows; ++r)
    std::copy_n(values.begin() + static_cast<size_t>(order[r]) * n, n, permuted.begin() + static_cast<size_t>(r) * n);
  const Store expected = quantize(permuted, n, rows, n);
  Store s(n, rows);
  quantizeFixed16(values.data(), n, 0, rows, rows, n, s.codes.data(), 2 * n, s.scales.data(), rows, order.data());
  EXPECT_EQ(s.codes, expected.codes);
  EXPECT_EQ(s.scales, expected.scales);
}

// A row that is 0 over a block (scale 0 there) and a face vector that is 0: both add nothing.
TEST(Fixed16, ZeroRowsAndZeroVectorsAddNothing) {
  const int n = 2 * kFixed16BlockPoints, rows = 4;
  std::vector<float> values(static_cast<size_t>(rows) * n, 0.0f);
  for (int p = kFixed16BlockPoints; p < n; ++p) values[p] = 0.5f;  // row 0, second block only
  const Store s = quantize(values, n, rows, n);
  EXPECT_EQ(s.scale(0, 0), 0.0f);
  std::vector<float> base(3 * n);
  for (int i = 0; i < 3 * n; ++i) base[i] = 0.1f * i;
  const std::vector<double> vectors = {2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const std::vector<float> out = run(s, nullptr, vectors, base);
  for (int p = 0; p < n; ++p) {
    EXPECT_EQ(out[3 * p + 1], base[3 * p + 1]);
    EXPECT_NEAR(out[3 * p], base[3 * p] + (p < kFixed16BlockPoints ? 0.0 : 1.0), 1e-4) << p;
  }
}

}  // namespace
}  // namespace cagedeform::testing
