// Scalar double-precision MVC for single points that the SIMD kernel flags: points on or very
// near a cage vertex, triangle or triangle plane, and anything that came out non-finite.
// Same vector form as the fast kernel (mean vector m = Σ_e θ_e/(2 sin θ_e) · u_a × u_b, then
// λ_i = m·(u_j × u_k) / det[u_0 u_1 u_2]), but with exact atan2 angles and explicit cases:
//   - within kMvcVertexTolerance of a cage vertex: weight 1 there;
//   - within kMvcPlaneTolerance of a triangle (its plane, inside or on its edges):
//     2D barycentric weights of that triangle;
//   - within kMvcPlaneTolerance of a triangle's plane but outside it: that triangle is skipped;
//   - a result that is not finite (e.g. a point so far away that every weight underflows):
//     the nearest cage vertex gets weight 1.
#pragma once

#include "mvc/mvc_cage.h"

namespace cagedeform {

// @param[in] cage   prepared cage (mvc_cage.h)
// @param[in] point  3 doubles, in the caller's (not normalized) coordinates
// @param[out] w     cage.vertexIds.size() doubles: weights of the local vertices, summing to 1
void robustMeanValueWeights(const MvcCage& cage, const double* point, double* w);

// Index (local) of the cage vertex nearest to `point` (caller's coordinates), overflow-safe.
int nearestCageVertex(const MvcCage& cage, const double* point);

}  // namespace cagedeform
