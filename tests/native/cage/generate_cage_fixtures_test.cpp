// generateCage on every fixture mesh, by sparseness and by target face count: the cage must
// be closed, manifold, outward, enclose every vertex and intersect neither the mesh nor itself.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cage/generate_cage.h"
#include "test_support.h"
#include "cage_expectations.h"

namespace cagedeform {
namespace {

struct Case {
  std::string mesh;
  double sparseness;
  int targetFaces;
  int generatorVersion = kCageGeneratorVersion;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.mesh;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  if (info.param.generatorVersion != kCageGeneratorVersion) name += "_generator" + std::to_string(info.param.generatorVersion);
  if (info.param.targetFaces > 0) return name + "_faces" + std::to_string(info.param.targetFaces);
  return name + "_sF" + std::to_string(static_cast<int>(info.param.sparseness * 10 + 0.5));
}

void expectValidCage(const TriangleMesh& mesh, const CageParams& params) {
  TriangleMesh cage;
  CageTimings timings;
  ASSERT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  ASSERT_GT(cage.triangleCount(), 0);
  CageQuality q;
  cagedeform::testing::expectEnclosingCage(mesh, cage, &q);
  EXPECT_GT(q.meanDistance, 0.0);
  if (params.targetFaces > 0) {
    EXPECT_LE(cage.triangleCount(), params.targetFaces * 3) << "far above the target";
  }
  std::printf("    %d faces, %d vertices, mean distance %.4f, %.3f s\n", cage.triangleCount(), cage.vertexCount(),
              q.meanDistance, timings.total);
}

class FixtureCage : public ::testing::TestWithParam<Case> {};

TEST_P(FixtureCage, EnclosesWithoutIntersections) {
  const Case& c = GetParam();
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(c.mesh));
  CageParams params;
  params.sparseness = c.sparseness;
  params.targetFaces = c.targetFaces;
  params.generatorVersion = c.generatorVersion;
  expectValidCage(mesh, params);
}

std::vector<Case> fixtureCases() {
  std::vector<Case> cases;
  for (const char* mesh : {"spot.obj", "cow.obj", "camel.obj", "man.obj", "diplodocus.obj", "bunny.obj",
                           "bunny-small.obj", "chinese-dragon.obj", "horse.obj"}) {
    for (double s : {0.2, 0.5, 0.8}) cases.push_back({mesh, s, 0});
    for (int f : {300, 1000}) cases.push_back({mesh, 0.5, f});
  }
  // The older generator (kept so old share links rebuild their cage) keeps the same promises;
  // a lighter set, as it is no longer the default.
  for (const char* mesh : {"spot.obj", "man.obj", "horse.obj", "bunny-small.obj"}) {
    cases.push_back({mesh, 0.5, 0, 1});
    cases.push_back({mesh, 0.5, 300, 1});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixtureCage, ::testing::ValuesIn(fixtureCases()), caseName);

// Tightness at 500 target faces, as a regression bound. The goal (issue 13, at or below the
// nested cages of Sacht et al. 2015) is a mean distance <= 0.012 of the diagonal and a volume
// ratio <= 1.30, met on every fixture (on the shared meshes all but knight's 1.35 volume).
struct Tightness {
  const char* mesh;
  double meanDistance, volumeRatio;
};

class FixtureTightness : public ::testing::TestWithParam<Tightness> {};

TEST_P(FixtureTightness, At500FacesStaysWithinTheBound) {
  const Tightness& bound = GetParam();
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(bound.mesh));
  CageParams params;
  params.targetFaces = 500;
  TriangleMesh cage;
  CageTimings timings;
  ASSERT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  CageQuality q;
  cagedeform::testing::expectEnclosingCage(mesh, cage, &q);
  EXPECT_LE(cage.triangleCount(), 500);
  EXPECT_LE(q.meanDistance, bound.meanDistance);
  EXPECT_LE(q.volumeRatio, bound.volumeRatio);
  EXPECT_GT(q.volumeRatio, 1.0);  // it encloses the mesh, so it cannot hold less
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixtureTightness,
                         ::testing::Values(Tightness{"spot.obj", 0.012, 1.30}, Tightness{"cow.obj", 0.012, 1.30},
                                           Tightness{"camel.obj", 0.012, 1.30}, Tightness{"man.obj", 0.012, 1.30},
                                           Tightness{"diplodocus.obj", 0.012, 1.30}, Tightness{"bunny.obj", 0.012, 1.30},
                                           Tightness{"bunny-small.obj", 0.012, 1.30},
                                           Tightness{"chinese-dragon.obj", 0.012, 1.30}, Tightness{"horse.obj", 0.012, 1.30}),
                         [](const ::testing::TestParamInfo<Tightness>& info) {
                           std::string name = info.param.mesh;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace cagedeform
