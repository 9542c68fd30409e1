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
// operations in the one-thread scatter (vertexNormals) and the split one (vertexNormalsSplit),
// so both give the same bits.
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

// At most this many vertex units in the split pass (each keeps its own box on the stack).
constexpr int kMaxVertexUnits = 256;

// Faces per range of the split pass: `units` ranges (at least 1) cover the triangles.
inline int splitUnitFaces(int triangleCount, int units) {
  const int n = std::max(1, std::min(units, triangleCount));
  return std::max(1, (triangleCount + n - 1) / n);
}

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

int planSplitNormals(const int32_t* triangles, int triangleCount, int vertexCount, int units, int32_t* firstFace,
                     int32_t* deferred) {
  std::fill(firstFace, firstFace + vertexCount, std::numeric_limits<int32_t>::max());
  for (int t = triangleCount - 1; t >= 0; --t)
    for (int k = 0; k < 3; ++k) firstFace[triangles[3 * t + k]] = t;
  const int perUnit = splitUnitFaces(triangleCount, units);
  int count = 0;
  for (int t = perUnit; t < triangleCount; ++t) {
    const int start = t / perUnit * perUnit;
    bool later = false;
    for (int k = 0; k < 3; ++k) later |= firstFace[triangles[3 * t + k]] < start;
    if (later) deferred[count++] = t;
  }
  return count;
}

void vertexNormalsSplit(const float* positions, int vertexCount, const int32_t* triangles, int triangleCount, int units,
                        const int32_t* firstFace, const int32_t* deferred, int deferredCount, float* scratch,
                        float* normals, float* bounds) {
  if (vertexCount <= 0) return;
  const int vertexUnits = std::min(kMaxVertexUnits, (vertexCount + 4095) / 4096);
  const int perVertexUnit = (vertexCount + vertexUnits - 1) / vertexUnits;
  parallelFor(vertexUnits, [&](int unit) {
    const int first = unit * perVertexUnit, last = std::min(vertexCount, first + perVertexUnit);
    if (first < last) std::memset(scratch + 4 * static_cast<size_t>(first), 0, sizeof(float) * 4 * static_cast<size_t>(last - first));
  });
  // Each face range adds into the vertices whose first face it holds (no other range writes them).
  const int perUnit = splitUnitFaces(triangleCount, units);
  // Only the range's deferred faces (a sorted list: a cursor walks it) check their corners' owners.
  parallelFor((triangleCount + perUnit - 1) / perUnit, [&](int unit) {
    const int start = unit * perUnit, end = std::min(triangleCount, start + perUnit);
    const int32_t* next = std::lower_bound(deferred, deferred + deferredCount, start);
    for (int t = start; t < end; ++t) {
      const int32_t* corners = triangles + 3 * t;
      alignas(16) float n[4];
      storeFaceNormal(positions, corners, n);
      const bool checked = next < deferred + deferredCount && *next == t;
      next += checked;
      for (int k = 0; k < 3; ++k)
        if (!checked || firstFace[corners[k]] >= start) addTo(scratch + 4 * corners[k], n);
    }
  });
  // Then, in face order, what later ranges add to earlier ranges' vertices: every vertex's sum
  // has taken its faces in ascending order, as vertexNormals' scatter does.
  for (int i = 0; i < deferredCount; ++i) {
    const int t = deferred[i], start = t / perUnit * perUnit;
    const int32_t* corners = triangles + 3 * t;
    alignas(16) float n[4];
    storeFaceNormal(positions, corners, n);
    for (int k = 0; k < 3; ++k)
      if (firstFace[corners[k]] < start) addTo(scratch + 4 * corners[k], n);
  }
  float boxes[kMaxVertexUnits][6];
  parallelFor(vertexUnits, [&](int unit) {
    // The first unit starts its box at the first position (as vertexNormals does), the others
    // empty: merged in unit order with the same comparisons, the box is vertexNormals' bit for bit.
    constexpr float inf = std::numeric_limits<float>::infinity();
    float lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
    if (unit == 0) std::copy(positions, positions + 3, lo), std::copy(positions, positions + 3, hi);
    const int first = unit * perVertexUnit, last = std::min(vertexCount, first + perVertexUnit);
    for (int v = first; v < last; ++v) normalize(scratch + 4 * v, positions + 3 * v, normals + 3 * v, lo, hi);
    std::copy(lo, lo + 3, boxes[unit]), std::copy(hi, hi + 3, boxes[unit] + 3);
  });
  for (int k = 0; k < 3; ++k) {
    float lo = boxes[0][k], hi = boxes[0][3 + k];
    for (int u = 1; u < vertexUnits; ++u) {
      lo = boxes[u][k] < lo ? boxes[u][k] : lo;
      hi = boxes[u][3 + k] > hi ? boxes[u][3 + k] : hi;
    }
    bounds[k] = lo, bounds[3 + k] = hi;
  }
}

}  // namespace cagedeform
