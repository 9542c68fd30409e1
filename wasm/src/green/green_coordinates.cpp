// Optimized Green coordinates kernel. Per batch of L points (SIMD lanes), in coordinates
// normalized to the cage's bounding box:
//
//   per cage vertex v:   R_v = |p_v − x| (clamped), 1/R_v, u_v = (p_v − x)/R_v
//   per cage edge (a,b): K² = |u_a + u_b|²/4 = cos²(θ/2), and with S = R_a + R_b,
//                        L = ln((S + ℓ)/(S − ℓ)) = ln((S + ℓ)² / (4 R_a R_b K²))
//                        (S² − ℓ² = 4 R_a R_b K²: no cancellation as x nears the edge)
//   per triangle:        h = n·p_0 − n·x, t_k = m_k·(edge k) − m_k·x,
//                        Ω = 2 atan2(A h / (R_0 R_1 R_2), K²_0 + K²_1 + K²_2 − 1)
//                        then φ_i and ψ as in green_coordinates.h.
//
// The loops carry Ω/2 and L/2 (what atan2 and atanh give), with the factors 2 folded into the
// triangle constants (a_i = |e_i|/(4π A)) and ψ's 1/(2π): two multiplications fewer per edge
// and triangle.
//
// The tan(Ω/2) form is Van Oosterom and Strackee's det / (R_0R_1R_2 + Σ (v_a·v_b) R_c) with
// det = 2 A h and v_a·v_b = R_a R_b (2K² − 1). Only L and Ω need transcendentals; both come
// from green_fast_math.h. Lanes whose total solid angle says "outside" are finished by the
// scalar exterior extension; a lane with a non-finite value (none is known) falls back to
// φ = 1 at its nearest cage vertex.
#include "green/green_coordinates.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include "green/green_cage.h"
#include "green/green_fast_math.h"
#include "mvc/mvc_cage.h"
#include "mvc/simd.h"

namespace cagedeform {
namespace {

using namespace simd;

// Values beyond float32's range stored as ±FLT_MAX (the exterior extension of a point 1e300
// away, ψ of a cage 1e300 wide): finite, as promised.
inline float saturate(double x) { return static_cast<float>(std::clamp(x, -double(FLT_MAX), double(FLT_MAX))); }
template <class V> inline V saturate(V x) {
  using M = typename Traits<V>::Mask;
  const V top = V{} + double(FLT_MAX);
  x = select((M)(x > top), top, x);
  return select((M)(x < -top), -top, x);
}

template <class V> struct VertexTerms { V ux, uy, uz, r, invr, w; };  // w: accumulated φ
template <class V> struct EdgeTerms { V k2, l; };  // l: L/2

template <class V>
class Kernel {
 public:
  static constexpr int L = Traits<V>::lanes;
  using M = typename Traits<V>::Mask;

  explicit Kernel(const GreenCage& cage)
      : cage_(cage), vertices_(cage.vertexIds.size()), edges_(cage.edgeA.size()), psi_(cage.triangles.size()),
        edgeRefs_(cage.edgeA.size()), triangleRefs_(cage.triangles.size()) {
    // Direct references instead of indices: the loops then do no index arithmetic.
    for (size_t e = 0; e < edgeRefs_.size(); ++e)
      edgeRefs_[e] = {&vertices_[cage.edgeA[e]], &vertices_[cage.edgeB[e]], &edges_[e], cage.edgeLength[e]};
    for (size_t i = 0; i < triangleRefs_.size(); ++i) {
      const GreenTriangle& t = cage.triangles[i];
      triangleRefs_[i] = {{&vertices_[t.v[0]], &vertices_[t.v[1]], &vertices_[t.v[2]]},
                          {&edges_[t.e[0]], &edges_[t.e[1]], &edges_[t.e[2]]},
                          &t,
                          &psi_[i]};
    }
  }

  // Points [first, first + L) (clamped to the range), written to coordinates as documented.
  void run(const double* points, int pointCount, int first, float* coordinates, size_t stride) {
    const int count = std::min(L, pointCount - first);
    V px, py, pz;
    loadNormalizedLanes(cage_, points, pointCount, first, px, py, pz);
    const V halfSolidAngle = evaluate(px, py, pz);

    const int n = static_cast<int>(vertices_.size());
    const size_t psiBase = static_cast<size_t>(cage_.originalVertexCount) * stride;
    // Inside: total solid angle 4π (the sum of Ω/2 is 2π); outside 0. Comparisons are false for NaN.
    const M inside = (M)(halfSolidAngle > M_PI) & (M)(halfSolidAngle < 3.0 * M_PI);
    bool all = count == L;
    for (int l = 0; l < L; ++l) all = all && inside[l];
    if (all) {
      for (int v = 0; v < n; ++v) storeFloats(coordinates + cage_.vertexIds[v] * stride + first, vertices_[v].w);
      // ψ has the unit of length: only for cages wider than float32's range can it leave it.
      float* psiRows = coordinates + psiBase + first;
      if (cage_.diagonal > 1e30) {
        for (size_t t = 0; t < psi_.size(); ++t)
          storeFloats(psiRows + cage_.triangles[t].face * stride, saturate(psi_[t] * cage_.diagonal));
      } else {
        for (size_t t = 0; t < psi_.size(); ++t)
          storeFloats(psiRows + cage_.triangles[t].face * stride, psi_[t] * cage_.diagonal);
      }
      return;
    }
    for (int l = 0; l < count; ++l) {
      const double x[3] = {px[l], py[l], pz[l]};
      if (!inside[l]) finishOutside(x, l, std::isfinite(halfSolidAngle[l]));
      const size_t p = static_cast<size_t>(first + l);
      for (int v = 0; v < n; ++v) coordinates[cage_.vertexIds[v] * stride + p] = saturate(vertices_[v].w[l]);
      for (size_t t = 0; t < psi_.size(); ++t)
        coordinates[psiBase + cage_.triangles[t].face * stride + p] = saturate(psi_[t][l] * cage_.diagonal);
    }
  }

 private:
  // Fills φ (vertices_.w) and ψ (psi_, normalized units); returns the total solid angle / 2.
  V evaluate(V px, V py, V pz) {
    const int n = static_cast<int>(vertices_.size());
    for (int v = 0; v < n; ++v) {
      const V ex = cage_.x[v] - px, ey = cage_.y[v] - py, ez = cage_.z[v] - pz;
      V r = sqrt(ex * ex + ey * ey + ez * ez);
      r = select((M)(r > kGreenMinVertexDistance), r, V{} + kGreenMinVertexDistance);
      const V invr = 1.0 / r;
      vertices_[v] = {ex * invr, ey * invr, ez * invr, r, invr, V{}};
    }
    for (const EdgeRef& edge : edgeRefs_) {
      const VertexTerms<V>& a = *edge.a;
      const VertexTerms<V>& b = *edge.b;
      const double length = edge.length;
      const V w = length / (a.r + b.r);  // sin of the edge's half-angle bound: < 1
      if (!any((M)(w > greenmath::kAtanhSeriesLimit))) {
        // Far edge (most of them): L/2 = atanh(ℓ / S) by a polynomial, and cos²(θ/2) from the
        // dot product, which cannot cancel here (θ ≤ 2 asin(w) ≤ 60°, cos²(θ/2) ≥ 3/4).
        const V dot = a.ux * b.ux + a.uy * b.uy + a.uz * b.uz;
        *edge.out = {0.5 + 0.5 * dot, greenmath::atanhSmall(w)};
        continue;
      }
      if (!any((M)(w > greenmath::kAtanhShiftedLimit))) {
        // Nearer: cos²(θ/2) ≥ 1 − w² = 0.19, so the dot product loses at most 2 bits here.
        const V dot = a.ux * b.ux + a.uy * b.uy + a.uz * b.uz;
        *edge.out = {0.5 + 0.5 * dot, greenmath::atanhShifted<V, M>(w)};
        continue;
      }
      const V sx = a.ux + b.ux, sy = a.uy + b.uy, sz = a.uz + b.uz;
      V k2 = 0.25 * (sx * sx + sy * sy + sz * sz);
      k2 = select((M)(k2 > kGreenMinEdgeCos2), k2, V{} + kGreenMinEdgeCos2);
      const V plus = a.r + b.r + length;
      *edge.out = {k2, greenmath::halfLogRatio<V, M>(plus * plus, 4.0 * a.r * b.r * k2)};
    }
    V total{};
    for (const TriangleRef& ref : triangleRefs_) {
      const GreenTriangle& t = *ref.t;
      VertexTerms<V>& v0 = *ref.v[0];
      VertexTerms<V>& v1 = *ref.v[1];
      VertexTerms<V>& v2 = *ref.v[2];
      const EdgeTerms<V>& e0 = *ref.e[0];
      const EdgeTerms<V>& e1 = *ref.e[1];
      const EdgeTerms<V>& e2 = *ref.e[2];
      const V h = t.nOffset - (t.n[0] * px + t.n[1] * py + t.n[2] * pz);
      const V t0 = t.mOffset[0] - (t.m[0][0] * px + t.m[0][1] * py + t.m[0][2] * pz);
      const V t1 = t.mOffset[1] - (t.m[1][0] * px + t.m[1][1] * py + t.m[1][2] * pz);
      const V t2 = t.t2Base - t.t2From0 * t0 - t.t2From1 * t1;
      const V y = t.area * h * (v0.invr * v1.invr * v2.invr), x = e0.k2 + e1.k2 + e2.k2 - 1.0;
      // A small solid angle seen from outside its cone (almost every triangle): atan(y / x).
      // One comparison (false for x ≤ 0, for 0/0 and for NaN): combining two masks makes
      // clang narrow and re-widen them with i64x2 shifts, which V8 emulates.
      const M narrow = (M)(abs(y) < 0.41421356237309503 * x);
      const V omega = any(~narrow) ? greenmath::atan2<V, M>(y, x) : greenmath::atanSmall(y / x);  // Ω/2
      total += omega;
      const V share0 = t.a[0] * (t0 * omega + h * (e0.l + t.mm[0] * e1.l + t.mm[2] * e2.l));
      const V share1 = t.a[1] * (t1 * omega + h * (e1.l + t.mm[1] * e2.l + t.mm[0] * e0.l));
      v0.w += share0;
      v1.w += share1;
      // The three shares sum to Ω/(4π) (Σ_i |e_i| t_i = 2A, Σ_i |e_i| m_i = 0), so corner 2's
      // follows from the other two: five operations instead of ten.
      v2.w += omega * (0.5 / M_PI) - share0 - share1;
      *ref.psi = (t0 * e0.l + t1 * e1.l + t2 * e2.l - h * omega) * (0.5 / M_PI);
    }
    return total;
  }

  // Lane l is outside the cage (or, when !finite, broken): the exterior extension through
  // the nearest triangle, or φ = 1 at the nearest vertex.
  void finishOutside(const double* x, int l, bool finite) {
    const int n = static_cast<int>(vertices_.size());
    if (!finite) {
      int nearest = 0;
      for (int v = 0; v < n; ++v) {
        if (vertices_[v].r[l] < vertices_[nearest].r[l]) nearest = v;
      }
      for (int v = 0; v < n; ++v) vertices_[v].w[l] = v == nearest ? 1.0 : 0.0;
      for (V& psi : psi_) psi[l] = 0.0;
      return;
    }
    size_t nearest = 0;
    double best = INFINITY;
    for (size_t i = 0; i < cage_.triangles.size(); ++i) {
      const double d2 = greenTriangleDistance2(cage_, cage_.triangles[i], x);
      if (d2 < best) best = d2, nearest = i;
    }
    const GreenTriangle& t = cage_.triangles[nearest];
    const double h = t.nOffset - (t.n[0] * x[0] + t.n[1] * x[1] + t.n[2] * x[2]);
    double ti[3];
    for (int i = 0; i < 2; ++i) ti[i] = t.mOffset[i] - (t.m[i][0] * x[0] + t.m[i][1] * x[1] + t.m[i][2] * x[2]);
    ti[2] = t.t2Base - t.t2From0 * ti[0] - t.t2From1 * ti[1];
    for (int i = 0; i < 3; ++i) vertices_[t.v[i]].w[l] += 2.0 * M_PI * t.a[i] * ti[i];  // t_i |e_i| / (2A): barycentric
    psi_[nearest][l] -= h;  // x = projection − h n
  }

  struct EdgeRef {
    const VertexTerms<V>*a, *b;
    EdgeTerms<V>* out;
    double length;
  };
  struct TriangleRef {
    VertexTerms<V>* v[3];
    const EdgeTerms<V>* e[3];
    const GreenTriangle* t;
    V* psi;
  };

  const GreenCage& cage_;
  std::vector<VertexTerms<V>> vertices_;
  std::vector<EdgeTerms<V>> edges_;
  std::vector<V> psi_;
  std::vector<EdgeRef> edgeRefs_;
  std::vector<TriangleRef> triangleRefs_;
};

// Four lanes with AVX and in wasm (there as two v128 halves: the longer per-lane chains —
// atan, log, divisions — gain from the extra independent work, about 5% in bench/mvc_wasm),
// two with SSE2. CD_GREEN_BATCH overrides.
#ifndef CD_GREEN_BATCH
#if defined(__AVX__) || defined(__wasm_simd128__)
#define CD_GREEN_BATCH f64x4
#else
#define CD_GREEN_BATCH f64x2
#endif
#endif
using Batch = CD_GREEN_BATCH;

}  // namespace

Status greenCoordinates(const double* points, int pointCount, const double* cageVertices, int cageVertexCount,
                        const int32_t* cageTriangles, int cageTriangleCount, float* coordinates,
                        int64_t rowStride) {
  Status status = validateMvcArguments(points, pointCount, cageVertices, cageVertexCount, cageTriangles,
                                       cageTriangleCount, coordinates);
  if (status != Status::Ok) return status;
  if (rowStride != 0 && rowStride < pointCount) return Status::InvalidArgument;
  GreenCage cage;
  status = prepareGreenCage(cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, cage);
  if (status != Status::Ok || pointCount == 0) return status;

  // Rows nothing writes (unused vertices, degenerate triangles) are 0.
  const size_t stride = static_cast<size_t>(rowStride != 0 ? rowStride : pointCount);
  std::vector<char> written(static_cast<size_t>(cageVertexCount) + cageTriangleCount, 0);
  for (int32_t id : cage.vertexIds) written[id] = 1;
  for (const GreenTriangle& t : cage.triangles) written[cageVertexCount + t.face] = 1;
  for (size_t row = 0; row < written.size(); ++row)
    if (!written[row]) std::fill(coordinates + row * stride, coordinates + row * stride + pointCount, 0.0f);

  Kernel<Batch> kernel(cage);
  for (int first = 0; first < pointCount; first += Kernel<Batch>::L) kernel.run(points, pointCount, first, coordinates, stride);
  return Status::Ok;
}

}  // namespace cagedeform
