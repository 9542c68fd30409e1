// Shrinking edge flips (flip_cage.h) on real generated cages: the cage keeps every promise
// (closed, manifold, outward, enclosing, no intersections), its vertices do not move, and its
// volume (by evaluateCage, an independent computation) does not grow.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "cage/cage_quality.h"
#include "cage/flip_cage.h"
#include "cage/generate_cage.h"
#include "cage/mesh_components.h"
#include "cage_expectations.h"
#include "test_support.h"

namespace cagedeform {
namespace {

class FlipToShrink : public ::testing::TestWithParam<const char*> {};

TEST_P(FlipToShrink, KeepsTheCageValidAndDoesNotGrowIt) {
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(GetParam()));
  CageParams params;
  params.targetFaces = 300;
  params.generatorVersion = 4;  // no flips of its own
  TriangleMesh cage;
  CageTimings timings;
  ASSERT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  CageQuality before;
  testing::expectEnclosingCage(mesh, cage, &before);

  std::vector<Vec3> meshPoints(mesh.vertexCount()), V(cage.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
    meshPoints[v] = Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
  for (int v = 0; v < cage.vertexCount(); ++v)
    V[v] = Vec3(cage.vertices[3 * v], cage.vertices[3 * v + 1], cage.vertices[3 * v + 2]);
  std::vector<std::array<int32_t, 3>> F(cage.triangleCount());
  for (int f = 0; f < cage.triangleCount(); ++f)
    F[f] = {cage.triangles[3 * f], cage.triangles[3 * f + 1], cage.triangles[3 * f + 2]};
  TriangleBvh bvh;
  bvh.build(meshPoints, mesh.triangles);
  std::vector<Vec3> representatives;
  for (int32_t v : componentRepresentatives(mesh.vertexCount(), mesh.triangles)) representatives.push_back(meshPoints[v]);
  FlipStats stats;
  const std::vector<Vec3> V0 = V;
  ASSERT_EQ(flipToShrink(bvh, representatives, touchTolerance(mesh), 0.2, 4, V, F, stats, Progress{}), Status::Ok);
  EXPECT_GT(stats.flips, 0);
  ASSERT_EQ(V.size(), V0.size());
  EXPECT_EQ(std::memcmp(V.data(), V0.data(), V.size() * sizeof(Vec3)), 0) << "flips move no vertex";
  ASSERT_EQ(static_cast<int>(F.size()), cage.triangleCount());

  TriangleMesh flipped = cage;
  for (size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) flipped.triangles[3 * f + k] = F[f][k];
  EXPECT_NE(flipped.triangles, cage.triangles);
  CageQuality after;
  testing::expectEnclosingCage(mesh, flipped, &after);
  EXPECT_LT(after.volumeRatio, before.volumeRatio);
  std::printf("    %s: %d flips, volume ratio %.4f -> %.4f\n", GetParam(), stats.flips, before.volumeRatio, after.volumeRatio);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FlipToShrink, ::testing::Values("cow.obj", "man.obj", "camel.obj"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           const std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace cagedeform
