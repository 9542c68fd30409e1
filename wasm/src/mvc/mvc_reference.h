// Plain scalar double-precision mean value coordinates, written as the pseudo-code of Ju,
// Schaefer, Warren 2005 ("Mean value coordinates for closed triangular meshes", Fig. 4):
// per point, every triangle, arcsine and sines per triangle. It is the oracle for the tests
// and the baseline for the benchmark; meanValueCoordinates (mean_value_coordinates.h) is the
// fast kernel and takes the same arguments.
#pragma once
#include <cstdint>

#include "common/status.h"

namespace cagedeform {

// Tolerance of the paper's two angle tests (π − h < ε: on the triangle; |s_i| ≤ ε: coplanar
// outside). θ = 2 asin(l/2) is only accurate to √ε_machine ≈ 1.5e-8 near θ = π (a point on
// an edge), so a smaller ε would miss points exactly on edges.
constexpr double kMvcReferenceAngleEpsilon = 1e-7;

// Same arguments, checks, layout and special cases as meanValueCoordinates, double output:
// @param[out] weights  #C by #P, weights[c * pointCount + p]
Status meanValueCoordinatesReference(const double* points, int pointCount, const double* cageVertices,
                                     int cageVertexCount, const int32_t* cageTriangles,
                                     int cageTriangleCount, double* weights);

}  // namespace cagedeform
