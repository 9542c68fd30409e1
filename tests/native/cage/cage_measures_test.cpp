// The tightness measures of the cage report against closed-form values and dense sampling:
// enclosed volume (divergence theorem), directed surface distance (branch and bound), and
// evaluateCage's meanDistance / hausdorff / volumeRatio on a scaled copy of a mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "cage/cage_quality.h"
#include "cage/enclosed_volume.h"
#include "cage/point_triangle_distance.h"
#include "cage/surface_distance.h"
#include "test_support.h"

namespace cagedeform {
namespace {

// Axis-aligned cube [-h, h]^3 (plus `offset`) as 12 outward triangles.
std::vector<Triangle3> cube(double h, const Vec3& offset = Vec3::Zero()) {
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Triangle3> out;
  const auto corner = [&](int c) -> Vec3 { return offset + h * Vec3(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0); };
  for (const auto& q : faces) {
    out.push_back({{corner(q[0]), corner(q[1]), corner(q[2])}});
    out.push_back({{corner(q[0]), corner(q[2]), corner(q[3])}});
  }
  return out;
}

TriangleBvh bvhOf(const std::vector<Triangle3>& t) {
  TriangleBvh b;
  b.build(t);
  return b;
}

TEST(EnclosedVolume, CubeIsExactAnywhereAndSignedByOrientation) {
  EXPECT_NEAR(enclosedVolume(cube(1.0)), 8.0, 1e-12);
  EXPECT_NEAR(enclosedVolume(cube(0.5, Vec3(3, -7, 11))), 1.0, 1e-10);  // origin outside: still exact
  std::vector<Triangle3> inward = cube(1.0);
  for (Triangle3& t : inward) std::swap(t.p[1], t.p[2]);
  EXPECT_NEAR(enclosedVolume(inward), -8.0, 1e-12);
}

TEST(DirectedSurfaceDistance, NestedCubesGiveTheClosedFormValues) {
  // The distance to the outer cube is 1 all over the inner faces, the worst case for the
  // bound: the tolerance alone sets how deep the faces are split.
  const std::vector<Triangle3> inner = cube(1.0), outer = cube(2.0);
  const double tol = 1e-9;
  // Outer corners are farthest from the inner cube: |(2,2,2) - (1,1,1)| = sqrt(3).
  EXPECT_NEAR(directedSurfaceDistance(outer, bvhOf(inner), tol), std::sqrt(3.0), tol);
  // Every inner point is exactly 1 from the nearest outer face.
  EXPECT_NEAR(directedSurfaceDistance(inner, bvhOf(outer), tol), 1.0, tol);
}

// The maximum of the distance over a triangle interior, not at its corners: a large flat
// square above a small bump in its middle, far from it at the edges only.
TEST(DirectedSurfaceDistance, FindsInteriorMaximaAndAgreesWithDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Triangle3> target;
  for (int k = 0; k < 6; ++k) target.push_back({{Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)),
                                                 Vec3(u(rng), u(rng), u(rng))}});
  // One big triangle whose corners are all close to target corners, interior farther away.
  const std::vector<Triangle3> from = {{{target[0].p[0], target[1].p[1], target[2].p[2]}}};
  const TriangleBvh bvh = bvhOf(target);
  const double tol = 1e-5;
  const double h = directedSurfaceDistance(from, bvh, tol);
  double sampled = 0.0;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const Vec3 p = from[0].p[0] + (from[0].p[1] - from[0].p[0]) * (double(i) / n) +
                     (from[0].p[2] - from[0].p[0]) * (double(j) / n);
      sampled = std::max(sampled, std::sqrt(bvh.squaredDistance(p)));
    }
  EXPECT_GT(sampled, 1e-3);  // the corners alone would give 0
  EXPECT_LE(sampled, h + tol + 1e-12);
  // h is a measured distance, so it cannot exceed the true maximum; the grid is within its
  // spacing of the true maximum.
  const double spacing = 2.0 * 3.5 / n;
  EXPECT_LE(h, sampled + spacing);
}

// The indexed overload (each vertex measured once) is the triangle-list one with shared
// corners: on fixture mesh/cage pairs, in both directions, visiting the triangles in a seeded
// random order, the two agree bit for bit; a vertex no triangle uses is ignored.
TEST(DirectedSurfaceDistance, IndexedSurfaceMatchesTheTriangleListBitForBit) {
  const std::pair<const char*, const char*> pairs[] = {{"spot.obj", "spot_cage200.obj"},
                                                       {"diplodocus.obj", "diplodocus_cage200.obj"},
                                                       {"man.obj", "man_cage320.obj"}};
  std::mt19937 rng(12);
  for (const auto& [meshName, cageName] : pairs) {
    const TriangleMesh a = testing::readObj(testing::fixturePath(meshName));
    const TriangleMesh b = testing::readObj(testing::fixturePath(cageName));
    for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
      std::vector<Vec3> points(from->vertexCount());
      for (int v = 0; v < from->vertexCount(); ++v)
        points[v] = Vec3(from->vertices[3 * v], from->vertices[3 * v + 1], from->vertices[3 * v + 2]);
      points.push_back(Vec3(1e3, -1e3, 1e3));  // used by no triangle: must not count
      std::vector<int32_t> natural(from->triangleCount());
      for (int f = 0; f < from->triangleCount(); ++f) natural[f] = f;
      std::vector<int32_t> order = natural;
      std::shuffle(order.begin(), order.end(), rng);
      const auto listOf = [&](const std::vector<int32_t>& visit) {
        std::vector<Triangle3> list;
        for (const int32_t f : visit)
          list.push_back({{points[from->triangles[3 * f]], points[from->triangles[3 * f + 1]],
                           points[from->triangles[3 * f + 2]]}});
        return list;
      };
      std::vector<Triangle3> target;
      for (int f = 0; f < to->triangleCount(); ++f) {
        const auto p = [&](int c) {
          const int v = to->triangles[3 * f + c];
          return Vec3(to->vertices[3 * v], to->vertices[3 * v + 1], to->vertices[3 * v + 2]);
        };
        target.push_back({{p(0), p(1), p(2)}});
      }
      const TriangleBvh bvh = bvhOf(target);
      const double tol = 1e-3 * bvh.bounds().diagonal();
      const double expected = directedSurfaceDistance(listOf(order), bvh, tol);
      EXPECT_GT(expected, 0.0) << meshName;
      EXPECT_EQ(directedSurfaceDistance(points, from->triangles, order, bvh, tol), expected) << meshName;
      EXPECT_EQ(directedSurfaceDistance(points, from->triangles, {}, bvh, tol),
                directedSurfaceDistance(listOf(natural), bvh, tol))
          << meshName;
    }
  }
}

// A dense mesh against its cage, where almost every vertex is settled by a target triangle
// within the bound (its edges are far shorter than the tolerance) instead of an exact search:
// still the triangle-list result bit for bit, in input order and in a shuffled order.
TEST(DirectedSurfaceDistance, DenseMeshSettledByBoundsMatchesTheTriangleListBitForBit) {
  const TriangleMesh mesh = testing::subdivided(testing::subdivided(testing::readObj(testing::fixturePath("spot.obj"))));
  const TriangleMesh cage = testing::readObj(testing::fixturePath("spot_cage200.obj"));
  ASSERT_GT(mesh.vertexCount(), 40000);
  std::vector<Vec3> points(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
    points[v] = Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
  std::vector<Triangle3> target;
  for (int f = 0; f < cage.triangleCount(); ++f) {
    Triangle3 t;
    for (int c = 0; c < 3; ++c) {
      const int v = cage.triangles[3 * f + c];
      t.p[c] = Vec3(cage.vertices[3 * v], cage.vertices[3 * v + 1], cage.vertices[3 * v + 2]);
    }
    target.push_back(t);
  }
  const TriangleBvh bvh = bvhOf(target);
  std::vector<int32_t> order(mesh.triangleCount());
  for (int f = 0; f < mesh.triangleCount(); ++f) order[f] = f;
  std::mt19937 rng(5);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) std::shuffle(order.begin(), order.end(), rng);
    std::vector<Triangle3> list;
    for (const int32_t f : order) list.push_back({{points[mesh.triangles[3 * f]], points[mesh.triangles[3 * f + 1]], points[mesh.triangles[3 * f + 2]]}});
    for (const double tol : {1e-3, 1e-4}) {
      const double t = tol * bvh.bounds().diagonal();
      const double expected = directedSurfaceDistance(list, bvh, t);
      EXPECT_GT(expected, 0.0);
      EXPECT_EQ(directedSurfaceDistance(points, mesh.triangles, order, bvh, t), expected) << "pass " << pass << ", tolerance " << tol;
    }
  }
}

TEST(EvaluateCage, ScaledCopyOfAClosedMeshHasTheCubedVolumeRatio) {
  const TriangleMesh mesh = testing::readObj(testing::fixturePath("spot.obj"));
  Aabb box;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    box.extend(Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]));
  const double s = 1.25;
  TriangleMesh cage = mesh;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) cage.vertices[3 * v + k] = box.center()[k] + s * (mesh.vertices[3 * v + k] - box.center()[k]);
  CageQuality q;
  ASSERT_EQ(evaluateCage(mesh, cage, q), Status::Ok);
  EXPECT_NEAR(q.volumeRatio, s * s * s, 1e-9);
  // Hausdorff dominates the mean, and both directions are at most the largest vertex move.
  double maxMove = 0.0, meanMove = 0.0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const Vec3 p(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
    maxMove = std::max(maxMove, (s - 1.0) * (p - box.center()).norm());
    meanMove += (s - 1.0) * (p - box.center()).norm();
  }
  const double d = box.diagonal();
  EXPECT_GT(q.meanDistance, 0.0);
  EXPECT_LE(q.meanDistance, meanMove / mesh.vertexCount() / d + 1e-12);
  EXPECT_GE(q.hausdorff, q.meanDistance);
  EXPECT_LE(q.hausdorff, maxMove / d + 1e-9);
}

}  // namespace
}  // namespace cagedeform
