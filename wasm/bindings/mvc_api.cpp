// C ABI of the MVC module (wasm/src/mvc): weight computation (optimized and reference) and
// the per-frame interpolation kernels. Statuses are cagedeform::Status as int.
#include <emscripten/emscripten.h>

#include <cstdint>

#include "mvc/fixed16_weights.h"
#include "mvc/float16_weights.h"
#include "mvc/interpolate.h"
#include "mvc/mean_value_coordinates.h"
#include "mvc/mvc_reference.h"

extern "C" {

// weights: #C by #P float32, cage-vertex-major (weights[c * rowStride + p]; rowStride 0 means
// pointCount; a double so that any int64 fits).
EMSCRIPTEN_KEEPALIVE int cd_mvc_weights(const double* points, int pointCount, const double* cageVertices,
                                        int cageVertexCount, const int32_t* cageTriangles,
                                        int cageTriangleCount, float* weights, double rowStride) {
  return static_cast<int>(cagedeform::meanValueCoordinates(points, pointCount, cageVertices, cageVertexCount,
                                                           cageTriangles, cageTriangleCount, weights,
                                                           static_cast<int64_t>(rowStride)));
}

// Same layout in double, computed by the plain loop of the paper (test oracle, baseline).
EMSCRIPTEN_KEEPALIVE int cd_mvc_weights_reference(const double* points, int pointCount,
                                                  const double* cageVertices, int cageVertexCount,
                                                  const int32_t* cageTriangles, int cageTriangleCount,
                                                  double* weights) {
  return static_cast<int>(cagedeform::meanValueCoordinatesReference(
      points, pointCount, cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, weights));
}

// out (#P by 3 float32) = base + W · vectors (vectors e.g. cage − restCage); store is
// cagedeform::WeightStore as int (0 float32, 1 float16). base may equal out.
EMSCRIPTEN_KEEPALIVE void cd_interpolate_full(const void* weights, int store, int pointCount, int columnCount,
                                              const double* vectors, const float* base, float* out) {
  cagedeform::interpolateFull(weights, static_cast<cagedeform::WeightStore>(store), pointCount, columnCount, vectors,
                              base, out);
}

// out = base + Σ_k W[moved[k]] · vectors[k] (base may equal out).
EMSCRIPTEN_KEEPALIVE void cd_interpolate_moved(const void* weights, int store, int pointCount, const int32_t* moved,
                                               int movedCount, const double* vectors, const float* base, float* out) {
  cagedeform::interpolateMoved(weights, static_cast<cagedeform::WeightStore>(store), pointCount, moved, movedCount,
                               vectors, base, out);
}

// out[i] = the 16-bit weight code of in[i], nearest even, saturating (mvc/float16_weights.h).
EMSCRIPTEN_KEEPALIVE void cd_floats_to_weights16(const float* in, int count, uint16_t* out) {
  cagedeform::floatsToWeights16(in, static_cast<size_t>(count), out);
}

// out[i] = the value of code in[i], exactly.
EMSCRIPTEN_KEEPALIVE void cd_weights16_to_floats(const uint16_t* in, int count, float* out) {
  cagedeform::weights16ToFloats(in, static_cast<size_t>(count), out);
}

// The fixed16 store (fixed16_weights.h): sizes, quantizing rows of a block-aligned range,
// reading rows back, and the per-frame pass over a list of row pairs.
EMSCRIPTEN_KEEPALIVE double cd_fixed16_code_count(int pointCount, int rowCount) {
  return static_cast<double>(cagedeform::fixed16CodeCount(pointCount, rowCount));
}
EMSCRIPTEN_KEEPALIVE double cd_fixed16_scale_count(int pointCount, int rowCount) {
  return static_cast<double>(cagedeform::fixed16ScaleCount(pointCount, rowCount));
}
EMSCRIPTEN_KEEPALIVE int cd_fixed16_block_points() { return cagedeform::kFixed16BlockPoints; }
// Strides are doubles so that a stride past 2^31 still passes (exact up to 2^53).
EMSCRIPTEN_KEEPALIVE void cd_fixed16_quantize(const float* values, double valueStride, int firstRow, int rows, int rowCount,
                                              int count, int16_t* codes, double pairStride, float* scales,
                                              double scaleStride, const int32_t* order) {
  cagedeform::quantizeFixed16(values, static_cast<int64_t>(valueStride), firstRow, rows, rowCount, count, codes,
                              static_cast<int64_t>(pairStride), scales, static_cast<int64_t>(scaleStride), order);
}
EMSCRIPTEN_KEEPALIVE void cd_fixed16_dequantize(const int16_t* codes, const float* scales, int pointCount, int rowCount,
                                                int firstRow, int rows, float* out) {
  cagedeform::dequantizeFixed16(codes, scales, pointCount, rowCount, firstRow, rows, out);
}
// out = base + Σ over pairs (pairs may be null: 0..pairCount − 1).
EMSCRIPTEN_KEEPALIVE void cd_fixed16_add_pairs(const int16_t* codes, const float* scales, int pointCount, int rowCount,
                                               const int32_t* pairs, int pairCount, const double* vectors,
                                               const float* base, float* out) {
  cagedeform::addFixed16Pairs(codes, scales, pointCount, rowCount, pairs, pairCount, vectors, base, out);
}

}  // extern "C"
