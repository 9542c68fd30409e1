// Mean value coordinates of points with respect to a closed triangle cage (Ju, Schaefer,
// Warren 2005), optimized: per point the unit vectors to the cage vertices are computed once,
// each cage edge's angle once (shared by its two triangles) with a polynomial arcsine, and
// several points go through the loops together in SIMD lanes. mvc_reference.h is the plain
// loop from the paper, kept as the test oracle and benchmark baseline.
#pragma once
#include <cstdint>

#include "common/status.h"

namespace cagedeform {

// Computes the MVC weights of every point.
//
// @param[in] points             #P by 3 row-major positions (any sub-range of a larger set:
//                               each point is independent, so workers split by pointer+count)
// @param[in] pointCount         #P
// @param[in] cageVertices       #C by 3 row-major cage positions
// @param[in] cageVertexCount    #C
// @param[in] cageTriangles      #T by 3 0-based indices, closed cage, either consistent
//                               orientation (the weights do not depend on it)
// @param[in] cageTriangleCount  #T
// @param[out] weights           #C by #P float32, CAGE-VERTEX-MAJOR:
//                               weights[c * pointCount + p] is the weight of cage vertex c at
//                               point p. Each point's weights sum to 1 (normalized in double).
//                               Vertices used by no (non-degenerate) triangle get 0.
// @return Ok; InvalidArgument (null pointer, negative count, index out of range);
//         NonFiniteInput (NaN/Inf coordinate); EmptyMesh (no usable cage triangle).
//
// Special cases, with tolerances relative to the cage's bounding-box diagonal (mvc_cage.h):
// a point on a cage vertex gets weight 1 there; on a cage triangle, that triangle's 2D
// barycentric weights; in a triangle's plane but outside it, that triangle contributes
// nothing; zero-area (needle) triangles are skipped; points outside the cage get the MVC
// extension; if a point's weights would not be finite, its nearest cage vertex gets 1.
// The output never holds NaN or Inf.
//
// rowStride: the distance in floats between cage vertex c's row and the next one (row c starts
// at weights + c * rowStride; 0 means pointCount, the packed layout above; otherwise it must be
// ≥ pointCount, and the gaps are left as they were). The kernel writes each point tile to every
// row, so rows a multiple of 4 KiB apart all fall in the same cache sets: a caller that keeps
// the block in the heap pads it (web/core/cage_kernel.ts, paddedRowStride: 1.2–1.4× faster).
Status meanValueCoordinates(const double* points, int pointCount, const double* cageVertices,
                            int cageVertexCount, const int32_t* cageTriangles, int cageTriangleCount,
                            float* weights, int64_t rowStride = 0);

}  // namespace cagedeform
