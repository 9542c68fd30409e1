// The precision contract of the weight stores on every fixture pair: with the mesh's own
// optimized weights stored as float32 or float16, and the cage moved at random by up to 20%
// of the mesh's bounding-box diagonal (every vertex, and a 10% subset through the moved-vertex
// path), the deformed mesh is within 1e-4 of the diagonal of the float64 reference
// Σ_c w64[c][p] · cage'_c (the plain reference loop's weights, the original MVC formula rather
// than the displacement form). The rest pose is the input positions bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <random>

#include "mvc/float16_weights.h"
#include "mvc/interpolate.h"
#include "mvc_test_util.h"

namespace cagedeform::testing {
namespace {

struct PairData {
  TriangleMesh mesh, cage;
  std::vector<float> f32;       // optimized weights, #C by #P
  std::vector<uint16_t> f16;    // the same as 16-bit codes
  std::vector<double> w64;      // reference weights
  std::vector<float> rest;      // the input positions as float32
  double diagonal = 0;
};

const PairData& pairData(const MeshCagePair& pair) {
  static std::map<std::string, std::unique_ptr<PairData>> cache;
  auto& slot = cache[pair.cage];
  if (!slot) {
    slot = std::make_unique<PairData>();
    slot->mesh = readObj(fixturePath(std::string(pair.mesh) + ".obj"));
    slot->cage = readObj(fixturePath(std::string(pair.cage) + ".obj"));
    slot->f32 = fastWeights(slot->mesh.vertices, slot->cage);
    slot->f16.resize(slot->f32.size());
    floatsToWeights16(slot->f32.data(), slot->f32.size(), slot->f16.data());
    slot->w64 = referenceWeights(slot->mesh.vertices, slot->cage);
    slot->rest.assign(slot->mesh.vertices.begin(), slot->mesh.vertices.end());
    slot->diagonal = boundingBoxDiagonal(slot->mesh.vertices);
  }
  return *slot;
}

const void* weightsOf(const PairData& d, WeightStore store) {
  return store == WeightStore::Float16 ? static_cast<const void*>(d.f16.data()) : d.f32.data();
}

// A displacement uniformly distributed in the ball of radius `radius`.
void randomDisplacement(std::mt19937& rng, double radius, double* d) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  do {
    for (int k = 0; k < 3; ++k) d[k] = unit(rng);
  } while (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1.0);
  for (int k = 0; k < 3; ++k) d[k] *= radius;
}

// max_p |out_p − Σ_c w64[c][p] · cage_c| over the diagonal.
double relativeErrorToReference(const PairData& d, const std::vector<float>& out, const std::vector<double>& cage) {
  const int n = d.mesh.vertexCount();
  double worst = 0;
  for (int p = 0; p < n; ++p) {
    double x[3];
    combine(d.w64, n, p, cage, x);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(out[3 * p + k] - x[k]));
  }
  return worst / d.diagonal;
}

struct Case {
  MeshCagePair pair;
  WeightStore store;
};

class StorePrecision : public ::testing::TestWithParam<Case> {};

TEST_P(StorePrecision, RestPoseIsTheInputPositionsBitForBit) {
  const PairData& d = pairData(GetParam().pair);
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount();
  const std::vector<double> zero(3 * c, 0.0);
  std::vector<float> out(3 * n);
  interpolateFull(weightsOf(d, GetParam().store), GetParam().store, n, c, zero.data(), d.rest.data(), out.data());
  EXPECT_EQ(std::memcmp(out.data(), d.rest.data(), out.size() * sizeof(float)), 0);
}

TEST_P(StorePrecision, RandomMovesUpToAFifthOfTheDiagonalStayWithin1e4Seeds1To3) {
  const PairData& d = pairData(GetParam().pair);
  const WeightStore store = GetParam().store;
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount();
  ASSERT_FALSE(d.w64.empty());
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    // Every cage vertex moves: the full path.
    std::vector<double> displacement(3 * c), cage = d.cage.vertices;
    for (int v = 0; v < c; ++v) {
      randomDisplacement(rng, 0.2 * d.diagonal, &displacement[3 * v]);
      for (int k = 0; k < 3; ++k) cage[3 * v + k] += displacement[3 * v + k];
    }
    std::vector<float> out(3 * n);
    interpolateFull(weightsOf(d, store), store, n, c, displacement.data(), d.rest.data(), out.data());
    EXPECT_LE(relativeErrorToReference(d, out, cage), 1e-4) << "full, seed " << seed;

    // Then a tenth of them moves again, through the moved-vertex path from that state, by up
    // to a fifth of the diagonal from where they started.
    std::vector<int32_t> moved;
    std::vector<double> delta;
    for (int v = 0; v < c; ++v) {
      if (rng() % 10 != 0) continue;
      moved.push_back(v);
      double target[3];
      randomDisplacement(rng, 0.2 * d.diagonal, target);
      for (int k = 0; k < 3; ++k) {
        delta.push_back(target[k] - displacement[3 * v + k]);
        cage[3 * v + k] = d.cage.vertices[3 * v + k] + target[k];
      }
    }
    interpolateMoved(weightsOf(d, store), store, n, moved.data(), static_cast<int>(moved.size()), delta.data(),
                     out.data(), out.data());
    EXPECT_LE(relativeErrorToReference(d, out, cage), 1e-4) << "moved, seed " << seed;
  }
}

std::vector<Case> cases() {
  std::vector<Case> all;
  for (const MeshCagePair& pair : fixturePairs())
    for (WeightStore store : {WeightStore::Float32, WeightStore::Float16}) all.push_back({pair, store});
  return all;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, StorePrecision, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.pair.cage) +
                                  (info.param.store == WeightStore::Float16 ? "_Float16" : "_Float32");
                         });

}  // namespace
}  // namespace cagedeform::testing
