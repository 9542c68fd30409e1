#include "mvc/interpolate.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "mvc/simd.h"

namespace cagedeform {
namespace {

using simd::f32x4;

// 2048 points × 3 accumulators × 4 bytes = 24 KB: stays in L1 next to the weight streams.
constexpr int kBlock = 2048;

inline f32x4 loadF(const float* p) { f32x4 v; std::memcpy(&v, p, sizeof v); return v; }
inline void storeF(float* p, f32x4 v) { std::memcpy(p, &v, sizeof v); }

// acc[i] += Σ_g column_g[i] · (x_g, y_g, z_g) for i in [0, count), G columns at a time.
template <int G>
void accumulateGroup(const float* const* columns, const float* x, const float* y, const float* z, int count,
                     float* ax, float* ay, float* az) {
  f32x4 vx[G], vy[G], vz[G];
  for (int g = 0; g < G; ++g) vx[g] = f32x4{} + x[g], vy[g] = f32x4{} + y[g], vz[g] = f32x4{} + z[g];
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    f32x4 sx = loadF(ax + i), sy = loadF(ay + i), sz = loadF(az + i);
    for (int g = 0; g < G; ++g) {
      const f32x4 w = loadF(columns[g] + i);
      sx += w * vx[g];
      sy += w * vy[g];
      sz += w * vz[g];
    }
    storeF(ax + i, sx), storeF(ay + i, sy), storeF(az + i, sz);
  }
  for (; i < count; ++i)
    for (int g = 0; g < G; ++g) {
      ax[i] += columns[g][i] * x[g];
      ay[i] += columns[g][i] * y[g];
      az[i] += columns[g][i] * z[g];
    }
}

// Zeroes the block's accumulators, then adds columnCount columns: column(k, x, y, z) returns
// the block's slice of column k and sets the (x, y, z) it is multiplied by. Eight columns per
// pass (measured best of 2, 4, 6, 8 in wasm), then four, then single columns.
template <class Column>
void accumulateColumns(int columnCount, Column column, int count, float* ax, float* ay, float* az) {
  std::fill(ax, ax + count, 0.0f);
  std::fill(ay, ay + count, 0.0f);
  std::fill(az, az + count, 0.0f);
  int c = 0;
  auto pass = [&](auto group) {
    constexpr int G = decltype(group)::value;
    const float* columns[G];
    float x[G], y[G], z[G];
    for (int g = 0; g < G; ++g) columns[g] = column(c + g, x[g], y[g], z[g]);
    accumulateGroup<G>(columns, x, y, z, count, ax, ay, az);
    c += G;
  };
  while (c + 8 <= columnCount) pass(std::integral_constant<int, 8>{});
  if (c + 4 <= columnCount) pass(std::integral_constant<int, 4>{});
  while (c < columnCount) pass(std::integral_constant<int, 1>{});
}

}  // namespace

void interpolateFull(const float* weights, int pointCount, int cageVertexCount, const double* cage, float* out) {
  if (pointCount <= 0) return;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int c = 0; c < cageVertexCount; ++c)
    for (int k = 0; k < 3; ++k) {
      lo[k] = c == 0 ? cage[k] : std::min(lo[k], cage[3 * c + k]);
      hi[k] = c == 0 ? cage[k] : std::max(hi[k], cage[3 * c + k]);
    }
  const double centre[3] = {0.5 * lo[0] + 0.5 * hi[0], 0.5 * lo[1] + 0.5 * hi[1], 0.5 * lo[2] + 0.5 * hi[2]};
  alignas(16) float ax[kBlock], ay[kBlock], az[kBlock];
  for (int first = 0; first < pointCount; first += kBlock) {
    const int count = std::min(kBlock, pointCount - first);
    auto column = [&](int c, float& x, float& y, float& z) {
      x = static_cast<float>(cage[3 * c] - centre[0]);
      y = static_cast<float>(cage[3 * c + 1] - centre[1]);
      z = static_cast<float>(cage[3 * c + 2] - centre[2]);
      return weights + static_cast<size_t>(c) * pointCount + first;
    };
    accumulateColumns(cageVertexCount, column, count, ax, ay, az);
    float* o = out + 3 * static_cast<size_t>(first);
    for (int i = 0; i < count; ++i) {
      o[3 * i] = static_cast<float>(ax[i] + centre[0]);
      o[3 * i + 1] = static_cast<float>(ay[i] + centre[1]);
      o[3 * i + 2] = static_cast<float>(az[i] + centre[2]);
    }
  }
}

void interpolateMoved(const float* weights, int pointCount, int /*cageVertexCount*/, const int32_t* moved,
                      int movedCount, const double* delta, const float* base, float* out) {
  if (pointCount <= 0) return;
  alignas(16) float ax[kBlock], ay[kBlock], az[kBlock];
  for (int first = 0; first < pointCount; first += kBlock) {
    const int count = std::min(kBlock, pointCount - first);
    auto column = [&](int k, float& x, float& y, float& z) {
      x = static_cast<float>(delta[3 * k]);
      y = static_cast<float>(delta[3 * k + 1]);
      z = static_cast<float>(delta[3 * k + 2]);
      return weights + static_cast<size_t>(moved[k]) * pointCount + first;
    };
    accumulateColumns(movedCount, column, count, ax, ay, az);
    const float* b = base + 3 * static_cast<size_t>(first);
    float* o = out + 3 * static_cast<size_t>(first);
    for (int i = 0; i < count; ++i) {
      o[3 * i] = b[3 * i] + ax[i];
      o[3 * i + 1] = b[3 * i + 1] + ay[i];
      o[3 * i + 2] = b[3 * i + 2] + az[i];
    }
  }
}

}  // namespace cagedeform
