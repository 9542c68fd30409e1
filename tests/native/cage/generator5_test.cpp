// Generator 5: s_F only chooses the face count (then the cage is made as for that target), and
// the symmetry option makes cages whose vertices pair with their reflections (mirror editing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "cage/generate_cage.h"
#include "cage/aabb.h"
#include "cage_expectations.h"
#include "test_support.h"

namespace cagedeform {
namespace {

TriangleMesh generate(const TriangleMesh& mesh, int version, double sparseness, int faces, int symmetry = -1) {
  CageParams params;
  params.generatorVersion = version;
  params.sparseness = sparseness;
  params.targetFaces = faces;
  params.symmetryAxis = symmetry;
  TriangleMesh cage;
  CageTimings timings;
  EXPECT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  return cage;
}

bool sameBytes(const TriangleMesh& a, const TriangleMesh& b) {
  return a.vertices.size() == b.vertices.size() && a.triangles == b.triangles &&
         std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(double)) == 0;
}

class SparsenessAsTarget : public ::testing::TestWithParam<std::pair<const char*, double>> {};

// The face count is the one the old pipeline returned at that s_F; the cage is bit for bit the
// one made for that target count, and so as tight as a target-count cage.
TEST_P(SparsenessAsTarget, IsTheTargetPipelineAtTheOldFaceCount) {
  const auto [name, sparseness] = GetParam();
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(name));
  const TriangleMesh old = generate(mesh, 4, sparseness, 0);
  const TriangleMesh bySparseness = generate(mesh, 5, sparseness, 0);
  const TriangleMesh byFaces = generate(mesh, 5, 0.5, old.triangleCount());
  EXPECT_TRUE(sameBytes(bySparseness, byFaces));
  EXPECT_LE(bySparseness.triangleCount(), old.triangleCount());
  CageQuality q, qOld;
  testing::expectEnclosingCage(mesh, bySparseness, &q);
  ASSERT_EQ(evaluateCage(mesh, old, qOld), Status::Ok);
  EXPECT_LT(q.meanDistance, 0.5 * qOld.meanDistance);
  EXPECT_LT(q.volumeRatio, qOld.volumeRatio);
  EXPECT_LE(q.volumeRatio, 1.30);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, SparsenessAsTarget,
                         ::testing::Values(std::make_pair("cow.obj", 0.5), std::make_pair("spot.obj", 0.2),
                                           std::make_pair("bunny-small.obj", 0.8)),
                         [](const auto& info) {
                           std::string n = info.param.first;
                           return n.substr(0, n.find('.')) == "bunny-small" ? std::string("bunny_small") + "_" + std::to_string(info.index)
                                                                           : n.substr(0, n.find('.')) + "_" + std::to_string(info.index);
                         });

// Pairing as mirror editing does it (issue 22), computed here independently of the generator:
// each vertex's reflection across the plane through the mesh's bounding-box centre normal to
// `axis` has a cage vertex within a quarter of the cage's mean edge.
double pairedFraction(const TriangleMesh& mesh, const TriangleMesh& cage, int axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    lo = std::min(lo, mesh.vertices[3 * v + axis]);
    hi = std::max(hi, mesh.vertices[3 * v + axis]);
  }
  const double centre = 0.5 * (lo + hi);
  const auto at = [&](int v) { return Vec3(cage.vertices[3 * v], cage.vertices[3 * v + 1], cage.vertices[3 * v + 2]); };
  double edges = 0.0;
  for (int f = 0; f < cage.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) edges += (at(cage.triangles[3 * f + k]) - at(cage.triangles[3 * f + (k + 1) % 3])).norm();
  const double tolerance = 0.25 * edges / (3.0 * cage.triangleCount());
  int paired = 0;
  for (int v = 0; v < cage.vertexCount(); ++v) {
    Vec3 r = at(v);
    r[axis] = 2.0 * centre - r[axis];
    double best = std::numeric_limits<double>::infinity();
    for (int u = 0; u < cage.vertexCount(); ++u) best = std::min(best, (at(u) - r).norm());
    paired += best <= tolerance;
  }
  return static_cast<double>(paired) / cage.vertexCount();
}

struct SymmetryCase {
  const char* mesh;
  int axis;
  int faces;
};

class Symmetry : public ::testing::TestWithParam<SymmetryCase> {};

TEST_P(Symmetry, PairsTheVerticesAndStillEncloses) {
  const SymmetryCase& c = GetParam();
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(c.mesh));
  const TriangleMesh cage = generate(mesh, 5, 0.5, c.faces, c.axis);
  testing::expectEnclosingCage(mesh, cage);
  // Collapses go in mirrored pairs, and the last ones may all be refused: a few faces more.
  EXPECT_LE(cage.triangleCount(), c.faces + c.faces / 20);
  const double symmetric = pairedFraction(mesh, cage, c.axis);
  const double plain = pairedFraction(mesh, generate(mesh, 5, 0.5, c.faces), c.axis);
  std::printf("    %s axis %d: %.1f %% of %d vertices pair (without the option %.1f %%)\n", c.mesh, c.axis,
              100.0 * symmetric, cage.vertexCount(), 100.0 * plain);
  EXPECT_GE(symmetric, 0.95);
  EXPECT_GT(symmetric, plain);
  // Deterministic like every generated cage.
  EXPECT_TRUE(sameBytes(cage, generate(mesh, 5, 0.5, c.faces, c.axis)));
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Symmetry,
                         ::testing::Values(SymmetryCase{"man.obj", 0, 500}, SymmetryCase{"man.obj", 0, 300},
                                           SymmetryCase{"spot.obj", 1, 400}, SymmetryCase{"cow.obj", 2, 1000}),
                         [](const ::testing::TestParamInfo<SymmetryCase>& info) {
                           std::string n = info.param.mesh;
                           return n.substr(0, n.find('.')) + "_" + "xyz"[info.param.axis] + std::to_string(info.param.faces);
                         });

TEST(Symmetry, RefusesBadAxesAndVersionsBefore5) {
  const TriangleMesh mesh = testing::readObj(testing::fixturePath("spot.obj"));
  CageParams params;
  params.targetFaces = 300;
  TriangleMesh cage;
  CageTimings timings;
  for (int axis : {-2, 3}) {
    params.symmetryAxis = axis;
    EXPECT_EQ(generateCage(mesh, params, cage, timings), Status::InvalidArgument);
  }
  params.symmetryAxis = 0;
  params.generatorVersion = 4;
  EXPECT_EQ(generateCage(mesh, params, cage, timings), Status::InvalidArgument);
}

}  // namespace
}  // namespace cagedeform
