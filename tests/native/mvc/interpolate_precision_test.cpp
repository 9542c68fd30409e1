// The precision contract of the weight stores on every fixture pair: with the mesh's own
// optimized weights stored as float32, float16 or fixed16, and the cage moved at random by up to 20%
// of the mesh's bounding-box diagonal (every vertex, and a 10% subset through the moved-vertex
// path), the deformed mesh is within 1e-4 of the diagonal of the float64 reference
// Σ_c w64[c][p] · cage'_c (the plain reference loop's weights, the original MVC formula rather
// than the displacement form). The rest pose is the input positions bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "mvc/fixed16_weights.h"
#include "mvc/float16_weights.h"
#include "mvc/interpolate.h"
#include "mvc_test_util.h"

namespace cagedeform::testing {
namespace {

struct PairData {
  TriangleMesh mesh, cage;
  std::vector<float> f32;       // optimized weights, #C by #P
  std::vector<uint16_t> f16;    // the same as 16-bit codes
  std::vector<int16_t> fixed16; // the same in the fixed16 store: codes, then its scales
  std::vector<float> scales;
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
    const int n = slot->mesh.vertexCount(), c = slot->cage.vertexCount();
    slot->fixed16.resize(fixed16CodeCount(n, c));
    slot->scales.resize(fixed16ScaleCount(n, c));
    quantizeFixed16(slot->f32.data(), n, 0, c, c, n, slot->fixed16.data(), 2 * n, slot->scales.data(), c);
    slot->w64 = referenceWeights(slot->mesh.vertices, slot->cage);
    slot->rest.assign(slot->mesh.vertices.begin(), slot->mesh.vertices.end());
    slot->diagonal = boundingBoxDiagonal(slot->mesh.vertices);
  }
  return *slot;
}

enum class Store { Float32, Float16, Fixed16 };

// out = base + W · vectors over the listed columns (all when `moved` is null), in `store`.
void interpolate(const PairData& d, Store store, const int32_t* moved, int count, const double* vectors, const float* base,
                 float* out) {
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount();
  if (store == Store::Fixed16) {  // the listed columns gathered by row pair, the other row of a pair 0
    std::vector<int32_t> pairs;
    std::vector<double> pairVectors;
    std::vector<int> slot((c + 1) / 2, -1);
    for (int k = 0; k < (moved ? count : c); ++k) {
      const int v = moved ? moved[k] : k;
      if (slot[v / 2] < 0) slot[v / 2] = static_cast<int>(pairs.size()), pairs.push_back(v / 2), pairVectors.resize(pairVectors.size() + 6, 0.0);
      for (int a = 0; a < 3; ++a) pairVectors[6 * slot[v / 2] + 3 * (v % 2) + a] = vectors[3 * k + a];
    }
    addFixed16Pairs(d.fixed16.data(), d.scales.data(), n, c, pairs.data(), static_cast<int>(pairs.size()), pairVectors.data(),
                    base, out);
    return;
  }
  const WeightStore s = store == Store::Float16 ? WeightStore::Float16 : WeightStore::Float32;
  const void* weights = store == Store::Float16 ? static_cast<const void*>(d.f16.data()) : d.f32.data();
  if (moved) interpolateMoved(weights, s, n, moved, count, vectors, base, out);
  else interpolateFull(weights, s, n, c, vectors, base, out);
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
  Store store;
};

class StorePrecision : public ::testing::TestWithParam<Case> {};

TEST_P(StorePrecision, RestPoseIsTheInputPositionsBitForBit) {
  const PairData& d = pairData(GetParam().pair);
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount();
  const std::vector<double> zero(3 * c, 0.0);
  std::vector<float> out(3 * n);
  interpolate(d, GetParam().store, nullptr, c, zero.data(), d.rest.data(), out.data());
  EXPECT_EQ(std::memcmp(out.data(), d.rest.data(), out.size() * sizeof(float)), 0);
}

TEST_P(StorePrecision, RandomMovesUpToAFifthOfTheDiagonalStayWithin1e4Seeds1To3) {
  const PairData& d = pairData(GetParam().pair);
  const Store store = GetParam().store;
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount();
  ASSERT_FALSE(d.w64.empty());
  double worst = 0;
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    // Every cage vertex moves: the full path.
    std::vector<double> displacement(3 * c), cage = d.cage.vertices;
    for (int v = 0; v < c; ++v) {
      randomDisplacement(rng, 0.2 * d.diagonal, &displacement[3 * v]);
      for (int k = 0; k < 3; ++k) cage[3 * v + k] += displacement[3 * v + k];
    }
    std::vector<float> out(3 * n);
    interpolate(d, store, nullptr, c, displacement.data(), d.rest.data(), out.data());
    const double full = relativeErrorToReference(d, out, cage);
    EXPECT_LE(full, 1e-4) << "full, seed " << seed;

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
    interpolate(d, store, moved.data(), static_cast<int>(moved.size()), delta.data(), out.data(), out.data());
    const double partial = relativeErrorToReference(d, out, cage);
    EXPECT_LE(partial, 1e-4) << "moved, seed " << seed;
    worst = std::max({worst, full, partial});
  }
  std::printf("[ precision] %s, store %d (0 float32, 1 float16, 2 fixed16): worst error %.2e of the diagonal\n",
              GetParam().pair.cage, static_cast<int>(store), worst);
}

std::vector<Case> cases() {
  std::vector<Case> all;
  for (const MeshCagePair& pair : fixturePairs())
    for (Store store : {Store::Float32, Store::Float16, Store::Fixed16}) all.push_back({pair, store});
  return all;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, StorePrecision, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           const Store s = info.param.store;
                           return std::string(info.param.pair.cage) +
                                  (s == Store::Float16 ? "_Float16" : s == Store::Fixed16 ? "_Fixed16" : "_Float32");
                         });

}  // namespace
}  // namespace cagedeform::testing
