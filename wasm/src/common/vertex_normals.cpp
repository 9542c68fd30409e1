#include "common/vertex_normals.h"

#include <cmath>
#include <cstring>
#include <initializer_list>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

namespace cagedeform {

namespace {

#if defined(__wasm_simd128__)

inline v128_t loadPoint(const float* p) { return wasm_f32x4_make(p[0], p[1], p[2], 0.0f); }

void accumulate(const float* positions, const int32_t* triangles, int triangleCount, float* scratch) {
  for (int t = 0; t < triangleCount; ++t) {
    const int32_t a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
    const v128_t pa = loadPoint(positions + 3 * a);
    const v128_t u = wasm_f32x4_sub(loadPoint(positions + 3 * b), pa);
    const v128_t v = wasm_f32x4_sub(loadPoint(positions + 3 * c), pa);
    // u × v = u.yzx · v.zxy − u.zxy · v.yzx (lane 3: 0 · 0 − 0 · 0).
    const v128_t n = wasm_f32x4_sub(wasm_f32x4_mul(wasm_i32x4_shuffle(u, u, 1, 2, 0, 3), wasm_i32x4_shuffle(v, v, 2, 0, 1, 3)),
                                    wasm_f32x4_mul(wasm_i32x4_shuffle(u, u, 2, 0, 1, 3), wasm_i32x4_shuffle(v, v, 1, 2, 0, 3)));
    float* sa = scratch + 4 * a;
    float* sb = scratch + 4 * b;
    float* sc = scratch + 4 * c;
    wasm_v128_store(sa, wasm_f32x4_add(wasm_v128_load(sa), n));
    wasm_v128_store(sb, wasm_f32x4_add(wasm_v128_load(sb), n));
    wasm_v128_store(sc, wasm_f32x4_add(wasm_v128_load(sc), n));
  }
}

#else

void accumulate(const float* positions, const int32_t* triangles, int triangleCount, float* scratch) {
  for (int t = 0; t < triangleCount; ++t) {
    const int32_t a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
    const float* pa = positions + 3 * a;
    const float* pb = positions + 3 * b;
    const float* pc = positions + 3 * c;
    const float ux = pb[0] - pa[0], uy = pb[1] - pa[1], uz = pb[2] - pa[2];
    const float vx = pc[0] - pa[0], vy = pc[1] - pa[1], vz = pc[2] - pa[2];
    const float n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    for (const int32_t corner : {a, b, c})
      for (int k = 0; k < 3; ++k) scratch[4 * corner + k] += n[k];
  }
}

#endif

}  // namespace

void vertexNormals(const float* positions, int vertexCount, const int32_t* triangles, int triangleCount,
                   float* scratch, float* normals, float* bounds) {
  if (vertexCount <= 0) return;
  std::memset(scratch, 0, sizeof(float) * 4 * static_cast<size_t>(vertexCount));
  accumulate(positions, triangles, triangleCount, scratch);
  float lo[3] = {positions[0], positions[1], positions[2]};
  float hi[3] = {positions[0], positions[1], positions[2]};
  for (int v = 0; v < vertexCount; ++v) {
    const float* s = scratch + 4 * v;
    const float* p = positions + 3 * v;
    float* out = normals + 3 * v;
    const float length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    const float inverse = length > 0.0f ? 1.0f / length : 0.0f;
    for (int k = 0; k < 3; ++k) {
      out[k] = s[k] * inverse;
      lo[k] = p[k] < lo[k] ? p[k] : lo[k];
      hi[k] = p[k] > hi[k] ? p[k] : hi[k];
    }
  }
  for (int k = 0; k < 3; ++k) {
    bounds[k] = lo[k];
    bounds[3 + k] = hi[k];
  }
}

}  // namespace cagedeform
