// The optimized Green kernel against the plain evaluation of the paper's Algorithm 1
// (green_reference.h) on seeded random points strictly inside the cage, and on the mesh
// vertices the app deforms.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "green_test_util.h"

namespace cagedeform::testing {
namespace {

// `count` points uniformly in the cage's box that the winding number puts inside the cage.
std::vector<double> interiorPoints(const TriangleMesh& cage, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < cage.vertices.size(); ++i)
    lo[i % 3] = std::min(lo[i % 3], cage.vertices[i]), hi[i % 3] = std::max(hi[i % 3], cage.vertices[i]);
  std::vector<double> points;
  while (static_cast<int>(points.size() / 3) < count) {
    std::vector<double> batch;
    for (int s = 0; s < count; ++s)
      for (int k = 0; k < 3; ++k) batch.push_back(lo[k] + unit(rng) * (hi[k] - lo[k]));
    const std::vector<char> inside = insideCage(batch, cage);
    for (int s = 0; s < count && static_cast<int>(points.size() / 3) < count; ++s)
      if (inside[s]) points.insert(points.end(), &batch[3 * s], &batch[3 * s + 3]);
  }
  return points;
}

// Worst |fast − reference| of φ relative to the point's Σ|φ| (≥ 1), and of ψ relative to the
// cage diagonal.
void expectAgreement(const std::vector<double>& points, const TriangleMesh& cage, double tolerance) {
  const std::vector<float> fast = greenFast(points, cage);
  const std::vector<double> reference = greenReference(points, cage);
  ASSERT_EQ(fast.size(), reference.size());
  ASSERT_FALSE(fast.empty());
  const int n = static_cast<int>(points.size() / 3), c = cage.vertexCount(), t = cage.triangleCount();
  const double diagonal = boundingBoxDiagonal(cage.vertices);
  double worstPhi = 0, worstPsi = 0;
  for (int p = 0; p < n; ++p) {
    double scale = 0, diff = 0;
    for (int v = 0; v < c; ++v) {
      const size_t i = static_cast<size_t>(v) * n + p;
      scale += std::abs(reference[i]);
      diff = std::max(diff, std::abs(fast[i] - reference[i]));
    }
    worstPhi = std::max(worstPhi, diff / scale);
    for (int f = 0; f < t; ++f) {
      const size_t i = static_cast<size_t>(c + f) * n + p;
      worstPsi = std::max(worstPsi, std::abs(fast[i] - reference[i]) / diagonal);
    }
  }
  std::printf("[ oracle  ] %d points: worst φ error %.3g of Σ|φ|, worst ψ error %.3g of the diagonal\n", n, worstPhi, worstPsi);
  EXPECT_LT(worstPhi, tolerance);
  EXPECT_LT(worstPsi, tolerance);
}

TEST(GreenOracle, RandomInteriorPointsSpotSeed1101) {
  const TriangleMesh cage = readObj(fixturePath("spot_cage200.obj"));
  expectAgreement(interiorPoints(cage, 800, 1101), cage, 5e-7);
}

TEST(GreenOracle, RandomInteriorPointsManSeed1202) {
  const TriangleMesh cage = readObj(fixturePath("man_cage320.obj"));
  expectAgreement(interiorPoints(cage, 800, 1202), cage, 5e-7);
}

TEST(GreenOracle, RandomInteriorPointsOfAUnitCubeSeed1303) {
  expectAgreement(interiorPoints(unitCube(), 500, 1303), unitCube(), 5e-7);
}

TEST(GreenOracle, InteriorMeshVerticesOfEveryFixtureSeed1404) {
  std::mt19937 rng(1404);
  for (const MeshCagePair& pair : fixturePairs()) {
    const TriangleMesh mesh = readObj(fixturePath(std::string(pair.mesh) + ".obj"));
    const TriangleMesh cage = readObj(fixturePath(std::string(pair.cage) + ".obj"));
    std::vector<double> candidates, points;
    for (int s = 0; s < 400; ++s) {
      const int p = static_cast<int>(rng() % mesh.vertexCount());
      candidates.insert(candidates.end(), &mesh.vertices[3 * p], &mesh.vertices[3 * p + 3]);
    }
    const std::vector<char> inside = insideCage(candidates, cage);
    for (size_t s = 0; s < inside.size(); ++s)
      if (inside[s]) points.insert(points.end(), &candidates[3 * s], &candidates[3 * s + 3]);
    SCOPED_TRACE(pair.cage);
    expectAgreement(points, cage, 5e-7);
  }
}

}  // namespace
}  // namespace cagedeform::testing
