#include "mvc/fixed16_weights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>

#include "common/parallel_for.h"
#include "mvc/simd.h"

namespace cagedeform {
namespace {

using simd::f32x4;
using simd::f64x2;
using simd::i16x8;
using simd::i32x4;

constexpr int kCodeMax = 32767;
constexpr double kGroupSumMax = 65538;  // 32767 · 65538 = 2^31 − 2: no int32 overflow
constexpr int G = kFixed16PairsPerFlush;

inline f32x4 loadF(const float* p) { f32x4 v; std::memcpy(&v, p, sizeof v); return v; }
inline void storeF(float* p, f32x4 v) { std::memcpy(p, &v, sizeof v); }
inline i16x8 loadCodes(const int16_t* p) { i16x8 v; std::memcpy(&v, p, sizeof v); return v; }

// acc[i] += (Σ_g pair row g · coefficients g) · inverse for the block's points, P pairs at
// once: c{x,y,z}[g] = (ĉ_a, ĉ_b) four times, inverse = 1/σ per axis. The int32 sums of one
// call cannot overflow (see the header).
template <int P>
void accumulatePairs(const int16_t* const* rowPointers, const i16x8* cx, const i16x8* cy, const i16x8* cz,
                     const float* inverse, int count, float* ax, float* ay, float* az) {
  const int16_t* rows[P];
  i16x8 vx[P], vy[P], vz[P];
  for (int g = 0; g < P; ++g) rows[g] = rowPointers[g], vx[g] = cx[g], vy[g] = cy[g], vz[g] = cz[g];
  const f32x4 sx = f32x4{} + inverse[0], sy = f32x4{} + inverse[1], sz = f32x4{} + inverse[2];
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    i32x4 ix = {}, iy = {}, iz = {};
    for (int g = 0; g < P; ++g) {
      const i16x8 w = loadCodes(rows[g] + 2 * i);
      ix += simd::dotPairs(w, vx[g]);
      iy += simd::dotPairs(w, vy[g]);
      iz += simd::dotPairs(w, vz[g]);
    }
    storeF(ax + i, loadF(ax + i) + simd::toFloat(ix) * sx);
    storeF(ay + i, loadF(ay + i) + simd::toFloat(iy) * sy);
    storeF(az + i, loadF(az + i) + simd::toFloat(iz) * sz);
  }
  for (; i < count; ++i) {
    int32_t x = 0, y = 0, z = 0;
    for (int g = 0; g < P; ++g) {
      const int32_t a = rows[g][2 * i], b = rows[g][2 * i + 1];
      x += a * vx[g][0] + b * vx[g][1];
      y += a * vy[g][0] + b * vy[g][1];
      z += a * vz[g][0] + b * vz[g][1];
    }
    ax[i] += static_cast<float>(x) * inverse[0];
    ay[i] += static_cast<float>(y) * inverse[1];
    az[i] += static_cast<float>(z) * inverse[2];
  }
}

using Accumulate = void (*)(const int16_t* const*, const i16x8*, const i16x8*, const i16x8*, const float*, int, float*,
                            float*, float*);
template <int... P>
constexpr std::array<Accumulate, sizeof...(P)> accumulators(std::integer_sequence<int, P...>) {
  return {&accumulatePairs<P + 1>...};
}
// accumulate[P − 1] sums P pairs: a group holds however many non-zero pairs remain, up to G.
constexpr auto accumulate = accumulators(std::make_integer_sequence<int, G>{});

// Largest |row[i]| over n values (finite).
float largestMagnitude(const float* row, int n) {
  typedef uint32_t u32x4 __attribute__((vector_size(16)));
  f32x4 m = {};
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const f32x4 a = (f32x4)((u32x4)loadF(row + i) & 0x7fffffffu);
    m = a > m ? a : m;
  }
  float largest = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
  for (; i < n; ++i) largest = std::max(largest, std::fabs(row[i]));
  return largest;
}

// Scale of a row over a block: largest / 32767 rounded up, so |value| / scale ≤ 32767.
float blockScale(float largest) {
  float scale = static_cast<float>(largest / static_cast<double>(kCodeMax));
  if (static_cast<double>(scale) * kCodeMax < largest) scale = std::nextafter(scale, INFINITY);
  return scale;
}

inline int16_t code(float value, double inverse) {
  return static_cast<int16_t>(std::clamp(std::nearbyint(value * inverse), -double(kCodeMax), double(kCodeMax)));
}

// The codes of rows a and b (a pair) interleaved: out[2i] = code(a[i]), out[2i + 1] = code(b[i]).
// Four points at a time in SIMD: round to nearest even in double by adding 1.5 · 2^52 (the
// integer lands in the low mantissa bits, two's complement), exactly as nearbyint does.
void quantizePair(const float* a, const float* b, double inverseA, double inverseB, int n, int16_t* out) {
  typedef float f32x2 __attribute__((vector_size(8)));
  constexpr double kRound = 6755399441055744.0;  // 1.5 · 2^52
  const f64x2 ia = f64x2{} + inverseA, ib = f64x2{} + inverseB;
  const f64x2 top = f64x2{} + double(kCodeMax), bottom = f64x2{} - double(kCodeMax), round = f64x2{} + kRound;
  const auto codes = [&](f32x2 v, f64x2 inverse) {
    f64x2 x = __builtin_convertvector(v, f64x2) * inverse;
    x = x > top ? top : x;
    x = x < bottom ? bottom : x;
    return (i16x8)(x + round);  // lanes 0 and 4: the two codes
  };
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const f32x4 va = loadF(a + i), vb = loadF(b + i);
    const i16x8 a01 = codes(f32x2{va[0], va[1]}, ia), a23 = codes(f32x2{va[2], va[3]}, ia);
    const i16x8 b01 = codes(f32x2{vb[0], vb[1]}, ib), b23 = codes(f32x2{vb[2], vb[3]}, ib);
    const i16x8 low = __builtin_shufflevector(a01, b01, 0, 8, 4, 12, 0, 8, 4, 12);
    const i16x8 high = __builtin_shufflevector(a23, b23, 0, 8, 4, 12, 0, 8, 4, 12);
    const i16x8 both = __builtin_shufflevector(low, high, 0, 1, 2, 3, 8, 9, 10, 11);
    std::memcpy(out + 2 * i, &both, sizeof both);
  }
  for (; i < n; ++i) out[2 * i] = code(a[i], inverseA), out[2 * i + 1] = code(b[i], inverseB);
}

}  // namespace

void quantizeFixed16(const float* values, int64_t valueStride, int firstRow, int rows, int rowCount, int count,
                     int16_t* codes, int64_t pairStride, float* scales, int64_t scaleStride, const int32_t* order) {
  const auto source = [&](int k) { return values + (order ? order[firstRow + k] : k) * valueStride; };
  for (int start = 0, block = 0; start < count; start += kFixed16BlockPoints, ++block) {
    const int n = std::min(kFixed16BlockPoints, count - start);
    for (int k = 0; k < rows;) {
      const int r = firstRow + k;
      const float* row = source(k) + start;
      const float scale = blockScale(largestMagnitude(row, n));
      scales[block * scaleStride + r] = scale;
      const double inverse = scale > 0 ? 1.0 / scale : 0.0;
      int16_t* out = codes + (r / 2) * pairStride + 2 * static_cast<int64_t>(start) + (r & 1);
      if (r % 2 == 0 && k + 1 < rows) {  // both rows of the pair: interleaved in one pass
        const float* next = source(k + 1) + start;
        const float nextScale = blockScale(largestMagnitude(next, n));
        scales[block * scaleStride + r + 1] = nextScale;
        quantizePair(row, next, inverse, nextScale > 0 ? 1.0 / nextScale : 0.0, n, out);
        k += 2;
        continue;
      }
      for (int i = 0; i < n; ++i) out[2 * i] = code(row[i], inverse);
      if (r == rowCount - 1 && r % 2 == 0)  // the missing partner of an odd R's last row
        for (int i = 0; i < n; ++i) out[2 * i + 1] = 0;
      ++k;
    }
  }
}

void dequantizeFixed16(const int16_t* codes, const float* scales, int pointCount, int rowCount, int firstRow, int rows,
                       float* out) {
  const size_t rowLength = 2 * static_cast<size_t>(pointCount);
  for (int k = 0; k < rows; ++k) {
    const int r = firstRow + k;
    const int16_t* row = codes + static_cast<size_t>(r / 2) * rowLength + (r & 1);
    float* o = out + static_cast<size_t>(k) * pointCount;
    for (int p = 0; p < pointCount; ++p) {
      const double scale = scales[static_cast<size_t>(p / kFixed16BlockPoints) * rowCount + r];
      o[p] = static_cast<float>(row[2 * static_cast<size_t>(p)] * scale);
    }
  }
}

void addFixed16Pairs(const int16_t* codes, const float* scales, int pointCount, int rowCount, const int32_t* pairs,
                     int pairCount, const double* vectors, const float* base, float* out) {
  if (pointCount <= 0) return;
  const size_t rowLength = 2 * static_cast<size_t>(pointCount);
  // The point blocks are independent (parallel_for.h): any thread count gives the same bits.
  parallelFor((pointCount + kFixed16BlockPoints - 1) / kFixed16BlockPoints, [&](int block) {
    alignas(16) float ax[kFixed16BlockPoints], ay[kFixed16BlockPoints], az[kFixed16BlockPoints];
    const int first = block * kFixed16BlockPoints;
    const int count = std::min(kFixed16BlockPoints, pointCount - first);
    const float* blockScales = scales + static_cast<size_t>(first / kFixed16BlockPoints) * rowCount;
    bool touched = false;
    int k = 0;
    while (k < pairCount) {
      // The next (up to) G pairs with a non-zero coefficient in this block.
      const int16_t* rows[G];
      double c[G][2][3];
      int g = 0;
      for (; k < pairCount && g < G; ++k) {
        const int q = pairs ? pairs[k] : k;
        const double* v = vectors + 6 * static_cast<size_t>(k);
        const double scaleA = blockScales[2 * q], scaleB = 2 * q + 1 < rowCount ? blockScales[2 * q + 1] : 0.0;
        bool nonZero = false;
        for (int a = 0; a < 3; ++a) {
          c[g][0][a] = scaleA * v[a], c[g][1][a] = scaleB * v[3 + a];
          nonZero |= c[g][0][a] != 0 || c[g][1][a] != 0;
        }
        if (nonZero) rows[g++] = codes + static_cast<size_t>(q) * rowLength + 2 * static_cast<size_t>(first);
      }
      if (g == 0) break;
      if (!touched) {
        std::fill(ax, ax + count, 0.0f), std::fill(ay, ay + count, 0.0f), std::fill(az, az + count, 0.0f);
        touched = true;
      }
      i16x8 coefficients[3][G];
      float inverse[3];
      for (int a = 0; a < 3; ++a) {
        double largest = 0, sum = 0;
        for (int j = 0; j < g; ++j)
          for (int f = 0; f < 2; ++f) largest = std::max(largest, std::fabs(c[j][f][a])), sum += std::fabs(c[j][f][a]);
        // σ: the largest with max|c| σ ≤ 32767 and Σ|c| σ ≤ 65538 − 2g (each rounding adds ≤ 1/2).
        const double sigma = sum > 0 ? std::min(kCodeMax / largest, (kGroupSumMax - 2 * g) / sum) : 0.0;
        inverse[a] = sum > 0 ? static_cast<float>(1.0 / sigma) : 0.0f;
        for (int j = 0; j < g; ++j) {
          const auto code = [&](double x) {
            return static_cast<int16_t>(std::clamp(std::nearbyint(x * sigma), -double(kCodeMax), double(kCodeMax)));
          };
          const int16_t qa = code(c[j][0][a]), qb = code(c[j][1][a]);
          coefficients[a][j] = i16x8{qa, qb, qa, qb, qa, qb, qa, qb};
        }
      }
      accumulate[g - 1](rows, coefficients[0], coefficients[1], coefficients[2], inverse, count, ax, ay, az);
    }
    const float* b = base + 3 * static_cast<size_t>(first);
    float* o = out + 3 * static_cast<size_t>(first);
    if (!touched) {
      if (o != b) std::memcpy(o, b, 3 * sizeof(float) * static_cast<size_t>(count));
      return;
    }
    for (int i = 0; i < count; ++i) o[3 * i] = b[3 * i] + ax[i], o[3 * i + 1] = b[3 * i + 1] + ay[i], o[3 * i + 2] = b[3 * i + 2] + az[i];
  });
}

}  // namespace cagedeform
