// The cage steps after the voxel surface, each on its own: enclosure back-off, validated local
// edits, simplification and shrink-wrapping must keep a valid cage valid and do their job.
#include <gtest/gtest.h>

#include <cmath>

#include "cage/cage_editor.h"
#include "cage/cage_quality.h"
#include "cage/enclose_cage.h"
#include "cage/extract_surface.h"
#include "cage/flood_fill.h"
#include "cage/manifold_voxels.h"
#include "cage/mesh_components.h"
#include "cage/pca_frame.h"
#include "cage/point_triangle_distance.h"
#include "cage/pull_toward_mesh.h"
#include "cage/simplify_cage.h"
#include "cage/tighten_cage.h"
#include "cage/voxelize.h"
#include "test_support.h"
#include "cage_expectations.h"

namespace cagedeform {
namespace {

struct VoxelCase {
  TriangleMesh mesh;
  TriangleBvh bvh;
  std::vector<Vec3> reps;
  double tol = 0;
  std::vector<Vec3> V;  // voxel cage, world frame
  std::vector<std::array<int32_t, 3>> F;
};

Vec3 vertex(const TriangleMesh& m, int v) { return Vec3(m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]); }

// The voxel cage of a fixture at `cells` across, built from the same steps generateCage runs.
VoxelCase voxelCage(const std::string& name, int cells) {
  VoxelCase s;
  s.mesh = testing::readObj(testing::fixturePath(name));
  const PcaFrame frame = computePcaFrame(s.mesh.vertices.data(), s.mesh.vertexCount());
  std::vector<Vec3> local;
  Aabb bounds;
  for (int v = 0; v < s.mesh.vertexCount(); ++v) {
    local.push_back(frame.toLocal(vertex(s.mesh, v)));
    bounds.extend(local.back());
  }
  VoxelGrid grid = makeVoxelGrid(bounds, cells, 0.02, 2);
  markFeatureVoxels(local, s.mesh.triangles, 1e-5 * grid.cell, grid);
  floodFillOuter(grid);
  while (makeVoxelSurfaceManifold(grid) + floodFillOuter(grid) > 0) {
  }
  extractVoxelSurface(grid, s.V, s.F);
  for (Vec3& p : s.V) p = frame.toWorld(p);
  std::vector<Triangle3> tris;
  for (int f = 0; f < s.mesh.triangleCount(); ++f)
    tris.push_back({{vertex(s.mesh, s.mesh.triangles[3 * f]), vertex(s.mesh, s.mesh.triangles[3 * f + 1]),
                     vertex(s.mesh, s.mesh.triangles[3 * f + 2])}});
  s.bvh.build(tris);
  for (int32_t v : componentRepresentatives(s.mesh.vertexCount(), s.mesh.triangles)) s.reps.push_back(vertex(s.mesh, v));
  s.tol = touchTolerance(s.mesh);
  return s;
}

TriangleMesh toMesh(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F) {
  TriangleMesh m;
  for (const Vec3& p : V) m.vertices.insert(m.vertices.end(), {p.x(), p.y(), p.z()});
  for (const auto& f : F) m.triangles.insert(m.triangles.end(), {f[0], f[1], f[2]});
  return m;
}

CageQuality expectValid(const VoxelCase& s, const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F) {
  CageQuality q;
  cagedeform::testing::expectEnclosingCage(s.mesh, toMesh(V, F), &q);
  return q;
}

TEST(EncloseCage, BacksOffAShrunkenCageUntilItEncloses) {
  const VoxelCase s = voxelCage("spot.obj", 14);
  const CageQuality voxel = expectValid(s, s.V, s.F);
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : s.V) c += p / static_cast<double>(s.V.size());
  std::vector<Vec3> P1;
  for (const Vec3& p : s.V) P1.push_back(c + 0.6 * (p - c));  // cuts deep into the mesh
  CageQuality shrunk;
  ASSERT_EQ(evaluateCage(s.mesh, toMesh(P1, s.F), shrunk), Status::Ok);
  ASSERT_GT(shrunk.intersections, 0);
  std::vector<Vec3> P;
  EncloseStats stats;
  ASSERT_EQ(encloseCage(s.bvh, s.reps, s.tol, s.F, s.V, P1, P, stats, Progress()), Status::Ok);
  EXPECT_FALSE(stats.fellBack);
  EXPECT_GT(stats.backtracked, 0);
  const CageQuality q = expectValid(s, P, s.F);
  EXPECT_LT(q.meanDistance, voxel.meanDistance);  // it kept part of the shrinking
  for (size_t v = 0; v < P.size(); ++v) {  // each vertex stays on its segment P0 -> P1
    const Vec3 d = P1[v] - s.V[v];
    const double t = d.squaredNorm() > 0 ? (P[v] - s.V[v]).dot(d) / d.squaredNorm() : 0.0;
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 1.0);
    EXPECT_LT((s.V[v] + t * d - P[v]).norm(), 1e-9);
  }
}

TEST(PullTowardMesh, MovesEachFarVertexStraightToTheClearanceAndTheBackOffKeepsMostOfIt) {
  const VoxelCase s = voxelCage("bunny-small.obj", 16);
  const CageQuality voxel = expectValid(s, s.V, s.F);
  const double clearance = 0.005 * s.bvh.bounds().diagonal();
  std::vector<Vec3> P1 = s.V;
  pullTowardMesh(s.bvh, clearance, P1);
  int moved = 0;
  for (size_t v = 0; v < P1.size(); ++v) {
    Triangle3 nearest;
    const double before = std::sqrt(s.bvh.squaredDistance(s.V[v], nearest));
    const double after = std::sqrt(s.bvh.squaredDistance(P1[v]));
    if (before <= clearance) {
      EXPECT_EQ(P1[v], s.V[v]) << v;  // already close enough: untouched
      continue;
    }
    ++moved;
    EXPECT_NEAR(after, clearance, 1e-9) << v;
    // On the segment to the nearest mesh point it had.
    const Vec3 toNearest = closestPointOnTriangle(s.V[v], nearest) - s.V[v];
    EXPECT_LT(toNearest.normalized().cross((P1[v] - s.V[v]).normalized()).norm(), 1e-9) << v;
  }
  EXPECT_GT(moved, static_cast<int>(P1.size()) / 2);
  std::vector<Vec3> P;
  EncloseStats stats;
  ASSERT_EQ(encloseCage(s.bvh, s.reps, s.tol, s.F, s.V, P1, P, stats, Progress()), Status::Ok);
  EXPECT_FALSE(stats.fellBack);
  const CageQuality q = expectValid(s, P, s.F);
  EXPECT_LT(q.meanDistance, 0.7 * voxel.meanDistance);
  EXPECT_LT(q.volumeRatio, voxel.volumeRatio);
}

TEST(EncloseCage, KeepsAValidCageUnchanged) {
  const VoxelCase s = voxelCage("cow.obj", 12);
  std::vector<Vec3> P;
  EncloseStats stats;
  ASSERT_EQ(encloseCage(s.bvh, s.reps, s.tol, s.F, s.V, s.V, P, stats, Progress()), Status::Ok);
  EXPECT_EQ(stats.iterations, 1);
  EXPECT_EQ(stats.backtracked, 0);
  EXPECT_EQ(P, s.V);
}

TEST(CageEditor, RefusesMovesThatBreakTheCage) {
  VoxelCase s = voxelCage("spot.obj", 10);
  std::vector<Vec3> V = s.V;
  std::vector<std::array<int32_t, 3>> F = s.F;
  CageEditor editor(s.bvh, s.reps, s.tol, V, F);
  // The vertex nearest to the mesh, pushed onto its nearest mesh vertex: touches the mesh.
  int32_t v = 0;
  double best = 1e300;
  for (int32_t i = 0; i < static_cast<int32_t>(V.size()); ++i) {
    const double d = s.bvh.squaredDistance(V[i]);
    if (d < best) best = d, v = i;
  }
  int nearest = 0;
  for (int i = 0; i < s.mesh.vertexCount(); ++i)
    if ((vertex(s.mesh, i) - V[v]).squaredNorm() < (vertex(s.mesh, nearest) - V[v]).squaredNorm()) nearest = i;
  EXPECT_FALSE(editor.moveIsValid(v, vertex(s.mesh, nearest)));
  // Far through the cage to the other side: flips its triangles.
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : V) c += p / static_cast<double>(V.size());
  EXPECT_FALSE(editor.moveIsValid(v, c + 3.0 * (c - V[v])));
  // A small outward step is harmless.
  const Vec3 out = V[v] + 0.01 * (V[v] - c);
  EXPECT_TRUE(editor.moveIsValid(v, out));
  editor.applyMove(v, out);
  EXPECT_EQ(V[v], out);
  expectValid(s, V, F);
}

TEST(SimplifyCage, ReachesTheTargetAndStaysValid) {
  const VoxelCase s = voxelCage("camel.obj", 24);
  ASSERT_GT(s.F.size(), 1500u);
  for (int target : {1200, 400, 150}) {
    std::vector<Vec3> V = s.V;
    std::vector<std::array<int32_t, 3>> F = s.F;
    SimplifyStats stats;
    ASSERT_EQ(simplifyCage(s.bvh, s.reps, s.tol, target, V, F, stats, Progress()), Status::Ok);
    EXPECT_LE(static_cast<int>(F.size()), target);
    EXPECT_GT(stats.collapses, 0);
    EXPECT_EQ(static_cast<int>(V.size()), static_cast<int>(F.size()) / 2 + 2);  // genus 0: V = F/2 + 2
    expectValid(s, V, F);
    std::vector<Vec3> V2 = s.V;
    std::vector<std::array<int32_t, 3>> F2 = s.F;
    ASSERT_EQ(simplifyCage(s.bvh, s.reps, s.tol, target, V2, F2, stats, Progress()), Status::Ok);
    EXPECT_EQ(V2, V);  // deterministic
    EXPECT_EQ(F2, F);
  }
}

TEST(TightenCage, MovesVerticesCloserButNotBelowTheClearance) {
  VoxelCase s = voxelCage("bunny-small.obj", 12);
  std::vector<Vec3> V = s.V;
  std::vector<std::array<int32_t, 3>> F = s.F;
  const CageQuality before = expectValid(s, V, F);
  const double clearance = 0.01 * s.bvh.bounds().diagonal();
  TightenStats stats;
  TightenOptions options;
  options.clearance = clearance;
  options.sweeps = 4;
  options.halvings = 4;
  ASSERT_EQ(tightenCage(s.bvh, s.reps, s.tol, options, V, F, stats, Progress()), Status::Ok);
  EXPECT_GT(stats.moves, static_cast<int>(V.size()) / 2);
  const CageQuality after = expectValid(s, V, F);
  EXPECT_LT(after.meanDistance, 0.7 * before.meanDistance);
  for (size_t v = 0; v < V.size(); ++v) {
    if (V[v] == s.V[v]) continue;
    EXPECT_GE(std::sqrt(s.bvh.squaredDistance(V[v])), clearance * (1 - 1e-12)) << v;
  }
  EXPECT_EQ(F, s.F);  // topology untouched
}

// A coarse cage shrink-wrapped for long (the steps shrink geometrically: more sweeps of the
// plain shrink-wrap barely change it): 2 sweeps that also slide (generator 6's last
// shrink-wrap) shrink it more than 64 more plain sweeps do, each slide having an inward
// component along the volume's gradient, and keep every promise and the clearance.
TEST(TightenCage, SlidesShrinkACageThePlainShrinkWrapLeftAlone) {
  const VoxelCase s = voxelCage("camel.obj", 24);
  std::vector<Vec3> V = s.V;
  std::vector<std::array<int32_t, 3>> F = s.F;
  SimplifyStats simplified;
  ASSERT_EQ(simplifyCage(s.bvh, s.reps, s.tol, 300, V, F, simplified, Progress()), Status::Ok);
  TightenOptions options;
  options.clearance = 0.002 * s.bvh.bounds().diagonal();
  options.sweeps = 64;
  options.towardNearest = true;
  TightenStats stats;
  ASSERT_EQ(tightenCage(s.bvh, s.reps, s.tol, options, V, F, stats, Progress()), Status::Ok);
  const std::vector<Vec3> wrapped = V;
  const std::vector<std::array<int32_t, 3>> topology = F;
  std::vector<Vec3> plain = wrapped;
  ASSERT_EQ(tightenCage(s.bvh, s.reps, s.tol, options, plain, F, stats, Progress()), Status::Ok);
  const CageQuality plainQuality = expectValid(s, plain, F);
  options.slide = 0.2;
  options.sweeps = 2;
  ASSERT_EQ(tightenCage(s.bvh, s.reps, s.tol, options, V, F, stats, Progress()), Status::Ok);
  EXPECT_GT(stats.moves, 0);
  const CageQuality slid = expectValid(s, V, F);
  EXPECT_LT(slid.volumeRatio, plainQuality.volumeRatio - 0.01);
  for (size_t v = 0; v < V.size(); ++v)
    if (V[v] != wrapped[v]) EXPECT_GE(std::sqrt(s.bvh.squaredDistance(V[v])), options.clearance * (1 - 1e-12)) << v;
  EXPECT_EQ(F, topology);
  std::vector<Vec3> again = wrapped;
  std::vector<std::array<int32_t, 3>> F2 = topology;
  ASSERT_EQ(tightenCage(s.bvh, s.reps, s.tol, options, again, F2, stats, Progress()), Status::Ok);
  EXPECT_EQ(again, V);  // deterministic
}

}  // namespace
}  // namespace cagedeform
