// The faster forms of the cage edits' queries give the answers of the plain forms they
// replace, which is what keeps a generator version's cages the same bit for bit:
//  - TriangleTester::intersects(b) == trianglesIntersect(a, b, tolerance);
//  - MeshContactQuery::hits(t) == triangleHitsMesh(mesh, t) over a walk of queries, where
//    the remembered contact is sometimes still touching and sometimes not (a contact whose
//    path fails a node test while the pair test passes needs a gap within ~1e-9 of the
//    tolerance: random queries do not reach it, the code checks the path all the same);
//  - a TriangleBvh kept current by update() finds exactly the triangles whose current
//    bounds overlap a box (brute force over the triangles);
//  - TriangleBvh::build(V, T) makes the tree build() makes of the corner triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "cage/mesh_intersection.h"
#include "cage/triangle_bvh.h"
#include "cage/triangle_intersection.h"
#include "test_support.h"

namespace cagedeform {
namespace {

Vec3 randomPoint(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Vec3(u(rng), u(rng), u(rng));
}

Triangle3 randomTriangle(std::mt19937& rng, const Vec3& centre, double size) {
  return {{centre + randomPoint(rng, size), centre + randomPoint(rng, size), centre + randomPoint(rng, size)}};
}

TEST(TriangleTester, AnswersAsTrianglesIntersectOnRandomDegenerateAndTouchingPairs) {
  std::mt19937 rng(7);
  int hits = 0, misses = 0;
  for (int i = 0; i < 20000; ++i) {
    Triangle3 a = randomTriangle(rng, Vec3::Zero(), 1.0);
    Triangle3 b = randomTriangle(rng, randomPoint(rng, 1.5), 1.0);
    const Vec3 n = (a.p[1] - a.p[0]).cross(a.p[2] - a.p[0]).normalized();
    switch (i % 5) {
      case 1:  // a sliver
        a.p[2] = a.p[1] + 1e-12 * (a.p[2] - a.p[1]);
        break;
      case 2:  // b in a's plane
        for (Vec3& p : b.p) p -= n.dot(p - a.p[0]) * n;
        break;
      case 3:  // b touching a at a corner
        b.p[0] = a.p[i % 3];
        break;
      case 4: {  // b's corner over a's interior, about the tolerance off a's plane, the rest higher:
        // only a's normal separates them
        const double d = std::uniform_real_distribution<double>(0.0, 3e-9)(rng);
        b.p[0] = (a.p[0] + a.p[1] + a.p[2]) / 3.0 + d * n;
        for (int k = 1; k < 3; ++k) {
          const Vec3 r = randomPoint(rng, 1.0);
          b.p[k] = b.p[0] + r + (std::abs(n.dot(r)) + 0.5 - n.dot(r)) * n;
        }
        break;
      }
      default:
        break;
    }
    const double tolerance = (i % 2) ? 1e-9 : 0.0;
    const bool expected = trianglesIntersect(a, b, tolerance);
    EXPECT_EQ(TriangleTester(a, tolerance).intersects(b), expected) << "pair " << i;
    ++(expected ? hits : misses);
  }
  EXPECT_GT(hits, 1000);  // both answers are exercised
  EXPECT_GT(misses, 1000);
}

TEST(MeshContactQuery, AnswersAsTriangleHitsMeshOverAWalkOfQueries) {
  const TriangleMesh mesh = testing::readObj(testing::fixturePath("bunny-small.obj"));
  std::vector<Triangle3> triangles(mesh.triangleCount());
  Aabb box;
  for (int f = 0; f < mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[3 * f + k];
      triangles[f].p[k] = Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
      box.extend(triangles[f].p[k]);
    }
  TriangleBvh bvh;
  bvh.build(triangles);
  const double size = 0.03 * box.diagonal(), tolerance = 1e-9 * box.diagonal();
  MeshContactQuery query(bvh);
  std::mt19937 rng(11);
  // A walk: small steps around mesh vertices (the same contact again, or a near miss), and
  // jumps elsewhere, so the remembered path is tried both when it holds and when it does not.
  Vec3 centre = triangles[0].p[0];
  int hits = 0, misses = 0;
  for (int i = 0; i < 4000; ++i) {
    if (i % 10 == 0) centre = triangles[rng() % triangles.size()].p[rng() % 3] + randomPoint(rng, size);
    centre += randomPoint(rng, 0.2 * size);
    const Triangle3 t = randomTriangle(rng, centre, (i % 3 == 0 ? 0.1 : 1.0) * size);
    const bool expected = triangleHitsMesh(bvh, t, tolerance);
    EXPECT_EQ(query.hits(t, tolerance), expected) << "query " << i;
    ++(expected ? hits : misses);
  }
  EXPECT_GT(hits, 400);
  EXPECT_GT(misses, 400);
}

TEST(TriangleBvhUpdate, FindsExactlyTheTrianglesWhoseCurrentBoundsOverlap) {
  std::mt19937 rng(5);
  std::vector<Triangle3> current(600);
  std::vector<int32_t> ids(current.size());
  for (size_t k = 0; k < current.size(); ++k) {
    current[k] = randomTriangle(rng, randomPoint(rng, 10.0), 0.5);
    ids[k] = static_cast<int32_t>(100 + k);  // ids other than the slots
  }
  TriangleBvh bvh;
  bvh.build(current, ids);
  bvh.enableUpdates();
  std::vector<int32_t> slotOf(100 + current.size(), -1);
  for (int32_t k = 0; k < bvh.size(); ++k) slotOf[bvh.ids()[k]] = k;
  for (int round = 0; round < 300; ++round) {
    // Move a few triangles, some far: the boxes on their paths must grow and shrink with them.
    for (int m = 0; m < 5; ++m) {
      const size_t k = rng() % current.size();
      current[k] = randomTriangle(rng, (m == 0 ? randomPoint(rng, 10.0) : current[k].p[0]), 0.5);
      bvh.update(slotOf[ids[k]], current[k]);
    }
    Aabb query;
    query.extend(randomPoint(rng, 10.0));
    query = query.inflated(1.5);
    std::vector<int32_t> found, expected;
    bvh.traverse([&](const Aabb& node) { return node.overlaps(query); },
                 [&](int32_t id, const Triangle3& t) {
                   EXPECT_EQ(t.p[0], current[id - 100].p[0]);  // the stored corners are the current ones
                   if (triangleBounds(t).overlaps(query)) found.push_back(id);
                   return true;
                 });
    for (size_t k = 0; k < current.size(); ++k)
      if (triangleBounds(current[k]).overlaps(query)) expected.push_back(ids[k]);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected) << "round " << round;
  }
  // The root box is exactly the bounds of the current triangles.
  Aabb all;
  for (const Triangle3& t : current) all.extend(triangleBounds(t));
  EXPECT_EQ(bvh.bounds().lo, all.lo);
  EXPECT_EQ(bvh.bounds().hi, all.hi);
}

TEST(TriangleBvhIndexedBuild, MakesTheTreeOfTheCornerTriangles) {
  for (const char* name : {"bunny-small.obj", "spot.obj", "man.obj"}) {
    const TriangleMesh mesh = testing::readObj(testing::fixturePath(name));
    std::vector<Vec3> V(mesh.vertexCount());
    for (int v = 0; v < mesh.vertexCount(); ++v)
      V[v] = Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
    std::vector<Triangle3> corners(mesh.triangleCount());
    for (int f = 0; f < mesh.triangleCount(); ++f)
      for (int k = 0; k < 3; ++k) corners[f].p[k] = V[mesh.triangles[3 * f + k]];
    TriangleBvh byCorners, byIndex;
    byCorners.build(corners);
    byIndex.build(V, mesh.triangles);
    ASSERT_EQ(byIndex.nodes().size(), byCorners.nodes().size()) << name;
    for (size_t i = 0; i < byCorners.nodes().size(); ++i) {
      const TriangleBvh::Node &a = byCorners.nodes()[i], &b = byIndex.nodes()[i];
      EXPECT_TRUE(a.first == b.first && a.count == b.count && a.box.lo == b.box.lo && a.box.hi == b.box.hi) << name << " node " << i;
    }
    EXPECT_EQ(byIndex.ids(), byCorners.ids()) << name;
    for (int k = 0; k < byCorners.size(); ++k)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(byIndex.triangles()[k].p[c], byCorners.triangles()[k].p[c]) << name << " slot " << k;
  }
}

}  // namespace
}  // namespace cagedeform
