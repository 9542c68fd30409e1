// The masked shrink-wrap of Regenerate region (shrink_region.h) on generated cages subdivided
// 1-to-4 everywhere: the vertices outside the mask keep their positions bit for bit and the faces
// with no masked corner their corners (flips only rewrite faces around masked vertices), the cage
// keeps every promise (closed, manifold, outward, enclosing, no intersections, checked by
// evaluateCage), the masked vertices come closer to the mesh, and a cage whose region already
// touches the mesh is refused with nothing moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "cage/cage_quality.h"
#include "cage/generate_cage.h"
#include "cage/shrink_region.h"
#include "cage/triangle_bvh.h"
#include "cage_expectations.h"
#include "test_support.h"

namespace cagedeform {
namespace {

struct Fixture {
  TriangleMesh mesh, cage;
  std::vector<uint8_t> movable;
};

// The mesh's generated cage, subdivided; movable: the vertices on the +x side of the centre.
Fixture makeFixture(const char* name) {
  Fixture fx;
  fx.mesh = testing::readObj(testing::fixturePath(name));
  CageParams params;
  params.targetFaces = 300;
  TriangleMesh coarse;
  CageTimings timings;
  EXPECT_EQ(generateCage(fx.mesh, params, coarse, timings), Status::Ok);
  fx.cage = testing::subdivided(coarse);  // the whole cage: conforming
  double lo = 1e300, hi = -1e300;
  for (int v = 0; v < fx.cage.vertexCount(); ++v) {
    lo = std::min(lo, fx.cage.vertices[3 * v]);
    hi = std::max(hi, fx.cage.vertices[3 * v]);
  }
  fx.movable.resize(fx.cage.vertexCount());
  for (int v = 0; v < fx.cage.vertexCount(); ++v) fx.movable[v] = fx.cage.vertices[3 * v] > 0.5 * (lo + hi);
  return fx;
}

double meanDistance(const TriangleMesh& mesh, const TriangleMesh& cage, const std::vector<uint8_t>& movable) {
  std::vector<Vec3> P(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v) P[v] = Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
  TriangleBvh bvh;
  bvh.build(P, mesh.triangles);
  double sum = 0.0;
  int count = 0;
  for (int v = 0; v < cage.vertexCount(); ++v) {
    if (!movable[v]) continue;
    Triangle3 nearest;
    sum += std::sqrt(bvh.squaredDistance(Vec3(cage.vertices[3 * v], cage.vertices[3 * v + 1], cage.vertices[3 * v + 2]), nearest));
    ++count;
  }
  return sum / count;
}

class ShrinkRegion : public ::testing::TestWithParam<const char*> {};

TEST_P(ShrinkRegion, MovesOnlyTheMaskedVerticesAndKeepsTheCageValid) {
  Fixture fx = makeFixture(GetParam());
  testing::expectEnclosingCage(fx.mesh, fx.cage);
  const TriangleMesh before = fx.cage;
  RegionShrinkResult result;
  ASSERT_EQ(shrinkRegion(fx.mesh, fx.movable, fx.cage, RegionShrinkOptions(), result, Progress{}), Status::Ok);
  EXPECT_FALSE(result.refused());
  EXPECT_GT(result.moves, 0);
  ASSERT_EQ(fx.cage.triangles.size(), before.triangles.size());
  for (int f = 0; f < before.triangleCount(); ++f) {  // faces with no movable corner: the same, in the same slot
    const int32_t* t = &before.triangles[3 * f];
    if (!fx.movable[t[0]] && !fx.movable[t[1]] && !fx.movable[t[2]])
      EXPECT_TRUE(std::equal(t, t + 3, &fx.cage.triangles[3 * f])) << "face " << f << " has no movable corner but changed";
  }
  int moved = 0;
  for (int v = 0; v < fx.cage.vertexCount(); ++v) {
    const bool same = std::memcmp(&fx.cage.vertices[3 * v], &before.vertices[3 * v], 3 * sizeof(double)) == 0;
    if (!fx.movable[v]) EXPECT_TRUE(same) << "vertex " << v << " is not in the mask but moved";
    moved += !same;
  }
  EXPECT_GT(moved, 0);
  testing::expectEnclosingCage(fx.mesh, fx.cage);
  const double d0 = meanDistance(fx.mesh, before, fx.movable), d1 = meanDistance(fx.mesh, fx.cage, fx.movable);
  EXPECT_LT(d1, d0);
  std::printf("    %s: %d of %d vertices movable, %d moved, %d flips, mean distance %.5f -> %.5f\n", GetParam(),
              static_cast<int>(std::count(fx.movable.begin(), fx.movable.end(), 1)), fx.cage.vertexCount(), moved, result.flips, d0, d1);
  // Deterministic: the same input gives the same cage.
  TriangleMesh again = before;
  RegionShrinkResult second;
  ASSERT_EQ(shrinkRegion(fx.mesh, fx.movable, again, RegionShrinkOptions(), second, Progress{}), Status::Ok);
  EXPECT_EQ(again.vertices, fx.cage.vertices);
  EXPECT_EQ(again.triangles, fx.cage.triangles);
}

TEST_P(ShrinkRegion, RefusesARegionTouchingTheMeshAndMovesNothing) {
  Fixture fx = makeFixture(GetParam());
  // A movable cage vertex pushed onto a mesh vertex: its faces touch the mesh.
  int v = 0;
  while (!fx.movable[v]) ++v;
  for (int k = 0; k < 3; ++k) fx.cage.vertices[3 * v + k] = fx.mesh.vertices[k];
  const TriangleMesh before = fx.cage;
  RegionShrinkResult result;
  ASSERT_EQ(shrinkRegion(fx.mesh, fx.movable, fx.cage, RegionShrinkOptions(), result, Progress{}), Status::Ok);
  EXPECT_TRUE(result.refused());
  EXPECT_GT(result.touchingFaces, 0);
  EXPECT_EQ(result.moves, 0);
  EXPECT_EQ(fx.cage.vertices, before.vertices);
  EXPECT_EQ(fx.cage.triangles, before.triangles);
}

TEST(ShrinkRegionArguments, RefusesAMaskOfTheWrongSizeAndAnOpenCage) {
  Fixture fx = makeFixture("cow.obj");
  RegionShrinkResult result;
  std::vector<uint8_t> shortMask(fx.movable.begin(), fx.movable.end() - 1);
  EXPECT_EQ(shrinkRegion(fx.mesh, shortMask, fx.cage, RegionShrinkOptions(), result, Progress{}), Status::InvalidArgument);
  TriangleMesh open = fx.cage;
  open.triangles.resize(open.triangles.size() - 3);
  EXPECT_EQ(shrinkRegion(fx.mesh, fx.movable, open, RegionShrinkOptions(), result, Progress{}), Status::OpenCage);
  // Cancelling at the first report leaves the cage as it was.
  const TriangleMesh before = fx.cage;
  Progress stop{[](void*, int, double) { return false; }, nullptr, 0};
  EXPECT_EQ(shrinkRegion(fx.mesh, fx.movable, fx.cage, RegionShrinkOptions(), result, stop), Status::Cancelled);
  EXPECT_EQ(fx.cage.vertices, before.vertices);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, ShrinkRegion, ::testing::Values("cow.obj", "man.obj"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           const std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace cagedeform
