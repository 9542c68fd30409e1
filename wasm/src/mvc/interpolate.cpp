#include "mvc/interpolate.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "common/parallel_for.h"
#include "mvc/float16_weights.h"
#include "mvc/simd.h"

namespace cagedeform {
namespace {

using simd::f32x4;

// 2048 points × 3 accumulators × 4 bytes = 24 KB: stays in L1 next to the weight streams.
constexpr int kBlock = 2048;

inline f32x4 load4(const float* p) { f32x4 v; std::memcpy(&v, p, sizeof v); return v; }
inline void store4(float* p, f32x4 v) { std::memcpy(p, &v, sizeof v); }

// How each store's weights are read: `scale` times the weight, which the vectors they
// multiply are divided by (exact powers of two).
struct Float32Weights {
  using Code = float;
  static constexpr float scale = 1.0f;
  static f32x4 load(const float* p) { return load4(p); }
  static float load1(const float* p) { return *p; }
};
struct Float16Weights {
  using Code = uint16_t;
  static constexpr float scale = kWeight16Scale;
  static f32x4 load(const uint16_t* p) { return loadWeights16x4Scaled(p); }
  static float load1(const uint16_t* p) { return weight16ToFloat(*p) * kWeight16Scale; }
};

// acc[i] += Σ_g column_g[i] · (x_g, y_g, z_g) for i in [0, count), G columns at a time.
template <int G, class Store>
void accumulateGroup(const typename Store::Code* const* columnPointers, const float* x, const float* y, const float* z,
                     int count, float* ax, float* ay, float* az) {
  // Local copies, so the pointers live in registers rather than being reloaded every step.
  const typename Store::Code* columns[G];
  f32x4 vx[G], vy[G], vz[G];
  for (int g = 0; g < G; ++g) {
    columns[g] = columnPointers[g];
    vx[g] = f32x4{} + x[g], vy[g] = f32x4{} + y[g], vz[g] = f32x4{} + z[g];
  }
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    f32x4 sx = load4(ax + i), sy = load4(ay + i), sz = load4(az + i);
    for (int g = 0; g < G; ++g) {
      const f32x4 w = Store::load(columns[g] + i);
      sx += w * vx[g];
      sy += w * vy[g];
      sz += w * vz[g];
    }
    store4(ax + i, sx), store4(ay + i, sy), store4(az + i, sz);
  }
  for (; i < count; ++i)
    for (int g = 0; g < G; ++g) {
      const float w = Store::load1(columns[g] + i);
      ax[i] += w * x[g];
      ay[i] += w * y[g];
      az[i] += w * z[g];
    }
}

// Zeroes the block's accumulators, then adds columnCount columns: column(k, x, y, z) returns
// the block's slice of the k-th column (k = 0, 1, 2, … in order) and sets the (x, y, z) it is
// multiplied by. Eight columns per pass (measured best of 2, 4, 6, 8 in wasm), then four,
// then single columns.
template <class Store, class Column>
void accumulateColumns(int columnCount, Column column, int count, float* ax, float* ay, float* az) {
  std::fill(ax, ax + count, 0.0f);
  std::fill(ay, ay + count, 0.0f);
  std::fill(az, az + count, 0.0f);
  int c = 0;
  auto pass = [&](auto group) {
    constexpr int G = decltype(group)::value;
    const typename Store::Code* columns[G];
    float x[G], y[G], z[G];
    for (int g = 0; g < G; ++g) columns[g] = column(c + g, x[g], y[g], z[g]);
    accumulateGroup<G, Store>(columns, x, y, z, count, ax, ay, az);
    c += G;
  };
  while (c + 8 <= columnCount) pass(std::integral_constant<int, 8>{});
  if (c + 4 <= columnCount) pass(std::integral_constant<int, 4>{});
  while (c < columnCount) pass(std::integral_constant<int, 1>{});
}

// out = base + Σ over `columnCount` columns chosen by pick(k, cursor) → column index, vector
// pointer; `cursor` is the block's own (0 at its first column), so blocks run on any thread.
// The point blocks are independent (parallel_for.h): any thread count gives the same bits.
template <class Store, class Pick>
void accumulate(const typename Store::Code* weights, int pointCount, int columnCount, Pick pick, const float* base, float* out) {
  if (pointCount <= 0) return;
  if (columnCount == 0) {
    if (out != base) std::memcpy(out, base, 3 * sizeof(float) * static_cast<size_t>(pointCount));
    return;
  }
  parallelFor((pointCount + kBlock - 1) / kBlock, [&](int block) {
    alignas(16) float ax[kBlock], ay[kBlock], az[kBlock];
    const int first = block * kBlock;
    const int count = std::min(kBlock, pointCount - first);
    int cursor = 0;
    auto column = [&](int k, float& x, float& y, float& z) {
      const double* v;
      const int c = pick(k, v, cursor);
      x = static_cast<float>(v[0] / Store::scale);
      y = static_cast<float>(v[1] / Store::scale);
      z = static_cast<float>(v[2] / Store::scale);
      return weights + static_cast<size_t>(c) * pointCount + first;
    };
    accumulateColumns<Store>(columnCount, column, count, ax, ay, az);
    const float* b = base + 3 * static_cast<size_t>(first);
    float* o = out + 3 * static_cast<size_t>(first);
    for (int i = 0; i < count; ++i) {
      o[3 * i] = b[3 * i] + ax[i];
      o[3 * i + 1] = b[3 * i + 1] + ay[i];
      o[3 * i + 2] = b[3 * i + 2] + az[i];
    }
  });
}

inline bool isZero(const double* v) { return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0; }

template <class Store>
void full(const typename Store::Code* weights, int pointCount, int columnCount, const double* vectors, const float* base, float* out) {
  int nonZero = 0;
  for (int c = 0; c < columnCount; ++c) nonZero += !isZero(vectors + 3 * c);
  // pick(k) is called with k = 0, 1, 2, … within each point block: the block's cursor walks
  // to the next non-zero column without a scratch list.
  auto pick = [&](int, const double*& v, int& cursor) {
    while (isZero(vectors + 3 * cursor)) ++cursor;
    v = vectors + 3 * cursor;
    return cursor++;
  };
  accumulate<Store>(weights, pointCount, nonZero, pick, base, out);
}

template <class Store>
void moved(const typename Store::Code* weights, int pointCount, const int32_t* columns, int movedCount, const double* vectors,
           const float* base, float* out) {
  auto pick = [&](int k, const double*& v, int&) {
    v = vectors + 3 * k;
    return static_cast<int>(columns[k]);
  };
  accumulate<Store>(weights, pointCount, movedCount, pick, base, out);
}

}  // namespace

void interpolateFull(const void* weights, WeightStore store, int pointCount, int columnCount, const double* vectors,
                     const float* base, float* out) {
  if (store == WeightStore::Float16)
    full<Float16Weights>(static_cast<const uint16_t*>(weights), pointCount, columnCount, vectors, base, out);
  else
    full<Float32Weights>(static_cast<const float*>(weights), pointCount, columnCount, vectors, base, out);
}

void interpolateMoved(const void* weights, WeightStore store, int pointCount, const int32_t* moved_, int movedCount,
                      const double* vectors, const float* base, float* out) {
  if (store == WeightStore::Float16)
    moved<Float16Weights>(static_cast<const uint16_t*>(weights), pointCount, moved_, movedCount, vectors, base, out);
  else
    moved<Float32Weights>(static_cast<const float*>(weights), pointCount, moved_, movedCount, vectors, base, out);
}

}  // namespace cagedeform
