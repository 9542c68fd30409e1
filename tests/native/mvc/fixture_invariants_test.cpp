// Invariants of the optimized MVC weights of every fixture mesh vertex in its cage: partition
// of unity, linear precision, interpolation at cage vertices, affine invariance, finiteness,
// independence of the cage's orientation.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "mvc_test_util.h"

namespace cagedeform::testing {
namespace {

struct PairData {
  TriangleMesh mesh, cage;
  std::vector<float> weights;  // #C by #P for all mesh vertices
  double diagonal = 0;
};

const PairData& pairData(const MeshCagePair& pair) {
  static std::map<std::string, std::unique_ptr<PairData>> cache;
  auto& slot = cache[pair.cage];
  if (!slot) {
    slot = std::make_unique<PairData>();
    slot->mesh = readObj(fixturePath(std::string(pair.mesh) + ".obj"));
    slot->cage = readObj(fixturePath(std::string(pair.cage) + ".obj"));
    slot->weights = fastWeights(slot->mesh.vertices, slot->cage);
    slot->diagonal = boundingBoxDiagonal(slot->mesh.vertices);
  }
  return *slot;
}

class MvcFixture : public ::testing::TestWithParam<MeshCagePair> {};

TEST_P(MvcFixture, WeightsAreFiniteAndSumToOne) {
  const PairData& d = pairData(GetParam());
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount();
  ASSERT_EQ(d.weights.size(), static_cast<size_t>(n) * c);
  double worst = 0;
  for (int p = 0; p < n; ++p) {
    double sum = 0;
    for (int v = 0; v < c; ++v) {
      const float w = d.weights[static_cast<size_t>(v) * n + p];
      ASSERT_TRUE(std::isfinite(w)) << "point " << p << " vertex " << v;
      sum += w;
    }
    worst = std::max(worst, std::abs(sum - 1.0));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST_P(MvcFixture, LinearPrecisionAtEveryMeshVertex) {
  const PairData& d = pairData(GetParam());
  const int n = d.mesh.vertexCount();
  double worst = 0;
  for (int p = 0; p < n; ++p) {
    double x[3];
    combine(d.weights, n, p, d.cage.vertices, x);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(x[k] - d.mesh.vertices[3 * p + k]));
  }
  EXPECT_LE(worst, 1e-5 * d.diagonal);
}

TEST_P(MvcFixture, AffineMapOfTheCageMovesTheMeshByTheSameMap) {
  const PairData& d = pairData(GetParam());
  // A rotation, a shear, non-uniform scale and a large translation.
  const double a[3][3] = {{0.8, -0.6, 0.3}, {0.6, 0.8, 0.1}, {0.05, 0.2, 1.7}};
  const double b[3] = {125.0, -40.0, 7.5};
  auto map = [&](const double* x, double* y) {
    for (int i = 0; i < 3; ++i) y[i] = a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] + b[i];
  };
  std::vector<double> moved(d.cage.vertices.size());
  for (int v = 0; v < d.cage.vertexCount(); ++v) map(&d.cage.vertices[3 * v], &moved[3 * v]);
  const int n = d.mesh.vertexCount();
  double worst = 0;
  for (int p = 0; p < n; ++p) {
    double got[3], expected[3];
    combine(d.weights, n, p, moved, got);
    map(&d.mesh.vertices[3 * p], expected);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] - expected[k]));
  }
  EXPECT_LE(worst, 1e-5 * d.diagonal);
}

TEST_P(MvcFixture, CageVertexGetsWeightOneAtItself) {
  const PairData& d = pairData(GetParam());
  const int c = d.cage.vertexCount();
  const std::vector<float> w = fastWeights(d.cage.vertices, d.cage);
  ASSERT_EQ(w.size(), static_cast<size_t>(c) * c);
  for (int p = 0; p < c; ++p)
    for (int v = 0; v < c; ++v) ASSERT_EQ(w[static_cast<size_t>(v) * c + p], v == p ? 1.0f : 0.0f) << p << "," << v;
}

TEST_P(MvcFixture, OrientationFlipGivesTheSameWeights) {
  const PairData& d = pairData(GetParam());
  // Every 7th mesh vertex keeps this test short; the others are covered above.
  std::vector<double> points;
  for (int p = 0; p < d.mesh.vertexCount(); p += 7) points.insert(points.end(), &d.mesh.vertices[3 * p], &d.mesh.vertices[3 * p + 3]);
  const std::vector<int32_t> flipped = flippedTriangles(d.cage.triangles);
  const std::vector<float> a = fastWeights(points, d.cage), b = fastWeights(points, d.cage, &flipped);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  float worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  EXPECT_LT(worst, 1e-6f);
}

TEST_P(MvcFixture, SubRangeGivesTheSameBlockAsTheWholeSet) {
  const PairData& d = pairData(GetParam());
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount();
  const int first = n / 3, count = std::min(n - first, 1001);  // odd count: a partial SIMD batch
  std::vector<double> sub(d.mesh.vertices.begin() + 3 * first, d.mesh.vertices.begin() + 3 * (first + count));
  const std::vector<float> block = fastWeights(sub, d.cage);
  ASSERT_EQ(block.size(), static_cast<size_t>(count) * c);
  for (int v = 0; v < c; ++v)
    for (int p = 0; p < count; ++p)
      ASSERT_EQ(block[static_cast<size_t>(v) * count + p], d.weights[static_cast<size_t>(v) * n + first + p]);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, MvcFixture, ::testing::ValuesIn(fixturePairs()),
                         [](const ::testing::TestParamInfo<MeshCagePair>& info) { return std::string(info.param.cage); });

}  // namespace
}  // namespace cagedeform::testing
