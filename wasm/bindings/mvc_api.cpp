// C ABI of the MVC module (wasm/src/mvc): weight computation (optimized and reference) and
// the per-frame interpolation kernels. Statuses are cagedeform::Status as int.
#include <emscripten/emscripten.h>

#include <cstdint>

#include "mvc/interpolate.h"
#include "mvc/mean_value_coordinates.h"
#include "mvc/mvc_reference.h"

extern "C" {

// weights: #C by #P float32, cage-vertex-major (weights[c * pointCount + p]).
EMSCRIPTEN_KEEPALIVE int cd_mvc_weights(const double* points, int pointCount, const double* cageVertices,
                                        int cageVertexCount, const int32_t* cageTriangles,
                                        int cageTriangleCount, float* weights) {
  return static_cast<int>(cagedeform::meanValueCoordinates(points, pointCount, cageVertices, cageVertexCount,
                                                           cageTriangles, cageTriangleCount, weights));
}

// Same layout in double, computed by the plain loop of the paper (test oracle, baseline).
EMSCRIPTEN_KEEPALIVE int cd_mvc_weights_reference(const double* points, int pointCount,
                                                  const double* cageVertices, int cageVertexCount,
                                                  const int32_t* cageTriangles, int cageTriangleCount,
                                                  double* weights) {
  return static_cast<int>(cagedeform::meanValueCoordinatesReference(
      points, pointCount, cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, weights));
}

// out (#P by 3 float32) = W · cage.
EMSCRIPTEN_KEEPALIVE void cd_interpolate_full(const float* weights, int pointCount, int cageVertexCount,
                                              const double* cage, float* out) {
  cagedeform::interpolateFull(weights, pointCount, cageVertexCount, cage, out);
}

// out = base + Σ_k W[:, moved[k]] · delta[k] (base may equal out).
EMSCRIPTEN_KEEPALIVE void cd_interpolate_moved(const float* weights, int pointCount, int cageVertexCount,
                                               const int32_t* moved, int movedCount, const double* delta,
                                               const float* base, float* out) {
  cagedeform::interpolateMoved(weights, pointCount, cageVertexCount, moved, movedCount, delta, base, out);
}

}  // extern "C"
