// Plain scalar double-precision Green coordinates, written as Algorithm 1 of Lipman, Levin,
// Cohen-Or 2008 ("Green Coordinates", the 3D pseudo-code with its GCTriInt function): per
// point, every triangle, acos/atan/log per sub-triangle. It is the oracle for the tests (it
// shares no formula with the optimized kernel, green_coordinates.h) and the benchmark
// baseline. For points strictly inside the cage only: outside it returns the raw integrals
// (Σφ = 0), without the exterior extension.
#pragma once
#include <cstdint>

#include "common/status.h"

namespace cagedeform {

// Same arguments, checks, layout and orientation rule as greenCoordinates, double output:
// @param[out] coordinates  (#C + #T) by #P: φ rows then ψ rows, coordinates[row * #P + p]
Status greenCoordinatesReference(const double* points, int pointCount, const double* cageVertices,
                                 int cageVertexCount, const int32_t* cageTriangles, int cageTriangleCount,
                                 double* coordinates);

}  // namespace cagedeform
