// Exact triangle/box overlap against a brute-force oracle: dense point sampling of random
// triangles (any sample inside the box proves an overlap) and constructed separated cases.
#include <gtest/gtest.h>

#include <random>

#include "cage/triangle_box_overlap.h"

namespace cagedeform {
namespace {

Vec3 randomPoint(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Vec3(u(rng), u(rng), u(rng));
}

bool boxContains(const Vec3& c, const Vec3& h, const Vec3& p) {
  return ((p - c).cwiseAbs() - h).maxCoeff() <= 0.0;
}

// Samples the triangle on a barycentric lattice; true when some sample lies in the box.
bool sampledOverlap(const Vec3& c, const Vec3& h, const Vec3& a, const Vec3& b, const Vec3& d, int steps) {
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; i + j <= steps; ++j) {
      const double u = static_cast<double>(i) / steps, v = static_cast<double>(j) / steps;
      if (boxContains(c, h, a + u * (b - a) + v * (d - a))) return true;
    }
  return false;
}

class TriangleBoxOracle : public ::testing::TestWithParam<unsigned> {};

TEST_P(TriangleBoxOracle, SampledPointInsideImpliesOverlap) {
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> size(0.2, 1.5);
  int sampledHits = 0, satHits = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 c = randomPoint(rng, 1.0);
    const Vec3 h(size(rng), size(rng), size(rng));
    const Vec3 a = randomPoint(rng, 3.0), b = randomPoint(rng, 3.0), d = randomPoint(rng, 3.0);
    const bool sat = triangleBoxOverlap(c, h, a, b, d);
    EXPECT_EQ(TriangleBoxTester(a, b, d).overlaps(c, h), sat) << "trial " << trial;  // the batched form
    const bool sampled = sampledOverlap(c, h, a, b, d, 60);
    sampledHits += sampled;
    satHits += sat;
    if (sampled) EXPECT_TRUE(sat) << "trial " << trial;
  }
  // The oracle must have exercised both outcomes.
  EXPECT_GT(sampledHits, 20);
  EXPECT_LT(satHits, 400);
}

TEST_P(TriangleBoxOracle, SeparatedByAPlaneMeansNoOverlap) {
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> unit(-1.0, 1.0), gap(1e-6, 0.5);
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 c = randomPoint(rng, 1.0);
    const Vec3 h(0.5 + 0.5 * std::abs(unit(rng)), 0.5 + 0.5 * std::abs(unit(rng)), 0.5 + 0.5 * std::abs(unit(rng)));
    Vec3 n(unit(rng), unit(rng), unit(rng));
    if (n.norm() < 1e-3) continue;
    n.normalize();
    // Plane n.x = support + gap: the box lies entirely below it.
    const double support = n.dot(c) + h.dot(n.cwiseAbs());
    const double offset = support + gap(rng);
    Vec3 corner[3];
    for (Vec3& p : corner) {
      Vec3 q = randomPoint(rng, 3.0);
      q += (offset - n.dot(q) + 2.0 * std::abs(unit(rng))) * n;  // push above the plane
      p = q;
    }
    EXPECT_FALSE(triangleBoxOverlap(c, h, corner[0], corner[1], corner[2])) << "trial " << trial;
    EXPECT_FALSE(TriangleBoxTester(corner[0], corner[1], corner[2]).overlaps(c, h)) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, TriangleBoxOracle, ::testing::Values(1u, 42u, 2024u, 77777u),
                         [](const ::testing::TestParamInfo<unsigned>& info) {
                           return "seed" + std::to_string(info.param);
                         });

TEST(TriangleBoxOverlap, TouchingCountsAndNearMissDoesNot) {
  const Vec3 c(0, 0, 0), h(1, 1, 1);
  // A triangle lying in the face plane x = 1 touches the closed box.
  EXPECT_TRUE(triangleBoxOverlap(c, h, Vec3(1, 0, 0), Vec3(1, 3, 0), Vec3(1, 0, 3)));
  EXPECT_FALSE(triangleBoxOverlap(c, h, Vec3(1 + 1e-9, 0, 0), Vec3(1 + 1e-9, 3, 0), Vec3(1 + 1e-9, 0, 3)));
  // In the plane x + y = 2.1, diagonal to the box: only the triangle normal separates it.
  EXPECT_FALSE(triangleBoxOverlap(c, h, Vec3(2.1, 0, -5), Vec3(0, 2.1, -5), Vec3(0, 2.1, 5)));
  EXPECT_TRUE(triangleBoxOverlap(c, h, Vec3(1.9, 0, -5), Vec3(0, 1.9, -5), Vec3(0, 1.9, 5)));
  // A large triangle through the box whose corners are all outside.
  EXPECT_TRUE(triangleBoxOverlap(c, h, Vec3(-10, -10, 0), Vec3(10, -10, 0), Vec3(0, 10, 0)));
  // Degenerate triangles: a segment through the box, a point outside.
  EXPECT_TRUE(triangleBoxOverlap(c, h, Vec3(-5, 0.5, 0.5), Vec3(5, 0.5, 0.5), Vec3(5, 0.5, 0.5)));
  EXPECT_FALSE(triangleBoxOverlap(c, h, Vec3(2, 2, 2), Vec3(2, 2, 2), Vec3(2, 2, 2)));
}

}  // namespace
}  // namespace cagedeform
