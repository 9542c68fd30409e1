// The optimized kernel against the plain reference loop of the paper, on seeded random points
// of every kind: inside and outside the cage, exactly on cage vertices, edges and faces, in
// face planes outside the face, and far away.
#include <gtest/gtest.h>

#include <random>

#include "mvc_test_util.h"

namespace cagedeform::testing {
namespace {

enum class Kind { Box, OnVertex, OnEdge, OnFace, PlaneOutsideFace, NearPlaneOutsideFace, Outside, FarAway };

// Points of one kind for `cage`, from a fixed seed.
std::vector<double> samplePoints(const TriangleMesh& cage, Kind kind, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < cage.vertices.size(); ++i)
    lo[i % 3] = std::min(lo[i % 3], cage.vertices[i]), hi[i % 3] = std::max(hi[i % 3], cage.vertices[i]);
  const double diagonal = boundingBoxDiagonal(cage.vertices);
  auto corner = [&](int t, int i) { return &cage.vertices[3 * cage.triangles[3 * t + i]]; };
  std::vector<double> points;
  for (int s = 0; s < count; ++s) {
    double x[3];
    const int t = static_cast<int>(unit(rng) * cage.triangleCount()) % cage.triangleCount();
    const double* a = corner(t, 0);
    const double* b = corner(t, 1);
    const double* c = corner(t, 2);
    switch (kind) {
      case Kind::Box:
        for (int k = 0; k < 3; ++k) x[k] = lo[k] + unit(rng) * (hi[k] - lo[k]);
        break;
      case Kind::OnVertex:
        for (int k = 0; k < 3; ++k) x[k] = a[k];
        break;
      case Kind::OnEdge: {
        const double u = unit(rng);
        for (int k = 0; k < 3; ++k) x[k] = (1 - u) * a[k] + u * b[k];
        break;
      }
      case Kind::OnFace: {
        double u = unit(rng), v = unit(rng);
        if (u + v > 1) u = 1 - u, v = 1 - v;
        for (int k = 0; k < 3; ++k) x[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
        break;
      }
      case Kind::PlaneOutsideFace:
      case Kind::NearPlaneOutsideFace: {
        // Beyond edge (b, c): barycentric (1 − u − v, u, v) with u + v in (1.05, 1.5).
        const double sum = 1.05 + 0.45 * unit(rng), share = unit(rng);
        const double u = sum * share, v = sum * (1 - share);
        for (int k = 0; k < 3; ++k) x[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
        if (kind == Kind::NearPlaneOutsideFace) {
          // Then off the plane by 2e-8 to 2e-5 diagonals: just above the kernel's tolerance,
          // where the edge angles cancel and their errors are amplified the most.
          double n[3] = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                         (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                         (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
          const double h = diagonal * 2e-8 * std::pow(10.0, 3 * unit(rng)) * (unit(rng) < 0.5 ? -1 : 1);
          const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
          for (int k = 0; k < 3; ++k) x[k] += h * n[k] / norm;
        }
        break;
      }
      case Kind::Outside:
        for (int k = 0; k < 3; ++k) x[k] = lo[k] + (3 * unit(rng) - 1) * (hi[k] - lo[k]);
        break;
      case Kind::FarAway: {
        double d[3], norm = 0;
        for (double& dk : d) dk = 2 * unit(rng) - 1, norm += dk * dk;
        const double r = diagonal * (5 + 10 * unit(rng)) / std::sqrt(norm);
        for (int k = 0; k < 3; ++k) x[k] = 0.5 * (lo[k] + hi[k]) + r * d[k];
        break;
      }
    }
    points.insert(points.end(), x, x + 3);
  }
  return points;
}

// |fast − reference| per weight, relative to the point's Σ|reference weight| (≥ 1).
double worstDifference(const std::vector<double>& points, const TriangleMesh& cage) {
  const std::vector<float> fast = fastWeights(points, cage);
  const std::vector<double> reference = referenceWeights(points, cage);
  EXPECT_EQ(fast.size(), reference.size());
  if (fast.size() != reference.size() || fast.empty()) return INFINITY;
  const int n = static_cast<int>(points.size() / 3), c = cage.vertexCount();
  double worst = 0;
  for (int p = 0; p < n; ++p) {
    double scale = 0, diff = 0;
    for (int v = 0; v < c; ++v) {
      const size_t i = static_cast<size_t>(v) * n + p;
      scale += std::abs(reference[i]);
      diff = std::max(diff, std::abs(fast[i] - reference[i]));
    }
    worst = std::max(worst, diff / scale);
  }
  return worst;
}

void expectAgreement(Kind kind, int count, uint32_t seed, double tolerance) {
  for (const MeshCagePair& pair : {fixturePairs()[0], fixturePairs()[3]}) {
    const TriangleMesh cage = readObj(fixturePath(std::string(pair.cage) + ".obj"));
    EXPECT_LT(worstDifference(samplePoints(cage, kind, count, seed), cage), tolerance) << pair.cage;
  }
}

TEST(MvcOracle, RandomPointsInTheCageBoxSeed101) { expectAgreement(Kind::Box, 1500, 101, 5e-7); }
TEST(MvcOracle, PointsExactlyOnCageVerticesSeed202) { expectAgreement(Kind::OnVertex, 200, 202, 1e-7); }
TEST(MvcOracle, PointsOnCageEdgesSeed303) { expectAgreement(Kind::OnEdge, 300, 303, 5e-7); }
TEST(MvcOracle, PointsOnCageFacesSeed404) { expectAgreement(Kind::OnFace, 300, 404, 5e-7); }
TEST(MvcOracle, PointsInFacePlanesOutsideTheFaceSeed505) { expectAgreement(Kind::PlaneOutsideFace, 300, 505, 5e-7); }
TEST(MvcOracle, PointsNearFacePlanesOutsideTheFaceSeed909) {
  expectAgreement(Kind::NearPlaneOutsideFace, 600, 909, 5e-7);
}
TEST(MvcOracle, PointsOutsideTheCageSeed606) { expectAgreement(Kind::Outside, 1000, 606, 5e-7); }
// 5–15 diagonals away. Further out the problem itself is ill-conditioned: front and back
// faces cancel, and rounding p − x already perturbs the geometry by ε·distance, so the
// reference, this kernel and an atan2 evaluation agree only to ~1e-5 at 40 diagonals.
TEST(MvcOracle, PointsFarAwaySeed707) { expectAgreement(Kind::FarAway, 300, 707, 1e-5); }

TEST(MvcOracle, MeshVerticesOfEveryFixtureSeed808) {
  // 300 random mesh vertices per pair: the points the app actually deforms.
  std::mt19937 rng(808);
  for (const MeshCagePair& pair : fixturePairs()) {
    const TriangleMesh mesh = readObj(fixturePath(std::string(pair.mesh) + ".obj"));
    const TriangleMesh cage = readObj(fixturePath(std::string(pair.cage) + ".obj"));
    std::vector<double> points;
    for (int s = 0; s < 300; ++s) {
      const int p = static_cast<int>(rng() % mesh.vertexCount());
      points.insert(points.end(), &mesh.vertices[3 * p], &mesh.vertices[3 * p + 3]);
    }
    EXPECT_LT(worstDifference(points, cage), 5e-7) << pair.cage;
  }
}

}  // namespace
}  // namespace cagedeform::testing
