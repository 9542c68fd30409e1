// Joint optimisation of the cage's vertices (optimize_cage.h) on real generated cages: every
// cage it returns keeps every promise (evaluateCage, an independent check), has the same
// triangles, encloses no more volume (evaluateCage's volume ratio) and less whenever an
// iteration was kept, keeps the clearance at every vertex it moved, is deterministic, and
// nothing changes with no iterations or when cancelled at once.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "cage/cage_quality.h"
#include "cage/generate_cage.h"
#include "cage/mesh_components.h"
#include "cage/optimize_cage.h"
#include "cage_expectations.h"
#include "generated_cage_fixture.h"
#include "test_support.h"

namespace cagedeform {
namespace {

using Generated = testing::GeneratedCage;
const auto generated = testing::generatedCage;

TriangleMesh withPositions(const TriangleMesh& cage, const std::vector<Vec3>& V) {
  TriangleMesh m = cage;
  for (size_t v = 0; v < V.size(); ++v)
    for (int k = 0; k < 3; ++k) m.vertices[3 * v + k] = V[v][k];
  return m;
}

double volumeOf(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F) {
  double sum = 0.0;
  for (const auto& t : F) sum += V[t[0]].dot(V[t[1]].cross(V[t[2]]));
  return sum / 6.0;
}

OptimizeOptions optionsFor(const Generated& g) {
  OptimizeOptions options;
  options.iterations = 6;
  options.clearance = 1e-3 * g.bvh.bounds().diagonal();
  return options;
}

class Optimize : public ::testing::TestWithParam<const char*> {};

TEST_P(Optimize, KeepsEveryPromiseAndShrinksTheCage) {
  const Generated g = generated(GetParam(), 300);
  CageQuality before;
  testing::expectEnclosingCage(g.mesh, g.cage, &before);
  const OptimizeOptions options = optionsFor(g);
  std::vector<Vec3> V = g.V;
  OptimizeStats stats;
  ASSERT_EQ(optimizeCage(g.bvh, g.reps, touchTolerance(g.mesh), options, V, g.F, stats, Progress{}), Status::Ok);
  CageQuality after;
  testing::expectEnclosingCage(g.mesh, withPositions(g.cage, V), &after);
  EXPECT_GT(stats.kept, 0) << "no iteration shrank the cage";
  EXPECT_LT(after.volumeRatio, before.volumeRatio);
  EXPECT_NEAR(stats.volumeAfter, volumeOf(V, g.F), 1e-12 * std::abs(stats.volumeAfter));
  EXPECT_NEAR(stats.volumeBefore, volumeOf(g.V, g.F), 1e-12 * std::abs(stats.volumeBefore));
  int moved = 0;
  for (size_t v = 0; v < V.size(); ++v) {
    if (V[v] == g.V[v]) continue;
    ++moved;
    EXPECT_GE(std::sqrt(g.bvh.squaredDistance(V[v])), options.clearance) << "vertex " << v;
  }
  EXPECT_GT(moved, 0);
  std::printf("    %s: %d of %d iterations kept, %d vertices moved, volume ratio %.4f -> %.4f\n", GetParam(), stats.kept,
              stats.iterations, moved, before.volumeRatio, after.volumeRatio);
  std::vector<Vec3> again = g.V;
  ASSERT_EQ(optimizeCage(g.bvh, g.reps, touchTolerance(g.mesh), options, again, g.F, stats, Progress{}), Status::Ok);
  EXPECT_EQ(again, V);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Optimize, ::testing::Values("man.obj", "knight.obj", "spot.obj"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           const std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

TEST(OptimizeCage, NoIterationsOrCancelledLeavesTheCageAlone) {
  const Generated g = generated("cow.obj", 300);
  OptimizeOptions options = optionsFor(g);
  OptimizeStats stats;
  std::vector<Vec3> V = g.V;
  options.iterations = 0;
  ASSERT_EQ(optimizeCage(g.bvh, g.reps, touchTolerance(g.mesh), options, V, g.F, stats, Progress{}), Status::Ok);
  EXPECT_EQ(V, g.V);
  EXPECT_EQ(stats.iterations, 0);
  options.iterations = 6;
  const Progress cancel{[](void*, int, double) { return false; }, nullptr, 0};
  EXPECT_EQ(optimizeCage(g.bvh, g.reps, touchTolerance(g.mesh), options, V, g.F, stats, cancel), Status::Cancelled);
  EXPECT_EQ(V, g.V);
}

}  // namespace
}  // namespace cagedeform
