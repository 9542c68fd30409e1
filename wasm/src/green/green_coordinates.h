// Green coordinates of points with respect to a closed triangle cage (Lipman, Levin,
// Cohen-Or, "Green Coordinates", SIGGRAPH 2008), optimized: per point the distances to the
// cage vertices and each cage edge's line integral are computed once (shared by the edge's two
// triangles), the per-triangle integrals are closed forms with one atan2 and no division, and
// several points go through the loops together in SIMD lanes. green_reference.h is the plain
// per-triangle evaluation of the paper's Algorithm 1, kept as the test oracle.
#pragma once
#include <cstdint>

#include "common/status.h"

namespace cagedeform {

// Computes φ (one per cage vertex) and ψ (one per cage triangle) of every point, such that
//   x = Σ_c φ_c(x) v_c + Σ_t ψ_t(x) n_t                  (linear precision; Σ_c φ_c = 1)
// and a deformed cage (v'_c, triangles t with outward unit normals n'_t) moves x to
//   x' = Σ_c φ_c(x) v'_c + Σ_t ψ_t(x) s_t n'_t            (green_interpolate.h)
// with s_t the triangle's stretch factor from the paper (green_interpolate.h).
//
// @param[in] points             #P by 3 row-major positions (any sub-range of a larger set:
//                               each point is independent, so workers split by pointer+count)
// @param[in] pointCount         #P
// @param[in] cageVertices       #C by 3 row-major cage positions
// @param[in] cageVertexCount    #C
// @param[in] cageTriangles      #T by 3 0-based indices, closed cage, consistently oriented
//                               either way: n_t is the OUTWARD normal, i.e. along
//                               (p1 − p0) × (p2 − p0) when the cage's signed volume is
//                               positive and opposite otherwise (greenCageOrientation), so
//                               both orientations give the same φ and ψ
// @param[in] cageTriangleCount  #T
// @param[out] coordinates       (#C + #T) by #P float32, CAGE-ELEMENT-MAJOR, φ block then ψ
//                               block: coordinates[c * #P + p] = φ_c at point p (c < #C),
//                               coordinates[(#C + t) * #P + p] = ψ_t at point p (t < #T).
//                               φ is unitless, ψ has the unit of length.
// @return Ok; InvalidArgument (null pointer, negative count, index out of range);
//         NonFiniteInput (NaN/Inf coordinate); EmptyMesh (no usable cage triangle).
//
// Points strictly inside the cage get the paper's coordinates, computed as
//   φ_i += |e_i|/(8π A) · (t_i Ω + h Σ_k (m_i·m_k) L_k),   ψ = (Σ_k t_k L_k − h Ω) / (4π)
// per triangle (area A, outward normal n, in-plane outward edge normals m_k, edge k opposite
// corner i = k): h = n·(p_0 − x) the height of the plane over x, t_k = m_k·(edge k − x) the
// in-plane distance of x's projection to edge k, Ω the signed solid angle (Van Oosterom–
// Strackee) and L_k = ∫_{edge k} 1/|ξ − x| = ln((R_a + R_b + ℓ)/(R_a + R_b − ℓ)) — the
// double- and single-layer potentials of the paper's Γ_i and ∂G/∂n integrands, rewritten by
// the divergence theorem on the triangle's plane (the oracle test checks them against the
// paper's own GCTriInt formulas).
//
// Near faces, no clamping is needed: no term divides by h, and as x approaches a face from
// inside the values tend to their limits (Ω → 2π). Only points ON the cage are clamped:
// within kGreenMinVertexDistance of a vertex the distance is clamped, on an edge its cos²(θ/2)
// (green_cage.h); points exactly on a face get the limit from inside. Every output is finite:
// values beyond float32's range (ψ of a cage wider than ~1e38, the exterior extension of a point
// ~1e38 cage sizes away) are stored as ±FLT_MAX.
//
// Points OUTSIDE the cage (total solid angle below 2π) get the paper's extension through the
// cage triangle nearest to them (Sec. 3.3): with x = Σ_i α_i p_i + α_4 n (α_i the barycentric
// coordinates of x's projection onto that triangle's plane), φ_i += α_i and ψ += α_4, so
// linear precision and Σφ = 1 hold there as well.
//
// Degenerate triangles (mvc_cage.h's rule) are skipped and get ψ = 0; vertices no usable
// triangle references get φ = 0.
//
// rowStride: the distance in floats between one row (φ or ψ) and the next, as for
// meanValueCoordinates (0 means pointCount; otherwise ≥ pointCount, gaps left as they were).
Status greenCoordinates(const double* points, int pointCount, const double* cageVertices, int cageVertexCount,
                        const int32_t* cageTriangles, int cageTriangleCount, float* coordinates,
                        int64_t rowStride = 0);

}  // namespace cagedeform
