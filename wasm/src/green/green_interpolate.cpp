#include "green/green_interpolate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/parallel_for.h"
#include "mvc/float16_weights.h"
#include "mvc/simd.h"

namespace cagedeform {
namespace {

using simd::f32x4;

void edgeVectors(const double* cage, const int32_t* tri, int orientation, double* u, double* v) {
  // Reversed cages are read as (p0, p2, p1), as the coordinates kernel reads them.
  const int32_t a = tri[0], b = orientation > 0 ? tri[1] : tri[2], c = orientation > 0 ? tri[2] : tri[1];
  for (int k = 0; k < 3; ++k) u[k] = cage[3 * b + k] - cage[3 * a + k], v[k] = cage[3 * c + k] - cage[3 * a + k];
}
double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// s n' of one face for `cage` against the rest edge vectors u, v (0 when degenerate).
void stretchedNormal(const double* u, const double* v, const double* cage, const int32_t* tri, int orientation,
                     double* out) {
  double du[3], dv[3];
  edgeVectors(cage, tri, orientation, du, dv);
  const double uu = dot(u, u), vv = dot(v, v), uv = dot(u, v);
  const double restTwiceArea2 = uu * vv - uv * uv;  // |u × v|²
  const double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
  const double length = std::sqrt(dot(n, n));
  const double longest = std::max({uu, vv, (u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) + (u[2] - v[2]) * (u[2] - v[2])});
  if (!(restTwiceArea2 > 1e-16 * longest * longest) || !(length > 0) || !std::isfinite(length)) {
    out[0] = out[1] = out[2] = 0;
    return;
  }
  // sqrt(8)·area = sqrt(2)·|u × v|.
  const double s2 = dot(du, du) * vv - 2.0 * dot(du, dv) * uv + dot(dv, dv) * uu;
  const double s = std::sqrt(std::max(0.0, s2) / (2.0 * restTwiceArea2));
  for (int k = 0; k < 3; ++k) out[k] = s * n[k] / length;
}

constexpr int kBlock = 2048;  // 2048 points × 3 accumulators × 4 bytes = 24 KB: stays in L1

inline f32x4 loadF(const float* p) { f32x4 v; std::memcpy(&v, p, sizeof v); return v; }
inline void storeF(float* p, f32x4 v) { std::memcpy(p, &v, sizeof v); }
// Four ψ values of a row: float32 as stored, or 16-bit codes times kWeight16Scale (folded
// into the face vectors by the caller).
inline f32x4 load4(const float* p) { return loadF(p); }
inline f32x4 load4(const uint16_t* p) { return loadWeights16x4Scaled(p); }
inline float load1(const float* p) { return *p; }
inline float load1(const uint16_t* p) { uint16_t c[4] = {*p, 0, 0, 0}; return loadWeights16x4Scaled(c)[0]; }

template <int G, typename Row>
void accumulateGroup(const Row* const* rows, const float* x, const float* y, const float* z, int count, float* ax,
                     float* ay, float* az) {
  f32x4 vx[G], vy[G], vz[G];
  for (int g = 0; g < G; ++g) vx[g] = f32x4{} + x[g], vy[g] = f32x4{} + y[g], vz[g] = f32x4{} + z[g];
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    f32x4 sx = loadF(ax + i), sy = loadF(ay + i), sz = loadF(az + i);
    for (int g = 0; g < G; ++g) {
      const f32x4 w = load4(rows[g] + i);
      sx += w * vx[g];
      sy += w * vy[g];
      sz += w * vz[g];
    }
    storeF(ax + i, sx), storeF(ay + i, sy), storeF(az + i, sz);
  }
  for (; i < count; ++i)
    for (int g = 0; g < G; ++g) {
      const float w = load1(rows[g] + i);
      ax[i] += w * x[g], ay[i] += w * y[g], az[i] += w * z[g];
    }
}

template <typename Row>
void addRows(const Row* psi, int pointCount, const int32_t* faces, int faceCount, const double* vectors, double scale,
             float* out) {
  if (pointCount <= 0 || faceCount <= 0) return;
  // The point blocks are independent (parallel_for.h): any thread count gives the same bits.
  parallelFor((pointCount + kBlock - 1) / kBlock, [&](int block) {
    alignas(16) float ax[kBlock], ay[kBlock], az[kBlock];
    const int first = block * kBlock;
    const int count = std::min(kBlock, pointCount - first);
    std::fill(ax, ax + count, 0.0f), std::fill(ay, ay + count, 0.0f), std::fill(az, az + count, 0.0f);
    int k = 0;
    // Eight rows per pass, as the MVC kernels (fewest accumulator round trips), then singles.
    auto pass = [&](auto group) {
      constexpr int G = decltype(group)::value;
      const Row* rows[G];
      float x[G], y[G], z[G];
      for (int g = 0; g < G; ++g) {
        const int face = faces ? faces[k + g] : k + g;
        rows[g] = psi + static_cast<size_t>(face) * pointCount + first;
        x[g] = static_cast<float>(scale * vectors[3 * (k + g)]);
        y[g] = static_cast<float>(scale * vectors[3 * (k + g) + 1]);
        z[g] = static_cast<float>(scale * vectors[3 * (k + g) + 2]);
      }
      accumulateGroup<G, Row>(rows, x, y, z, count, ax, ay, az);
      k += G;
    };
    while (k + 8 <= faceCount) pass(std::integral_constant<int, 8>{});
    while (k < faceCount) pass(std::integral_constant<int, 1>{});
    float* o = out + 3 * static_cast<size_t>(first);
    for (int i = 0; i < count; ++i) o[3 * i] += ax[i], o[3 * i + 1] += ay[i], o[3 * i + 2] += az[i];
  });
}

}  // namespace

void greenFaceVectors(const double* restCage, const double* cage, const double* reference, const int32_t* triangles,
                      int orientation, const int32_t* faces, int faceCount, double* out) {
  for (int k = 0; k < faceCount; ++k) {
    const int32_t* tri = triangles + 3 * (faces ? faces[k] : k);
    double u[3], v[3], now[3];
    edgeVectors(restCage, tri, orientation, u, v);
    stretchedNormal(u, v, cage, tri, orientation, now);
    if (reference) {
      double before[3];
      stretchedNormal(u, v, reference, tri, orientation, before);
      for (int i = 0; i < 3; ++i) now[i] -= before[i];
    }
    std::copy(now, now + 3, out + 3 * k);
  }
}

void addFaceColumns(const float* psi, int pointCount, const int32_t* faces, int faceCount, const double* vectors,
                    float* out) {
  addRows(psi, pointCount, faces, faceCount, vectors, 1.0, out);
}

void addFaceColumns16(const uint16_t* psi, double psiScale, int pointCount, const int32_t* faces, int faceCount,
                      const double* vectors, float* out) {
  // The codes decode to ψ / psiScale times kWeight16Scale: both factors go into the vectors.
  addRows(psi, pointCount, faces, faceCount, vectors, psiScale / kWeight16Scale, out);
}

}  // namespace cagedeform
