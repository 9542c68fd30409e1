// At 300 target faces the cage keeps limbs apart: the man's legs from each other and his arms
// from the torso, the horse's four legs. "Apart" is defined from the mesh alone: the mesh is
// cut into thin slabs across its up axis; inside a slab, the vertices' coordinates along one
// horizontal axis are sorted, and every empty interval wider than a fraction of the diagonal
// (the air between two legs, or between an arm and the body) gives a probe point at its
// middle, its other coordinate the mean of the two vertices bounding the interval. Probes the
// mesh itself encloses are dropped. A cage face spanning such a gap puts the probe inside the
// cage, so every probe must have cage winding number < 0.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

#include "cage/generate_cage.h"
#include "cage/winding_number.h"
#include "cage_expectations.h"
#include "test_support.h"

namespace cagedeform {
namespace {

struct GapProbes {
  std::vector<Vec3> points;
};

std::vector<Vec3> positionsOf(const TriangleMesh& m) {
  std::vector<Vec3> p(m.vertexCount());
  for (int v = 0; v < m.vertexCount(); ++v) p[v] = Vec3(m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]);
  return p;
}

std::vector<std::array<int32_t, 3>> facesOf(const TriangleMesh& m) {
  std::vector<std::array<int32_t, 3>> f(m.triangleCount());
  for (int t = 0; t < m.triangleCount(); ++t) f[t] = {m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]};
  return f;
}

// Probes in the gaps along `across` in slabs across `up` between heights lo and hi (fractions
// of the mesh's extent along `up`), for gaps wider than `minGap` of the diagonal.
std::vector<Vec3> gapProbes(const TriangleMesh& mesh, int up, int across, double lo, double hi, double minGap) {
  const std::vector<Vec3> V = positionsOf(mesh);
  Aabb box;
  for (const Vec3& p : V) box.extend(p);
  const int other = 3 - up - across;
  const double height = box.hi[up] - box.lo[up], diagonal = box.diagonal();
  const double slab = 0.005 * height;
  std::vector<Vec3> probes;
  for (double h = box.lo[up] + lo * height; h <= box.lo[up] + hi * height; h += 2.0 * slab) {
    std::vector<Vec3> in;
    for (const Vec3& p : V)
      if (std::abs(p[up] - h) < slab) in.push_back(p);
    std::sort(in.begin(), in.end(), [&](const Vec3& a, const Vec3& b) { return a[across] < b[across]; });
    for (size_t k = 0; k + 1 < in.size(); ++k) {
      if (in[k + 1][across] - in[k][across] <= minGap * diagonal) continue;
      Vec3 q;
      q[up] = h;
      q[across] = 0.5 * (in[k][across] + in[k + 1][across]);
      q[other] = 0.5 * (in[k][other] + in[k + 1][other]);
      probes.push_back(q);
    }
  }
  const std::vector<Vec3> P = V;
  const auto F = facesOf(mesh);
  probes.erase(std::remove_if(probes.begin(), probes.end(), [&](const Vec3& q) { return windingNumberDirect(P, F, q) >= 0.5; }),
               probes.end());
  return probes;
}

// Number of probes the cage encloses.
int enclosedProbes(const TriangleMesh& cage, const std::vector<Vec3>& probes) {
  const std::vector<Vec3> P = positionsOf(cage);
  const auto F = facesOf(cage);
  int count = 0;
  for (const Vec3& q : probes) count += windingNumberDirect(P, F, q) >= 0.5;
  return count;
}

TriangleMesh cageAt300(const TriangleMesh& mesh) {
  CageParams params;
  params.targetFaces = 300;
  TriangleMesh cage;
  CageTimings timings;
  EXPECT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  testing::expectEnclosingCage(mesh, cage);
  EXPECT_LE(cage.triangleCount(), 300);
  return cage;
}

// Man (Z up, arms hanging beside the body, X across the body): his legs are apart from the
// soles to below the crotch (0-35 % of his height), his arms apart from the torso from the
// hips to the armpits (52-66 %).
TEST(LimbSeparation, ManAt300FacesKeepsLegsAndArmsApart) {
  const TriangleMesh mesh = testing::readObj(testing::fixturePath("man.obj"));
  const std::vector<Vec3> legs = gapProbes(mesh, 2, 0, 0.02, 0.35, 0.04);
  const std::vector<Vec3> arms = gapProbes(mesh, 2, 0, 0.52, 0.66, 0.04);
  ASSERT_GE(legs.size(), 20u);
  ASSERT_GE(arms.size(), 10u);
  const TriangleMesh cage = cageAt300(mesh);
  EXPECT_EQ(enclosedProbes(cage, legs), 0) << "of " << legs.size() << " probes between the legs";
  EXPECT_EQ(enclosedProbes(cage, arms), 0) << "of " << arms.size() << " probes between arms and torso";
}

// Horse (tests/fixtures/horse.obj, the 2,400-vertex Horse_2 of ../shared/data/seed, tests only:
// no licence stated; Y up, X along the body, Z across): below the belly (2-34 % of its height)
// the four legs are apart across the body (left from right) and along it (front from back).
TEST(LimbSeparation, HorseAt300FacesKeepsItsFourLegsApart) {
  const TriangleMesh mesh = testing::readObj(testing::fixturePath("horse.obj"));
  const std::vector<Vec3> across = gapProbes(mesh, 1, 2, 0.02, 0.34, 0.03);
  const std::vector<Vec3> along = gapProbes(mesh, 1, 0, 0.02, 0.34, 0.03);
  ASSERT_GE(across.size(), 10u);
  ASSERT_GE(along.size(), 10u);
  const TriangleMesh cage = cageAt300(mesh);
  EXPECT_EQ(enclosedProbes(cage, across), 0) << "of " << across.size() << " probes between left and right legs";
  EXPECT_EQ(enclosedProbes(cage, along), 0) << "of " << along.size() << " probes between front and back legs";
}

}  // namespace
}  // namespace cagedeform
