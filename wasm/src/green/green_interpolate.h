// Per-frame deformation with Green coordinates (green_coordinates.h): the φ block goes
// through the MVC interpolation kernels (mvc/interpolate.h: Σ_c φ_c v'_c is the same product),
// and the ψ block through addFaceColumns below with one vector per cage face, recomputed from
// the current cage each frame by greenFaceVectors. Both are allocation-free; arguments are
// trusted (the C ABI passes them straight through): non-null unless stated, counts ≥ 0,
// indices in range.
//
// The stretch factor (Lipman et al. 2008, Sec. 4.2, for triangles): with u = p1 − p0,
// v = p2 − p0 the rest edge vectors of face t and u', v' the deformed ones,
//   s_t = sqrt(|u'|² |v|² − 2 (u'·v')(u·v) + |v'|² |u|²) / (sqrt(8) · area_t)
// — 1 for a rigid motion, k for a uniform scale by k; it is the root mean square of the
// singular values of the linear map taking the rest face to the deformed one.
// n'_t is the deformed face's unit normal, oriented outward by the rest cage's orientation
// (greenCageOrientation), as ψ_t expects.
#pragma once
#include <cstdint>

namespace cagedeform {

// out[k] = s_t n'_t(cage) − (reference ? s_t n'_t(reference) : 0) for t = faces[k] (or t = k
// when faces is null). With reference = restCage this is s_t n'_t − n_t, the displacement form
// x' = x + Σ φ_c (v'_c − v_c) + Σ ψ_t (s_t n'_t − n_t); with reference = the cage of a drag's
// start it is the change since then. Faces degenerate in the rest cage (or the deformed
// one) give 0 — their ψ is 0 anyway.
// @param[in] restCage     #C by 3 double, the cage the coordinates were computed for
// @param[in] cage         #C by 3 double, the current cage
// @param[in] reference    #C by 3 double or null
// @param[in] triangles    #T by 3 indices, as given to greenCoordinates
// @param[in] orientation  greenCageOrientation(restCage, triangles, #T)
// @param[in] faces        #K face indices, or null for all #T (then #K = faceCount = #T)
// @param[in] faceCount    #K
// @param[out] out         #K by 3 double
void greenFaceVectors(const double* restCage, const double* cage, const double* reference, const int32_t* triangles,
                      int orientation, const int32_t* faces, int faceCount, double* out);

// out[p] += Σ_k psi[faces[k]][p] · vectors[k] for every point: the ψ pass. Float32 SIMD, in
// blocks of points whose accumulators stay in L1 while the ψ rows stream through.
// @param[in] psi         #T by #P float32, psi[t * #P + p] (the ψ block of greenCoordinates)
// @param[in] pointCount  #P
// @param[in] faces       #K face indices, or null for 0..#K−1
// @param[in] faceCount   #K
// @param[in] vectors     #K by 3 double (greenFaceVectors' output)
// @param[in,out] out     #P by 3 float32, interleaved xyz
void addFaceColumns(const float* psi, int pointCount, const int32_t* faces, int faceCount, const double* vectors,
                    float* out);

// addFaceColumns on a compact ψ block: psi16 holds ψ / psiScale as the 16-bit codes of
// mvc/float16_weights.h (relative error ≤ 2^-11, magnitudes 2^-25 … 127.9 of psiScale), half
// the bytes of float32 for the pass that streams them. psiScale: a power of two near the cage's
// size (ψ has units of length; |ψ_t| of a point inside is below the cage's diagonal).
void addFaceColumns16(const uint16_t* psi16, double psiScale, int pointCount, const int32_t* faces, int faceCount,
                      const double* vectors, float* out);

}  // namespace cagedeform
