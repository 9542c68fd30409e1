// generateCage and evaluateCage at extreme coordinate scales: both work on a copy normalized
// to the mesh's bounding box (normalize_coordinates.h), so a mesh near 1e240 or 1e-200 gets a
// valid cage (it used to give InternalError or phantom self-intersections) and the cage of a
// scaled mesh is the scaled cage (by sparseness; with a target face count, thousands of
// collapses are ordered by costs that the rounding of the scaled input perturbs, so there the
// cage is one as good: valid, as many faces, as tight).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "cage/cage_quality.h"
#include "cage/generate_cage.h"
#include "cage/normalize_coordinates.h"
#include "test_support.h"
#include "cage_expectations.h"

namespace cagedeform {
namespace {

TriangleMesh transformed(const TriangleMesh& mesh, double scale, double offset) {
  TriangleMesh out = mesh;
  for (double& x : out.vertices) x = x * scale + offset;
  return out;
}

double boxDiagonal(const TriangleMesh& mesh) {
  CoordinateFrame frame;
  EXPECT_EQ(boundingFrame(mesh, frame), Status::Ok);
  return frame.diagonal;
}

struct Placement {
  double scale, offset;
};

TEST(ScaleNormalization, ExtremeScalesGiveValidCages) {
  const TriangleMesh spot = testing::readObj(testing::fixturePath("spot.obj"));
  // Near the fuzzer's 1e240 case, huge, tiny, and far from the origin.
  for (const Placement& p : {Placement{1e240, 3e240}, Placement{1e200, 0}, Placement{1e-200, 0},
                             Placement{1e-200, -4e-199}, Placement{1, 1e10}}) {
    SCOPED_TRACE(::testing::Message() << "scale " << p.scale << " offset " << p.offset);
    const TriangleMesh mesh = transformed(spot, p.scale, p.offset);
    CageParams params;
    TriangleMesh cage, again;
    CageTimings timings;
    ASSERT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
    for (double x : cage.vertices) ASSERT_TRUE(std::isfinite(x));
    CageQuality q;
    cagedeform::testing::expectEnclosingCage(mesh, cage, &q);
    EXPECT_GT(q.meanDistance, 0.0);
    EXPECT_LT(q.meanDistance, 0.2);
    ASSERT_EQ(generateCage(mesh, params, again, timings), Status::Ok);
    ASSERT_EQ(again.vertices.size(), cage.vertices.size());
    EXPECT_EQ(std::memcmp(again.vertices.data(), cage.vertices.data(), cage.vertices.size() * sizeof(double)), 0);
    EXPECT_EQ(again.triangles, cage.triangles);
  }
}

TEST(ScaleNormalization, CageOfScaledMeshIsScaledCage) {
  const TriangleMesh spot = testing::readObj(testing::fixturePath("spot.obj"));
  const double diagonal = boxDiagonal(spot);
  // s_F with generator 4 (no simplification: the same cage, scaled); s_F with generator 5 and
  // a target count (simplified: the same size and about the same tightness).
  for (const auto& [targetFaces, version] : {std::pair{0, 4}, std::pair{0, 5}, std::pair{200, 5}}) {
    CageParams params;
    params.targetFaces = targetFaces;
    params.generatorVersion = version;
    TriangleMesh reference;
    CageTimings timings;
    ASSERT_EQ(generateCage(spot, params, reference, timings), Status::Ok);
    CageQuality referenceQuality;
    ASSERT_EQ(evaluateCage(spot, reference, referenceQuality), Status::Ok);
    for (double s : {1e-100, 1e100}) {
      SCOPED_TRACE(::testing::Message() << "targetFaces " << targetFaces << " generator " << version << " scale " << s);
      const TriangleMesh mesh = transformed(spot, s, 0.0);
      TriangleMesh cage;
      ASSERT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
      if (version >= 5) {
        CageQuality q;
        cagedeform::testing::expectEnclosingCage(mesh, cage, &q);
        EXPECT_EQ(cage.triangleCount(), reference.triangleCount());
        EXPECT_NEAR(q.meanDistance, referenceQuality.meanDistance, 0.1 * referenceQuality.meanDistance);
        EXPECT_NEAR(q.volumeRatio, referenceQuality.volumeRatio, 0.05 * referenceQuality.volumeRatio);
        continue;
      }
      ASSERT_EQ(cage.triangles, reference.triangles);
      ASSERT_EQ(cage.vertices.size(), reference.vertices.size());
      // Relative to the (scaled) bounding-box diagonal: coordinates near 0 have no scale of their own.
      double worst = 0.0;
      for (size_t i = 0; i < cage.vertices.size(); ++i)
        worst = std::max(worst, std::fabs(cage.vertices[i] - reference.vertices[i] * s) / (s * diagonal));
      EXPECT_LE(worst, 1e-9);
      CageQuality q;
      ASSERT_EQ(evaluateCage(mesh, cage, q), Status::Ok);
      EXPECT_EQ(q.selfIntersections, referenceQuality.selfIntersections);
      EXPECT_EQ(q.intersections, referenceQuality.intersections);
      EXPECT_NEAR(q.meanDistance, referenceQuality.meanDistance, 1e-9);
    }
  }
}

TEST(ScaleNormalization, BoxWiderThanDoubleIsNonFinite) {
  TriangleMesh mesh;
  mesh.vertices = {-1.5e308, 0, 0, 1.5e308, 0, 0, 0, 1, 0};
  mesh.triangles = {0, 1, 2};
  TriangleMesh cage;
  CageTimings timings;
  EXPECT_EQ(generateCage(mesh, CageParams(), cage, timings), Status::NonFiniteInput);
  EXPECT_TRUE(cage.vertices.empty());
  CageQuality q;
  EXPECT_EQ(evaluateCage(mesh, mesh, q), Status::NonFiniteInput);
}

TEST(ScaleNormalization, FrameMapsTheBoxToUnitDiagonal) {
  TriangleMesh mesh;
  mesh.vertices = {1e300, -2e300, 0, 4e300, 2e300, 12e300};
  mesh.triangles = {0, 1, 1};
  CoordinateFrame frame;
  ASSERT_EQ(boundingFrame(mesh, frame), Status::Ok);
  EXPECT_DOUBLE_EQ(frame.diagonal, 13e300);  // extent (3, 4, 12) e300, squares would overflow
  EXPECT_DOUBLE_EQ(frame.centre.x(), 2.5e300);
  TriangleMesh local;
  ASSERT_TRUE(toFrame(mesh, frame, local));
  EXPECT_DOUBLE_EQ(local.vertices[0], -1.5 / 13);
  EXPECT_DOUBLE_EQ(local.vertices[5], 6.0 / 13);
  ASSERT_TRUE(fromFrame(frame, local.vertices));
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(local.vertices[i], mesh.vertices[i], 1e-15 * 13e300);
  // All vertices on one point: the identity, as before normalization.
  mesh.vertices = {5, 5, 5, 5, 5, 5};
  ASSERT_EQ(boundingFrame(mesh, frame), Status::Ok);
  EXPECT_EQ(frame.diagonal, 1.0);
  EXPECT_EQ(frame.centre, Vec3::Zero());
}

}  // namespace
}  // namespace cagedeform
