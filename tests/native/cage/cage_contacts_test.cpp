// The live checks of edit cage mode against evaluateCage and against themselves: the outside
// count agrees with evaluateCage's inside fraction and the crossing triangles with its
// intersection count (> 0 exactly when some triangle crosses), and an incremental check after
// a vertex move gives exactly the full check's answer while testing fewer mesh vertices.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cage/cage_contacts.h"
#include "cage/cage_quality.h"

namespace cagedeform {
namespace {

// A UV sphere of radius r: closed, outward.
TriangleMesh sphere(double r, int rings, int segments) {
  TriangleMesh m;
  m.vertices = {0, 0, r};
  for (int i = 1; i < rings; ++i) {
    const double t = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double p = 2 * M_PI * j / segments;
      m.vertices.insert(m.vertices.end(), {r * std::sin(t) * std::cos(p), r * std::sin(t) * std::sin(p), r * std::cos(t)});
    }
  }
  m.vertices.insert(m.vertices.end(), {0, 0, -r});
  const int south = 1 + (rings - 1) * segments;
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.triangles.insert(m.triangles.end(), {0, at(1, j), at(1, j + 1)});
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) m.triangles.insert(m.triangles.end(), {south, at(rings - 1, j + 1), at(rings - 1, j)});
  return m;
}

int count(const std::vector<uint8_t>& flags) {
  int n = 0;
  for (uint8_t f : flags) n += f;
  return n;
}

TEST(CageContacts, AgreesWithEvaluateCageAndIsIncrementalExactly) {
  const TriangleMesh mesh = sphere(1.0, 40, 60);
  TriangleMesh cage = sphere(1.3, 8, 12);
  CageContacts live, fresh;
  ASSERT_EQ(live.prepare(mesh), Status::Ok);
  ASSERT_EQ(fresh.prepare(mesh), Status::Ok);
  std::vector<uint8_t> outside, crossing, outside2, crossing2;
  ASSERT_EQ(live.check(cage, outside, crossing), Status::Ok);
  EXPECT_EQ(count(outside), 0);
  EXPECT_EQ(count(crossing), 0);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, cage.vertexCount() - 1);
  std::uniform_real_distribution<double> radius(0.5, 1.25);
  int sawOutside = 0, sawCrossing = 0;
  for (int step = 0; step < 30; ++step) {
    // Move one cage vertex along its ray: inside the mesh at radius < 1 (then the mesh pokes out).
    const int v = pick(rng);
    const double x = cage.vertices[3 * v], y = cage.vertices[3 * v + 1], z = cage.vertices[3 * v + 2];
    const double s = radius(rng) / std::sqrt(x * x + y * y + z * z);
    for (int k = 0; k < 3; ++k) cage.vertices[3 * v + k] *= s;
    ASSERT_EQ(live.check(cage, outside, crossing), Status::Ok);
    ASSERT_EQ(fresh.check(cage, outside2, crossing2, false), Status::Ok);
    EXPECT_EQ(outside, outside2);
    EXPECT_EQ(crossing, crossing2);
    EXPECT_LT(live.lastTestedVertices(), mesh.vertexCount());
    CageQuality q;
    ASSERT_EQ(evaluateCage(mesh, cage, q), Status::Ok);
    EXPECT_EQ(count(outside), mesh.vertexCount() - static_cast<int>(std::lround(q.insideFraction * mesh.vertexCount())));
    EXPECT_EQ(count(crossing) > 0, q.intersections > 0);
    sawOutside += count(outside) > 0;
    sawCrossing += count(crossing) > 0;
  }
  EXPECT_GT(sawOutside, 0);
  EXPECT_GT(sawCrossing, 0);
}

TEST(CageContacts, RefusesACheckBeforePrepare) {
  CageContacts c;
  std::vector<uint8_t> a, b;
  EXPECT_EQ(c.check(sphere(1, 4, 6), a, b), Status::InvalidArgument);
}

}  // namespace
}  // namespace cagedeform
