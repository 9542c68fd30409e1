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
  // The older generators (kept so old share links rebuild their cage) keep the same promises;
  // a lighter set, as they are no longer the default.
  for (const char* mesh : {"spot.obj", "man.obj", "horse.obj", "bunny-small.obj"}) {
    cases.push_back({mesh, 0.5, 0, 1});
    cases.push_back({mesh, 0.5, 300, 1});
  }
  for (const char* mesh : {"spot.obj", "horse.obj"}) cases.push_back({mesh, 0.5, 300, 3});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixtureCage, ::testing::ValuesIn(fixtureCases()), caseName);

// Tightness at 500 target faces. The goal (issue 13) is a mean distance <= 0.012 of the
// diagonal and a volume ratio <= 1.30, at or below the nested cages of Sacht et al. 2015; the
// bounds below are tighter, as a regression guard: generator 3 measured (2026-12-15) plus
// about 10 % (distance) and 0.03 (volume). Generator 2 measured 0.0076-0.0105 and 1.11-1.23;
// generator 4 (the default since) 0.0048-0.0072 and 1.07-1.19, within the same bounds.
struct Tightness {
  const char* mesh;
  double meanDistance, volumeRatio;
};

class FixtureTightness : public ::testing::TestWithParam<Tightness> {};

CageQuality cageAt500(const TriangleMesh& mesh) {
  CageParams params;
  params.targetFaces = 500;
  TriangleMesh cage;
  CageTimings timings;
  CageQuality q;
  EXPECT_EQ(generateCage(mesh, params, cage, timings), Status::Ok);
  cagedeform::testing::expectEnclosingCage(mesh, cage, &q);
  EXPECT_LE(cage.triangleCount(), 500);
  return q;
}

TEST_P(FixtureTightness, At500FacesStaysWithinTheBound) {
  const Tightness& bound = GetParam();
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(bound.mesh));
  const CageQuality q = cageAt500(mesh);
  EXPECT_LE(q.meanDistance, bound.meanDistance);
  EXPECT_LE(q.volumeRatio, bound.volumeRatio);
  EXPECT_LE(q.meanDistance, 0.012);  // the goal itself
  EXPECT_LE(q.volumeRatio, 1.30);
  EXPECT_GT(q.volumeRatio, 1.0);  // it encloses the mesh, so it cannot hold less
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixtureTightness,
                         ::testing::Values(Tightness{"spot.obj", 0.0071, 1.11}, Tightness{"cow.obj", 0.0061, 1.16},
                                           Tightness{"camel.obj", 0.0063, 1.22}, Tightness{"man.obj", 0.0054, 1.25},
                                           Tightness{"diplodocus.obj", 0.0051, 1.16}, Tightness{"bunny.obj", 0.0073, 1.11},
                                           Tightness{"bunny-small.obj", 0.0064, 1.10},
                                           Tightness{"chinese-dragon.obj", 0.0078, 1.22}, Tightness{"horse.obj", 0.0061, 1.17}),
                         [](const ::testing::TestParamInfo<Tightness>& info) {
                           std::string name = info.param.mesh;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// Against the independent reference: the nested cages at 500 faces of the fixture meshes,
// rated by the same evaluateCage. Ours must be at least as tight in distance and volume.
class AgainstNestedCage : public ::testing::TestWithParam<const char*> {};

TEST_P(AgainstNestedCage, At500FacesAtOrBelowTheNestedCage) {
  const std::string stem = GetParam();
  const TriangleMesh mesh = testing::readObj(testing::fixturePath(stem + ".obj"));
  const TriangleMesh nested = testing::readObj(testing::fixturePath(stem + "_cage500.obj"));
  CageQuality reference;
  ASSERT_EQ(evaluateCage(mesh, nested, reference), Status::Ok);
  ASSERT_GE(nested.triangleCount(), 490);  // the reference is a 500-face cage
  const CageQuality q = cageAt500(mesh);
  EXPECT_LE(q.meanDistance, reference.meanDistance);
  EXPECT_LE(q.volumeRatio, reference.volumeRatio);
  std::printf("    %s: ours %.4f / %.3f, nested %.4f / %.3f\n", stem.c_str(), q.meanDistance, q.volumeRatio,
              reference.meanDistance, reference.volumeRatio);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, AgainstNestedCage, ::testing::Values("spot", "bunny", "diplodocus"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

}  // namespace
}  // namespace cagedeform
