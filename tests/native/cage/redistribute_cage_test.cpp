// Face-budget redistribution (redistribute_cage.h) on real generated cages: midpoint splits
// leave the cage's shape exactly as it was (same enclosed volume by evaluateCage, same
// promises), the edges chosen share no triangle and come by decreasing gap, and the rounds
// return a cage at or under the target that keeps every promise and is no larger than the
// one given (evaluateCage's volume, an independent computation).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "cage/cage_quality.h"
#include "cage/generate_cage.h"
#include "cage/mesh_components.h"
#include "cage/redistribute_cage.h"
#include "cage_expectations.h"
#include "generated_cage_fixture.h"
#include "test_support.h"

namespace cagedeform {
namespace {

using Generated = testing::GeneratedCage;
const auto generated = testing::generatedCage;

TriangleMesh asMesh(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F) {
  TriangleMesh m;
  for (const Vec3& p : V) m.vertices.insert(m.vertices.end(), {p.x(), p.y(), p.z()});
  for (const auto& t : F) m.triangles.insert(m.triangles.end(), t.begin(), t.end());
  return m;
}

TEST(RedistributeFaces, ChosenEdgesShareNoTriangleAndComeByDecreasingGap) {
  const Generated g = generated("man.obj", 300);
  const auto edges = edgesWithLargestGap(g.bvh, g.V, g.F, 30);
  ASSERT_EQ(edges.size(), 30u);
  std::set<int32_t> triangles;
  double previous = INFINITY;
  for (const auto& e : edges) {
    int shared = 0;
    double area = 0.0;
    for (int32_t f = 0; f < static_cast<int32_t>(g.F.size()); ++f) {
      const auto& t = g.F[f];
      const bool hasA = t[0] == e[0] || t[1] == e[0] || t[2] == e[0];
      const bool hasB = t[0] == e[1] || t[1] == e[1] || t[2] == e[1];
      if (!(hasA && hasB)) continue;
      ++shared;
      EXPECT_TRUE(triangles.insert(f).second) << "triangle " << f << " holds two chosen edges";
      area += 0.5 * (g.V[t[1]] - g.V[t[0]]).cross(g.V[t[2]] - g.V[t[0]]).norm();
    }
    EXPECT_EQ(shared, 2);
    const double gap = std::sqrt(g.bvh.squaredDistance(0.5 * (g.V[e[0]] + g.V[e[1]]))) * area;
    EXPECT_LE(gap, previous * (1 + 1e-12));
    EXPECT_GT(gap, 0.0);
    previous = gap;
  }
}

TEST(RedistributeFaces, MidpointSplitsKeepTheCageExactly) {
  const Generated g = generated("cow.obj", 300);
  std::vector<Vec3> V = g.V;
  std::vector<std::array<int32_t, 3>> F = g.F;
  const auto edges = edgesWithLargestGap(g.bvh, V, F, 20);
  ASSERT_TRUE(splitEdgesAtMidpoints(edges, V, F));
  EXPECT_EQ(V.size(), g.V.size() + edges.size());
  EXPECT_EQ(F.size(), g.F.size() + 2 * edges.size());
  for (size_t e = 0; e < edges.size(); ++e) EXPECT_EQ(V[g.V.size() + e], 0.5 * (g.V[edges[e][0]] + g.V[edges[e][1]]));
  CageQuality before, after;
  testing::expectEnclosingCage(g.mesh, g.cage, &before);
  testing::expectEnclosingCage(g.mesh, asMesh(V, F), &after);
  EXPECT_NEAR(after.volumeRatio, before.volumeRatio, 1e-12);
  EXPECT_NEAR(after.hausdorff, before.hausdorff, 2 * kHausdorffTolerance);
  // An edge whose triangle already holds a chosen edge, or a pair that is no edge: refused, untouched.
  std::vector<std::array<int32_t, 2>> twice = {edges[0], edges[0]};
  std::vector<Vec3> V2 = g.V;
  std::vector<std::array<int32_t, 3>> F2 = g.F;
  EXPECT_FALSE(splitEdgesAtMidpoints(twice, V2, F2));
  EXPECT_FALSE(splitEdgesAtMidpoints({{0, 0}}, V2, F2));
  EXPECT_EQ(V2, g.V);
  EXPECT_EQ(F2, g.F);
}

class Redistribute : public ::testing::TestWithParam<const char*> {};

TEST_P(Redistribute, KeepsEveryPromiseAndDoesNotGrowTheCage) {
  const Generated g = generated(GetParam(), 300);
  CageQuality before;
  testing::expectEnclosingCage(g.mesh, g.cage, &before);
  RedistributeOptions options;
  options.rounds = 2;
  options.splitFraction = 0.05;
  options.tighten.clearance = 1e-4 * g.bvh.bounds().diagonal();
  options.tighten.sweeps = 2;
  options.tighten.towardNearest = true;
  options.tighten.slide = 0.2;
  std::vector<Vec3> V = g.V;
  std::vector<std::array<int32_t, 3>> F = g.F;
  RedistributeStats stats;
  ASSERT_EQ(redistributeFaces(g.bvh, g.reps, touchTolerance(g.mesh), 300, options, V, F, stats, Progress{}), Status::Ok);
  EXPECT_LE(F.size(), 300u);
  CageQuality after;
  testing::expectEnclosingCage(g.mesh, asMesh(V, F), &after);
  if (stats.rounds == 0) {
    EXPECT_EQ(V, g.V);
    EXPECT_EQ(F, g.F);
  } else {
    EXPECT_LT(after.volumeRatio, before.volumeRatio);
    EXPECT_EQ(stats.splits, stats.rounds * 15);
  }
  std::printf("    %s: %d rounds, volume ratio %.4f -> %.4f\n", GetParam(), stats.rounds, before.volumeRatio, after.volumeRatio);
  // Deterministic.
  std::vector<Vec3> V2 = g.V;
  std::vector<std::array<int32_t, 3>> F2 = g.F;
  ASSERT_EQ(redistributeFaces(g.bvh, g.reps, touchTolerance(g.mesh), 300, options, V2, F2, stats, Progress{}), Status::Ok);
  EXPECT_EQ(V2, V);
  EXPECT_EQ(F2, F);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Redistribute, ::testing::Values("man.obj", "camel.obj", "spot.obj"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           const std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace cagedeform
