// generateCage / evaluateCage beyond the fixture matrix: determinism, detection of a broken
// cage, bad input, cancellation, meshes in several pieces, and (with CD_FULL=1) every mesh
// of ../shared/data/meshes.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <limits>
#include <string>

#include "cage/generate_cage.h"
#include "cage/triangle_bvh.h"
#include "cage/winding_number.h"
#include "common/mesh_topology.h"
#include "test_support.h"
#include "cage_expectations.h"

namespace cagedeform {
namespace {

TriangleMesh fixture(const std::string& name) { return testing::readObj(testing::fixturePath(name)); }

TriangleMesh generate(const TriangleMesh& mesh, const CageParams& params) {
  TriangleMesh cage;
  CageTimings timings;
  EXPECT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  return cage;
}

void expectIdentical(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.triangles.data(), b.triangles.data(), a.triangles.size() * sizeof(int32_t)), 0);
}

TEST(GenerateCage, IsDeterministic) {
  for (const char* name : {"bunny-small.obj", "chinese-dragon.obj"}) {
    const TriangleMesh mesh = fixture(name);
    CageParams bySparseness;
    expectIdentical(generate(mesh, bySparseness), generate(mesh, bySparseness));
    CageParams byTarget;
    byTarget.targetFaces = 300;
    expectIdentical(generate(mesh, byTarget), generate(mesh, byTarget));
  }
}

TEST(GenerateCage, TargetModeLandsNearTheTarget) {
  const TriangleMesh mesh = fixture("camel.obj");
  for (int target : {300, 600, 2000}) {
    CageParams params;
    params.targetFaces = target;
    const TriangleMesh cage = generate(mesh, params);
    EXPECT_LE(cage.triangleCount(), target);
    EXPECT_GE(cage.triangleCount(), target * 8 / 10) << "target " << target;
  }
}

TEST(GenerateCage, LargerSparsenessGivesFinerCages) {
  const TriangleMesh mesh = fixture("cow.obj");
  int previous = 0;
  for (double s : {0.1, 0.3, 0.9, 2.0}) {
    CageParams params;
    params.sparseness = s;
    const int faces = generate(mesh, params).triangleCount();
    EXPECT_GT(faces, previous) << "s_F " << s;
    previous = faces;
  }
}

TEST(EvaluateCage, DetectsAShrunkenCage) {
  const TriangleMesh mesh = fixture("spot.obj");
  TriangleMesh cage = generate(mesh, CageParams());
  CageQuality good;
  ASSERT_EQ(evaluateCage(mesh, cage, good), Status::Ok);
  EXPECT_EQ(good.intersections, 0);
  EXPECT_EQ(good.insideFraction, 1.0);
  double c[3] = {0, 0, 0};
  const int n = cage.vertexCount();
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) c[k] += cage.vertices[3 * v + k] / n;
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) cage.vertices[3 * v + k] = c[k] + 0.8 * (cage.vertices[3 * v + k] - c[k]);
  CageQuality bad;
  ASSERT_EQ(evaluateCage(mesh, cage, bad), Status::Ok);
  EXPECT_GT(bad.intersections, 0);
  EXPECT_LT(bad.insideFraction, 1.0);
  EXPECT_TRUE(bad.closed && bad.manifold && bad.outward);  // topology is unchanged by scaling
}

TEST(EvaluateCage, RatesOpenAndInvertedCages) {
  const TriangleMesh mesh = fixture("spot.obj");
  const TriangleMesh cage = testing::readObj(testing::fixturePath("spot_cage200.obj"));
  CageQuality ref;
  ASSERT_EQ(evaluateCage(mesh, cage, ref), Status::Ok);
  EXPECT_TRUE(ref.closed && ref.manifold && ref.outward);
  EXPECT_EQ(ref.insideFraction, 1.0);
  EXPECT_EQ(ref.intersections, 0);
  TriangleMesh inverted = cage;
  for (size_t t = 0; t < inverted.triangles.size(); t += 3) std::swap(inverted.triangles[t + 1], inverted.triangles[t + 2]);
  CageQuality inv;
  ASSERT_EQ(evaluateCage(mesh, inverted, inv), Status::Ok);
  EXPECT_FALSE(inv.outward);
  EXPECT_EQ(inv.insideFraction, 0.0);  // winding number -1
  TriangleMesh open = cage;
  open.triangles.resize(open.triangles.size() - 3);  // falls back to solid-angle sums
  CageQuality o;
  ASSERT_EQ(evaluateCage(mesh, open, o), Status::Ok);
  EXPECT_FALSE(o.closed);
  EXPECT_GT(o.insideFraction, 0.5);
}

TEST(GenerateCage, RayWindingAgreesWithSolidAnglesOnAGeneratedCage) {
  const TriangleMesh mesh = fixture("chinese-dragon.obj");
  CageParams params;
  params.targetFaces = 500;
  const TriangleMesh cage = generate(mesh, params);
  std::vector<Vec3> V(cage.vertexCount());
  for (int v = 0; v < cage.vertexCount(); ++v) V[v] = Vec3(cage.vertices[3 * v], cage.vertices[3 * v + 1], cage.vertices[3 * v + 2]);
  std::vector<std::array<int32_t, 3>> F(cage.triangleCount());
  std::vector<Triangle3> tris;
  for (int f = 0; f < cage.triangleCount(); ++f) {
    F[f] = {cage.triangles[3 * f], cage.triangles[3 * f + 1], cage.triangles[3 * f + 2]};
    tris.push_back({{V[F[f][0]], V[F[f][1]], V[F[f][2]]}});
  }
  TriangleBvh bvh;
  bvh.build(tris);
  for (int v = 0; v < mesh.vertexCount(); v += 97) {
    const Vec3 q(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
    int ray;
    ASSERT_TRUE(windingNumberByRay(bvh, q, ray));
    EXPECT_EQ(ray, 1);
    EXPECT_NEAR(windingNumberDirect(V, F, q), 1.0, 1e-9);
    // A point well outside the mesh's bounding box.
    const Vec3 far = q + Vec3(1e4, 0, 0);
    ASSERT_TRUE(windingNumberByRay(bvh, far, ray));
    EXPECT_EQ(ray, 0);
  }
}

TEST(GenerateCage, EnclosesSeveralPiecesWithOneClosedCage) {
  // Two tetrahedra far apart plus a stray vertex that belongs to no triangle.
  TriangleMesh mesh;
  mesh.vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 10, 3, 1, 11, 3, 1, 10, 4, 1, 10, 3, 2, 5, -2, 4};
  mesh.triangles = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2, 4, 6, 5, 4, 5, 7, 5, 6, 7, 4, 7, 6};
  for (double s : {1.0, 20.0, 100.0}) {
    CageParams params;
    params.sparseness = s;
    const TriangleMesh cage = generate(mesh, params);
    SCOPED_TRACE(::testing::Message() << "sparseness " << s);
    cagedeform::testing::expectEnclosingCage(mesh, cage);
    const TopologyReport topo = analyzeTopology(cage.vertices.data(), cage.vertexCount(), cage.triangles.data(),
                                                cage.triangleCount());
    EXPECT_EQ(topo.components, 1) << s;
  }
}

TEST(GenerateCage, HandlesAFlatMesh) {
  // A single square in a plane: zero thickness along the third PCA axis.
  TriangleMesh mesh;
  mesh.vertices = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  mesh.triangles = {0, 1, 2, 0, 2, 3};
  const TriangleMesh cage = generate(mesh, CageParams());
  CageQuality q;
  ASSERT_EQ(evaluateCage(mesh, cage, q), Status::Ok);
  EXPECT_TRUE(q.closed && q.manifold && q.outward);
  EXPECT_EQ(q.insideFraction, 1.0);
  EXPECT_EQ(q.intersections, 0);
}

TEST(GenerateCage, HandlesDegenerateMeshes) {
  TriangleMesh point;  // every vertex at one point
  point.vertices = {1, 2, 3, 1, 2, 3, 1, 2, 3};
  point.triangles = {0, 1, 2};
  TriangleMesh needle;  // collinear vertices, zero-area triangles
  needle.vertices = {0, 0, 0, 1, 1, 1, 3, 3, 3, 7, 7, 7};
  needle.triangles = {0, 1, 2, 1, 2, 3};
  for (const TriangleMesh* mesh : {&point, &needle})
    for (int target : {0, 50}) {
      CageParams params;
      params.targetFaces = target;
      const TriangleMesh cage = generate(*mesh, params);
      cagedeform::testing::expectEnclosingCage(*mesh, cage);
    }
}

TEST(GenerateCage, RefusesBadInput) {
  TriangleMesh cage;
  CageTimings t;
  TriangleMesh mesh;
  mesh.vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  mesh.triangles = {0, 1, 2};
  TriangleMesh bad = mesh;
  bad.vertices[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(generateCage(bad, CageParams(), cage, t), Status::NonFiniteInput);
  bad = mesh;
  bad.vertices[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(generateCage(bad, CageParams(), cage, t), Status::NonFiniteInput);
  bad = mesh;
  bad.triangles = {0, 1, 3};
  EXPECT_EQ(generateCage(bad, CageParams(), cage, t), Status::InvalidArgument);
  bad.triangles = {0, -1, 2};
  EXPECT_EQ(generateCage(bad, CageParams(), cage, t), Status::InvalidArgument);
  bad.triangles.clear();
  EXPECT_EQ(generateCage(bad, CageParams(), cage, t), Status::EmptyMesh);
  bad = TriangleMesh();
  EXPECT_EQ(generateCage(bad, CageParams(), cage, t), Status::EmptyMesh);
  bad = mesh;
  bad.triangles.push_back(0);  // not a multiple of 3
  EXPECT_EQ(generateCage(bad, CageParams(), cage, t), Status::InvalidArgument);
  for (const CageParams& p : {CageParams{0.0, 0, 2, 0.5}, CageParams{-1.0, 0, 2, 0.5},
                              CageParams{std::numeric_limits<double>::quiet_NaN(), 0, 2, 0.5},
                              CageParams{0.5, -5, 2, 0.5}, CageParams{0.5, 0, -1, 0.5},
                              CageParams{0.5, 300, 2, 0.5, 0}, CageParams{0.5, 300, 2, 0.5, kCageGeneratorMaxVersion + 1},
                              CageParams{0.5, 0, 2, -1.0}})
    EXPECT_EQ(generateCage(mesh, p, cage, t), Status::InvalidArgument);
  EXPECT_TRUE(cage.vertices.empty());
  CageQuality q;
  EXPECT_EQ(evaluateCage(mesh, bad, q), Status::InvalidArgument);
  EXPECT_EQ(evaluateCage(TriangleMesh(), mesh, q), Status::EmptyMesh);
}

TEST(GenerateCage, ReportsEveryStepAndCancels) {
  const TriangleMesh mesh = fixture("bunny-small.obj");
  struct Log {
    int lastStep = -1;
    double lastFraction = 0;
    bool ordered = true;
    int stopAt = 99;
  } log;
  const ProgressCallback record = [](void* ctx, int step, double fraction) {
    Log& l = *static_cast<Log*>(ctx);
    if (step < l.lastStep || fraction < 0 || fraction > 1) l.ordered = false;
    if (step == l.lastStep && fraction < l.lastFraction) l.ordered = false;  // no going back
    l.lastStep = step;
    l.lastFraction = fraction;
    return step < l.stopAt;
  };
  TriangleMesh cage;
  CageTimings t;
  CageParams params;
  ASSERT_EQ(generateCage(mesh, params, cage, t, record, &log), Status::Ok);  // by sparseness
  EXPECT_TRUE(log.ordered);
  EXPECT_EQ(log.lastStep, kStepSimplify);
  log = Log();
  params.targetFaces = 300;
  ASSERT_EQ(generateCage(mesh, params, cage, t, record, &log), Status::Ok);
  EXPECT_TRUE(log.ordered);
  EXPECT_EQ(log.lastStep, kStepSimplify);
  EXPECT_GT(t.total, 0.0);
  EXPECT_GE(t.total, t.voxelize + t.smooth);
  for (int stop = kStepPca; stop <= kStepSimplify; ++stop) {
    Log cancel;
    cancel.stopAt = stop;
    EXPECT_EQ(generateCage(mesh, params, cage, t, record, &cancel), Status::Cancelled) << stop;
  }
}

// Every mesh of ../shared/data/meshes at all settings; slow, so only with CD_FULL=1.
TEST(SharedDataCages, AllMeshesAllSettings) {
  const char* full = std::getenv("CD_FULL");
  if (!full || std::string(full) != "1") GTEST_SKIP() << "set CD_FULL=1 to run the shared-data matrix";
  const std::string dir = testing::sharedDataPath("meshes");
  DIR* d = opendir(dir.c_str());
  if (!d) GTEST_SKIP() << dir << " not found";
  std::vector<std::string> names;
  while (dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() > 4 && n.substr(n.size() - 4) == ".obj") names.push_back(n);
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const TriangleMesh mesh = testing::readObj(dir + "/" + name);
    for (int setting = 0; setting < 5; ++setting) {
      CageParams params;
      if (setting < 3) params.sparseness = 0.2 + 0.3 * setting;
      else params.targetFaces = setting == 3 ? 300 : 1000;
      const TriangleMesh cage = generate(mesh, params);
      SCOPED_TRACE(name + " setting " + std::to_string(setting));
      CageQuality q;
      cagedeform::testing::expectEnclosingCage(mesh, cage, &q);
      std::printf("    %-20s setting %d: %5d faces, mean distance %.4f\n", name.c_str(), setting, cage.triangleCount(),
                  q.meanDistance);
    }
  }
}

}  // namespace
}  // namespace cagedeform
