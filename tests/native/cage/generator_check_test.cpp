// generateCage's cage side of the check (its `cageSide` output, measured through the
// generator's own tree of the mesh) is what the check's cage half measures with the tree it
// builds, field for field and bit for bit: with and without a mirror (where the generator's
// tree holds the reflection and the check's own is built), at two target sizes.
#include <gtest/gtest.h>

#include "cage/cage_quality.h"
#include "cage/generate_cage.h"
#include "test_support.h"

namespace cagedeform {
namespace {

void expectSameQuality(const CageQuality& a, const CageQuality& b, const char* what) {
  EXPECT_EQ(a.closed, b.closed) << what;
  EXPECT_EQ(a.manifold, b.manifold) << what;
  EXPECT_EQ(a.outward, b.outward) << what;
  EXPECT_EQ(a.insideFraction, b.insideFraction) << what;
  EXPECT_EQ(a.intersections, b.intersections) << what;
  EXPECT_EQ(a.selfIntersections, b.selfIntersections) << what;
  EXPECT_EQ(a.meanDistance, b.meanDistance) << what;
  EXPECT_EQ(a.hausdorff, b.hausdorff) << what;
  EXPECT_EQ(a.volumeRatio, b.volumeRatio) << what;
}

TEST(GeneratorCheck, CageSideFromTheGeneratorsTreeEqualsTheChecksBitForBit) {
  struct Case {
    const char* mesh;
    int faces, symmetry;
  };
  for (const Case& c : {Case{"spot.obj", 300, -1}, Case{"man.obj", 500, -1}, Case{"spot.obj", 300, 0}}) {
    const TriangleMesh mesh = testing::readObj(testing::fixturePath(c.mesh));
    CageParams params;
    params.targetFaces = c.faces;
    params.symmetryAxis = c.symmetry;
    TriangleMesh cage, again;
    CageTimings timings;
    CageQuality fromGenerator;
    ASSERT_EQ(generateCage(mesh, params, cage, timings, nullptr, nullptr, &fromGenerator), Status::Ok) << c.mesh;
    // Asking for the report changes nothing in the cage.
    ASSERT_EQ(generateCage(mesh, params, again, timings), Status::Ok);
    EXPECT_EQ(cage.vertices, again.vertices) << c.mesh;
    EXPECT_EQ(cage.triangles, again.triangles) << c.mesh;
    CageQuality checked;
    ASSERT_EQ(evaluateCage(mesh, cage, checked, {kCageQualityCageSide, true}), Status::Ok);
    expectSameQuality(fromGenerator, checked, c.mesh);
    // The figures are real ones: a tight, closed, outward cage with a positive distance.
    EXPECT_TRUE(fromGenerator.closed && fromGenerator.manifold && fromGenerator.outward) << c.mesh;
    EXPECT_GT(fromGenerator.meanDistance, 0.0) << c.mesh;
    EXPECT_GT(fromGenerator.hausdorff, 0.0) << c.mesh;
    EXPECT_GT(fromGenerator.volumeRatio, 1.0) << c.mesh;
  }
}

}  // namespace
}  // namespace cagedeform
