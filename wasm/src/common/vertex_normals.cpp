#include "common/vertex_normals.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/parallel_for.h"

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

namespace cagedeform {

namespace {

// One face's (p_b − p_a) × (p_c − p_a) into n[0..3] (n[3] = 0), and n added to a sum: the same
// operations in the scatter (vertexNormals) and the gather (vertexNormalsGathered), so both
// give the same bits.
#if defined(__wasm_simd128__)

inline v128_t loadPoint(const float* p) { return wasm_f32x4_make(p[0], p[1], p[2], 0.0f); }

inline v128_t faceNormal(const float* positions, const int32_t* corners) {
  const v128_t pa = loadPoint(positions + 3 * corners[0]);
  const v128_t u = wasm_f32x4_sub(loadPoint(positions + 3 * corners[1]), pa);
  const v128_t v = wasm_f32x4_sub(loadPoint(positions + 3 * corners[2]), pa);
  // u × v = u.yzx · v.zxy − u.zxy · v.yzx (lane 3: 0 · 0 − 0 · 0).
  return wasm_f32x4_sub(wasm_f32x4_mul(wasm_i32x4_shuffle(u, u, 1, 2, 0, 3), wasm_i32x4_shuffle(v, v, 2, 0, 1, 3)),
                        wasm_f32x4_mul(wasm_i32x4_shuffle(u, u, 2, 0, 1, 3), wasm_i32x4_shuffle(v, v, 1, 2, 0, 3)));
}
inline void storeFaceNormal(const float* positions, const int32_t* corners, float* n) {
  wasm_v128_store(n, faceNormal(positions, corners));
}
inline void addTo(float* sum, const float* n) { wasm_v128_store(sum, wasm_f32x4_add(wasm_v128_load(sum), wasm_v128_load(n))); }

void accumulate(const float* positions, const int32_t* triangles, int triangleCount, float* scratch) {
  for (int t = 0; t < triangleCount; ++t) {
    const v128_t n = faceNormal(positions, triangles + 3 * t);
    for (int k = 0; k < 3; ++k) {
      float* s = scratch + 4 * triangles[3 * t + k];
      wasm_v128_store(s, wasm_f32x4_add(wasm_v128_load(s), n));
    }
  }
}

#else

inline void storeFaceNormal(const float* positions, const int32_t* corners, float* n) {
  const float* pa = positions + 3 * corners[0];
  const float* pb = positions + 3 * corners[1];
  const float* pc = positions + 3 * corners[2];
  const float ux = pb[0] - pa[0], uy = pb[1] - pa[1], uz = pb[2] - pa[2];
  const float vx = pc[0] - pa[0], vy = pc[1] - pa[1], vz = pc[2] - pa[2];
  n[0] = uy * vz - uz * vy, n[1] = uz * vx - ux * vz, n[2] = ux * vy - uy * vx, n[3] = 0.0f;
}
inline void addTo(float* sum, const float* n) {
  for (int k = 0; k < 4; ++k) sum[k] += n[k];
}

void accumulate(const float* positions, const int32_t* triangles, int triangleCount, float* scratch) {
  for (int t = 0; t < triangleCount; ++t) {
    float n[4];
    storeFaceNormal(positions, triangles + 3 * t, n);
    for (int k = 0; k < 3; ++k) addTo(scratch + 4 * triangles[3 * t + k], n);
  }
}

#endif

// normals[v] = sums[v] / |sums[v]| (0 for a zero sum) for v in [first, last), and the range's
// box grown into lo, hi.
inline void normalize(const float* s, const float* p, float* out, float* lo, float* hi) {
  const float length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  const float inverse = length > 0.0f ? 1.0f / length : 0.0f;
  for (int k = 0; k < 3; ++k) {
    out[k] = s[k] * inverse;
    lo[k] = p[k] < lo[k] ? p[k] : lo[k];
    hi[k] = p[k] > hi[k] ? p[k] : hi[k];
  }
}

// Units of the gather's passes: faces and vertices per unit, and at most this many vertex units
// (each keeps its own box on the stack).
constexpr int kFacesPerUnit = 8192;
constexpr int kMaxVertexUnits = 256;

}  // namespace

void vertexNormals(const float* positions, int vertexCount, const int32_t* triangles, int triangleCount,
                   float* scratch, float* normals, float* bounds) {
  if (vertexCount <= 0) return;
  std::memset(scratch, 0, sizeof(float) * 4 * static_cast<size_t>(vertexCount));
  accumulate(positions, triangles, triangleCount, scratch);
  float lo[3] = {positions[0], positions[1], positions[2]};
  float hi[3] = {positions[0], positions[1], positions[2]};
  for (int v = 0; v < vertexCount; ++v) normalize(scratch + 4 * v, positions + 3 * v, normals + 3 * v, lo, hi);
  for (int k = 0; k < 3; ++k) {
    bounds[k] = lo[k];
    bounds[3 + k] = hi[k];
  }
}

void vertexFaceIncidence(const int32_t* triangles, int triangleCount, int vertexCount, int32_t* offsets,
                         int32_t* faces) {
  std::fill(offsets, offsets + vertexCount + 1, 0);
  for (int i = 0; i < 3 * triangleCount; ++i) ++offsets[triangles[i] + 1];
  for (int v = 0; v < vertexCount; ++v) offsets[v + 1] += offsets[v];
  // Fill in ascending face order, with offsets[v] as the cursor of v; then shift back.
  for (int t = 0; t < triangleCount; ++t)
    for (int k = 0; k < 3; ++k) faces[offsets[triangles[3 * t + k]]++] = t;
  for (int v = vertexCount; v > 0; --v) offsets[v] = offsets[v - 1];
  offsets[0] = 0;
}

void vertexNormalsGathered(const float* positions, int vertexCount, const int32_t* triangles, int triangleCount,
                           const int32_t* offsets, const int32_t* faces, float* faceNormals, float* normals,
                           float* bounds) {
  if (vertexCount <= 0) return;
  parallelFor((triangleCount + kFacesPerUnit - 1) / kFacesPerUnit, [&](int unit) {
    const int end = std::min(triangleCount, (unit + 1) * kFacesPerUnit);
    for (int t = unit * kFacesPerUnit; t < end; ++t) storeFaceNormal(positions, triangles + 3 * t, faceNormals + 4 * t);
  });
  const int units = std::min(kMaxVertexUnits, (vertexCount + 4095) / 4096);
  const int perUnit = (vertexCount + units - 1) / units;
  float boxes[kMaxVertexUnits][6];
  parallelFor(units, [&](int unit) {
    // The first unit starts its box at the first position (as vertexNormals does), the others
    // empty: merged in unit order with the same comparisons, the box is vertexNormals' bit for bit.
    constexpr float inf = std::numeric_limits<float>::infinity();
    float lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
    if (unit == 0) std::copy(positions, positions + 3, lo), std::copy(positions, positions + 3, hi);
    const int first = unit * perUnit, last = std::min(vertexCount, first + perUnit);
    for (int v = first; v < last; ++v) {
      alignas(16) float sum[4] = {0.0f, 0.0f, 0.0f, 0.0f};
      for (int i = offsets[v]; i < offsets[v + 1]; ++i) addTo(sum, faceNormals + 4 * faces[i]);
      normalize(sum, positions + 3 * v, normals + 3 * v, lo, hi);
    }
    std::copy(lo, lo + 3, boxes[unit]), std::copy(hi, hi + 3, boxes[unit] + 3);
  });
  for (int k = 0; k < 3; ++k) {
    float lo = boxes[0][k], hi = boxes[0][3 + k];
    for (int u = 1; u < units; ++u) {
      lo = boxes[u][k] < lo ? boxes[u][k] : lo;
      hi = boxes[u][3 + k] > hi ? boxes[u][3 + k] : hi;
    }
    bounds[k] = lo, bounds[3 + k] = hi;
  }
}

}  // namespace cagedeform
