// The per-frame passes split across parallel_for.h's threads give the one-thread bits exactly:
// MVC interpolation (float32 and float16 stores, full frames with zero columns and moved
// columns), the fixed16 pass, Green's ψ pass (float32 and 16-bit), and the split vertex
// normals against the scatter of vertexNormals (one thread, the definition the page had).
// Sizes are not multiples of the blocks, so the last block of each pass is partial.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "common/parallel_for.h"
#include "common/vertex_normals.h"
#include "green/green_interpolate.h"
#include "mvc/fixed16_weights.h"
#include "mvc/float16_weights.h"
#include "mvc/interpolate.h"

namespace cagedeform {
namespace {

constexpr int kPoints = 9 * 1024 + 517;  // 4.7 MVC blocks, 9.5 fixed16 blocks
constexpr int kColumns = 21;

struct Frame {
  std::vector<float> weights, base;
  std::vector<uint16_t> weights16;
  std::vector<double> vectors;
  std::vector<int32_t> moved;
  Frame() : weights(size_t(kColumns) * kPoints), base(3 * kPoints), weights16(weights.size()), vectors(3 * kColumns) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), signed_(-1.0f, 1.0f);
    for (auto& w : weights) w = unit(random) / kColumns;
    for (auto& b : base) b = signed_(random);
    floatsToWeights16(weights.data(), weights.size(), weights16.data());
    for (int c = 0; c < kColumns; ++c)
      for (int k = 0; k < 3; ++k) vectors[3 * c + k] = c % 5 == 2 ? 0.0 : signed_(random);  // some zero columns
    moved = {3, 0, 17, 9, 20};
  }
};

// Runs `pass` (writing out) on 1 thread and on 2, 3 and 8; every result equals the first bit for bit.
template <class Pass>
void expectSameOnEveryThreadCount(size_t outSize, Pass pass) {
  std::vector<float> one(outSize, -1.0f);
  setThreadCount(1);
  pass(one.data());
  for (int threads : {2, 3, 8}) {
    ASSERT_EQ(setThreadCount(threads), threads);
    std::vector<float> many(outSize, -2.0f);
    pass(many.data());
    ASSERT_EQ(std::memcmp(one.data(), many.data(), outSize * sizeof(float)), 0) << threads << " threads";
  }
  setThreadCount(1);
}

TEST(ThreadedFrames, MvcInterpolationIsBitIdentical) {
  const Frame f;
  for (WeightStore store : {WeightStore::Float32, WeightStore::Float16}) {
    const void* w = store == WeightStore::Float32 ? static_cast<const void*>(f.weights.data()) : f.weights16.data();
    expectSameOnEveryThreadCount(f.base.size(), [&](float* out) {
      interpolateFull(w, store, kPoints, kColumns, f.vectors.data(), f.base.data(), out);
    });
    expectSameOnEveryThreadCount(f.base.size(), [&](float* out) {
      interpolateMoved(w, store, kPoints, f.moved.data(), static_cast<int>(f.moved.size()), f.vectors.data(),
                       f.base.data(), out);
    });
  }
}

TEST(ThreadedFrames, Fixed16PassIsBitIdentical) {
  const Frame f;
  std::vector<int16_t> codes(fixed16CodeCount(kPoints, kColumns));
  std::vector<float> scales(fixed16ScaleCount(kPoints, kColumns));
  quantizeFixed16(f.weights.data(), kPoints, 0, kColumns, kColumns, kPoints, codes.data(), 2 * kPoints, scales.data(),
                  kColumns);
  const int pairs = (kColumns + 1) / 2;
  std::vector<double> pairVectors(6 * pairs, 0.0);
  std::copy(f.vectors.begin(), f.vectors.end(), pairVectors.begin());
  expectSameOnEveryThreadCount(f.base.size(), [&](float* out) {
    addFixed16Pairs(codes.data(), scales.data(), kPoints, kColumns, nullptr, pairs, pairVectors.data(), f.base.data(), out);
  });
}

TEST(ThreadedFrames, GreenPsiPassIsBitIdentical) {
  const Frame f;  // its weight rows serve as ψ rows, its vectors as face vectors
  expectSameOnEveryThreadCount(f.base.size(), [&](float* out) {
    std::copy(f.base.begin(), f.base.end(), out);
    addFaceColumns(f.weights.data(), kPoints, f.moved.data(), static_cast<int>(f.moved.size()), f.vectors.data(), out);
  });
  expectSameOnEveryThreadCount(f.base.size(), [&](float* out) {
    std::copy(f.base.begin(), f.base.end(), out);
    addFaceColumns16(f.weights16.data(), 0.25, kPoints, nullptr, kColumns, f.vectors.data(), out);
  });
}

// A jittered grid of quads split into triangles (irregular areas), a vertex no face uses, a
// triangle that names a vertex twice, and more vertices than one vertex unit of the split pass.
struct Mesh {
  std::vector<float> positions;
  std::vector<int32_t> triangles;
  int vertexCount() const { return static_cast<int>(positions.size() / 3); }
  int triangleCount() const { return static_cast<int>(triangles.size() / 3); }
};

Mesh grid(int side) {
  Mesh m;
  std::mt19937 random(11);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) m.positions.insert(m.positions.end(), {i + jitter(random), j + jitter(random), jitter(random)});
  for (int i = 0; i + 1 < side; ++i)
    for (int j = 0; j + 1 < side; ++j) {
      const int a = i * side + j, b = a + 1, c = a + side, d = c + 1;
      m.triangles.insert(m.triangles.end(), {a, b, d, a, d, c});
    }
  m.triangles.insert(m.triangles.end(), {5, 5, 9});
  m.positions.insert(m.positions.end(), {-50.0f, 60.0f, 70.0f});  // unused
  return m;
}

// The split scatter against the one-thread scatter on `m`, for several unit and thread counts;
// returns the deferred counts (per unit count).
std::vector<int> expectSplitNormalsEqualTheScatter(const Mesh& m) {
  const int n = m.vertexCount(), t = m.triangleCount();
  std::vector<float> scratch(4 * n), expected(3 * n), expectedBounds(6);
  setThreadCount(1);
  vertexNormals(m.positions.data(), n, m.triangles.data(), t, scratch.data(), expected.data(), expectedBounds.data());
  std::vector<int> deferredCounts;
  for (int units : {1, 2, 7, 64}) {
    std::vector<int32_t> firstFace(n), deferred(t);
    const int deferredCount = planSplitNormals(m.triangles.data(), t, n, units, firstFace.data(), deferred.data());
    deferredCounts.push_back(deferredCount);
    for (int threads : {1, 2, 3, 8}) {
      EXPECT_EQ(setThreadCount(threads), threads);
      std::vector<float> normals(3 * n, -3.0f), bounds(6, -3.0f), sums(4 * n, 99.0f);  // garbage sums: must be cleared
      vertexNormalsSplit(m.positions.data(), n, m.triangles.data(), t, units, firstFace.data(), deferred.data(),
                         deferredCount, sums.data(), normals.data(), bounds.data());
      EXPECT_EQ(std::memcmp(normals.data(), expected.data(), normals.size() * sizeof(float)), 0)
          << units << " units, " << threads << " threads";
      EXPECT_EQ(bounds, expectedBounds) << units << " units, " << threads << " threads";
    }
  }
  setThreadCount(1);
  EXPECT_EQ(expectedBounds[0], -50.0f);  // the box holds the unused vertex
  for (int k = 0; k < 3; ++k) EXPECT_EQ(expected[3 * (n - 1) + k], 0.0f);
  return deferredCounts;
}

TEST(ThreadedFrames, SplitNormalsEqualTheScatterBitForBit) {
  // 52,901 vertices, 104,883 triangles: 13 vertex units; the grid's rows are spatially coherent.
  const Mesh m = grid(230);
  const std::vector<int> deferred = expectSplitNormalsEqualTheScatter(m);
  EXPECT_EQ(deferred[0], 0);                     // one range defers nothing
  EXPECT_GT(deferred[1], 0);                     // a boundary defers its faces...
  EXPECT_LT(deferred[2], m.triangleCount() / 10);  // ...and 6 boundaries of a coherent mesh few of them
}

TEST(ThreadedFrames, SplitNormalsOfShuffledFacesEqualTheScatterToo) {
  Mesh m = grid(120);
  std::mt19937 random(5);
  const int t = m.triangleCount();
  for (int i = t - 1; i > 0; --i) {
    const int j = std::uniform_int_distribution<int>(0, i)(random);
    for (int k = 0; k < 3; ++k) std::swap(m.triangles[3 * i + k], m.triangles[3 * j + k]);
  }
  expectSplitNormalsEqualTheScatter(m);
}

}  // namespace
}  // namespace cagedeform
