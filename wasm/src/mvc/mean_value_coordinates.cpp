// Optimized MVC kernel. Per batch of L points (SIMD lanes) and normalized coordinates:
//
//   per cage vertex v:  u_v = (p_v − x)/d_v, 1/d_v
//   per cage edge (a,b): N = u_a × u_b (|N| = sin θ), S = |u_a − u_b|/2 = sin(θ/2),
//                        K = |u_a + u_b|/2 = cos(θ/2), and f = θ/(2 sin θ)
//   per triangle (0,1,2) with N_i = u_{i+1} × u_{i+2}:
//                        m = Σ_i f_i N_i                (mean vector ½ Σ θ_i n̂_i)
//                        λ_i = m·N_i / det[u_0 u_1 u_2], w_i += λ_i / d_i
//
// This is the vector form of Ju et al.'s formula (m = Σ λ_i u_i solved with the dual basis).
// Only f needs a transcendental, and it is evaluated without calling one, from z = S²:
//   θ ≤ π/3 (z ≤ 1/4, almost every edge): θ/sin θ = 1 + z Q(z), one polynomial
//            (fast_math.h), no square root, no division;
//   wider:   with x = min(S, K) ≤ 1/√2, asin(x) = x(1 + x² R(x²)) and
//            θ ≤ π/2:  θ = 2 asin(S),      θ/sin θ − 1 = S² (R(1+K) + 1) / (K (1+K))
//            θ > π/2:  θ = π − 2 asin(K),  θ/sin θ − 1 = (θ − 2SK) / (2SK).
// None of these forms cancels, so the polynomial error enters relative to θ/sin θ − 1 ≈ θ²/6
// rather than to θ; that matters because Σ_i f_i N_i cancels to O(θ²) for small (distant)
// triangles. The polynomials are accurate to about one double rounding, because next to a
// triangle's plane (outside the triangle) its three angles cancel too.
//
// Layout: the batch's per-vertex and per-edge terms sit in small arrays (L1/L2 for cages of a
// few hundred vertices); wide-angle edges are collected and redone in a second short loop;
// triangles are grouped by edge-orientation pattern so the ±1 signs are compile-time.
//
// Constants: clang writes a v128.const at each use, inside the loops, and Chromium 156's V8
// (Turboshaft) builds each one there on every iteration (a 64-bit immediate, a move into a
// vector register and a shuffle: 15 per edge in the edge loop), where Node 20's V8 hoisted
// them out; the kernel cost 1.2× Node's time in Chromium. The vertex and edge loops' constants
// are therefore values made once per call (Constants, through simd::opaqueSplat), which V8
// keeps in registers. The triangle loops keep their one or two literals: holding 1.0 there
// too made Node's register allocator spill more and saved no instruction in Chromium's code.
//
// Points closer than the tolerances to a vertex or a triangle plane, and any lane whose sum
// of weights is not finite, are redone by the scalar robust path (mvc_robust.h).
#include "mvc/mean_value_coordinates.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mvc/fast_math.h"
#include "mvc/mvc_cage.h"
#include "mvc/mvc_robust.h"
#include "mvc/simd.h"

namespace cagedeform {
namespace {

using namespace simd;

template <class V> struct VertexTerms { V ux, uy, uz, invd, w; };  // w: accumulated weight
template <class V> struct EdgeTerms { V nx, ny, nz, f; };

// The loops' constants as values the compiler cannot fold back into literals (see the top).
template <class V> struct Constants {
  V q[13], r[18];  // fastmath::kThetaOverSinQ, kAsinCoreR
  V quarter = opaqueSplat<V>(0.25), half = opaqueSplat<V>(0.5), one = opaqueSplat<V>(1.0), two = opaqueSplat<V>(2.0);
  V pi = opaqueSplat<V>(3.14159265358979323846), vertexTolerance = opaqueSplat<V>(kMvcVertexTolerance);
  Constants() {
    for (int i = 0; i < 13; ++i) q[i] = opaqueSplat<V>(fastmath::kThetaOverSinQ[i]);
    for (int i = 0; i < 18; ++i) r[i] = opaqueSplat<V>(fastmath::kAsinCoreR[i]);
  }
};

template <class V>
class Kernel {
 public:
  static constexpr int L = Traits<V>::lanes;
  using M = typename Traits<V>::Mask;

  explicit Kernel(const MvcCage& cage)
      : cage_(cage), constants_(), vertices_(cage.vertexIds.size()), edges_(cage.edgeA.size()), edgeRefs_(cage.edgeA.size()),
        triangleRefs_(cage.triangles.size()), wideEdges_(cage.edgeA.size() + 1), robust_(cage.vertexIds.size()) {
    // Direct references instead of indices: the loops then do no index arithmetic.
    for (size_t e = 0; e < edgeRefs_.size(); ++e) edgeRefs_[e] = {&vertices_[cage.edgeA[e]], &vertices_[cage.edgeB[e]]};
    for (size_t t = 0; t < triangleRefs_.size(); ++t) {
      const MvcTriangle& tri = cage.triangles[t];
      triangleRefs_[t] = {{&vertices_[tri.v[0]], &vertices_[tri.v[1]], &vertices_[tri.v[2]]},
                          {&edges_[tri.e[0]], &edges_[tri.e[1]], &edges_[tri.e[2]]},
                          tri.planeTol};
    }
  }

  // Points [first, first + L) (clamped to the range), written to weights[c * stride + p].
  void run(const double* points, int pointCount, int first, float* weights, size_t stride) {
    const int count = std::min(L, pointCount - first);
    V px, py, pz;
    loadNormalizedLanes(cage_, points, pointCount, first, px, py, pz);
    const M bad = evaluate(px, py, pz);

    const int n = static_cast<int>(vertices_.size());
    V total = splat<V>(0.0), magnitude = splat<V>(0.0);
    for (const VertexTerms<V>& v : vertices_) total += v.w, magnitude += abs(v.w);
    const V inverse = 1.0 / total;
    // Comparisons are false for NaN, so non-finite lanes fail too.
    const M ok = ~bad & (M)(abs(total) > 0.0) & (M)(magnitude * abs(inverse) < kMvcMaxWeightMagnitude);
    bool all = count == L;
    for (int l = 0; l < L; ++l) all = all && ok[l];
    if (all) {
      for (int v = 0; v < n; ++v)
        storeFloats(weights + static_cast<size_t>(cage_.vertexIds[v]) * stride + first, vertices_[v].w * inverse);
      return;
    }
    for (int l = 0; l < count; ++l) {
      const int p = first + l;
      if (ok[l]) {
        for (int v = 0; v < n; ++v)
          weights[static_cast<size_t>(cage_.vertexIds[v]) * stride + p] =
              static_cast<float>(vertices_[v].w[l] * inverse[l]);
      } else {
        robustMeanValueWeights(cage_, points + 3 * p, robust_.data());
        for (int v = 0; v < n; ++v)
          weights[static_cast<size_t>(cage_.vertexIds[v]) * stride + p] = static_cast<float>(robust_[v]);
      }
    }
  }

 private:
  struct EdgeRefs { const VertexTerms<V>*a, *b; };
  struct TriangleRefs {
    VertexTerms<V>* u[3];
    const EdgeTerms<V>* e[3];
    double planeTol;
  };

  // Fills the vertices' w with the unnormalized weights; returns lanes that need the robust path.
  M evaluate(V px, V py, V pz) {
    M bad = {};
    const Constants<V>& k = constants_;
    const int n = static_cast<int>(vertices_.size());
    for (int v = 0; v < n; ++v) {
      const V ex = cage_.x[v] - px, ey = cage_.y[v] - py, ez = cage_.z[v] - pz;
      const V d = sqrt(ex * ex + ey * ey + ez * ez);
      const V invd = k.one / d;
      bad |= (M)(d < k.vertexTolerance);
      vertices_[v] = {ex * invd, ey * invd, ez * invd, invd, splat<V>(0.0)};
    }

    const int edgeCount = static_cast<int>(edges_.size());
    int wideCount = 0;
    for (int e = 0; e < edgeCount; ++e) {
      const VertexTerms<V>& a = *edgeRefs_[e].a;
      const VertexTerms<V>& b = *edgeRefs_[e].b;
      const V dx = a.ux - b.ux, dy = a.uy - b.uy, dz = a.uz - b.uz;
      const V z = k.quarter * (dx * dx + dy * dy + dz * dz);  // sin²(θ/2)
      const V f = k.half + k.half * z * fastmath::thetaOverSinQ(z, k.q);
      edges_[e] = {a.uy * b.uz - a.uz * b.uy, a.uz * b.ux - a.ux * b.uz, a.ux * b.uy - a.uy * b.ux, f};
      // θ > π/3 in some lane: only edges close to the point (a few %), redone below. A
      // branch-free append keeps this loop short and free of the wide path's registers.
      wideEdges_[wideCount] = e;
      wideCount += any((M)(z > k.quarter));
    }
    for (int i = 0; i < wideCount; ++i) {
      const int e = wideEdges_[i];
      const VertexTerms<V>& a = *edgeRefs_[e].a;
      const VertexTerms<V>& b = *edgeRefs_[e].b;
      const V dx = a.ux - b.ux, dy = a.uy - b.uy, dz = a.uz - b.uz;
      const V z = k.quarter * (dx * dx + dy * dy + dz * dz);
      edges_[e].f = select((M)(z > k.quarter), wideAngleF(a, b, z), edges_[e].f);
    }

    triangles<0>(bad), triangles<1>(bad), triangles<2>(bad), triangles<3>(bad);
    triangles<4>(bad), triangles<5>(bad), triangles<6>(bad), triangles<7>(bad);
    return bad;
  }

  // Triangles whose edges e[i] are stored reversed where bit i of Pattern is set: N_i is
  // ±(stored N), so m = Σ ±f_i N_i and λ_i = ±m·N_i / (±u_0·N_0), signs known at compile time.
  template <int Pattern>
  void triangles(M& bad) {
    constexpr double s0 = Pattern & 1 ? -1.0 : 1.0, s1 = Pattern & 2 ? -1.0 : 1.0, s2 = Pattern & 4 ? -1.0 : 1.0;
    const TriangleRefs* begin = triangleRefs_.data() + cage_.patternStart[Pattern];
    const TriangleRefs* end = triangleRefs_.data() + cage_.patternStart[Pattern + 1];
    for (const TriangleRefs* t = begin; t != end; ++t) {
      VertexTerms<V>& u0 = *t->u[0];
      VertexTerms<V>& u1 = *t->u[1];
      VertexTerms<V>& u2 = *t->u[2];
      const EdgeTerms<V>& e0 = *t->e[0];
      const EdgeTerms<V>& e1 = *t->e[1];
      const EdgeTerms<V>& e2 = *t->e[2];
      // The compiler folds the ±1 factors into additions and subtractions.
      const V f0 = s0 * e0.f, f1 = s1 * e1.f, f2 = s2 * e2.f;
      const V mx = f0 * e0.nx + f1 * e1.nx + f2 * e2.nx;
      const V my = f0 * e0.ny + f1 * e1.ny + f2 * e2.ny;
      const V mz = f0 * e0.nz + f1 * e1.nz + f2 * e2.nz;
      // s0 · det[u0 u1 u2]; |det| d0 d1 d2 / (2 area) is the distance to the triangle's plane.
      const V det = u0.ux * e0.nx + u0.uy * e0.ny + u0.uz * e0.nz;
      bad |= (M)(abs(det) < t->planeTol * (u0.invd * u1.invd * u2.invd));
      const V inverse = s0 / det;
      u0.w += (mx * e0.nx + my * e0.ny + mz * e0.nz) * (s0 * inverse) * u0.invd;
      u1.w += (mx * e1.nx + my * e1.ny + mz * e1.nz) * (s1 * inverse) * u1.invd;
      u2.w += (mx * e2.nx + my * e2.ny + mz * e2.nz) * (s2 * inverse) * u2.invd;
    }
  }

  // θ/(2 sin θ) for any θ in [0, π] from z = sin²(θ/2) = S²; K = cos(θ/2) comes from
  // |u_a + u_b| so that it stays accurate as θ → π.
  V wideAngleF(const VertexTerms<V>& a, const VertexTerms<V>& b, V z) const {
    const Constants<V>& c = constants_;
    const V sx = a.ux + b.ux, sy = a.uy + b.uy, sz = a.uz + b.uz;
    const V s = sqrt(z);
    const V k = c.half * sqrt(sx * sx + sy * sy + sz * sz);
    const M acute = (M)(s <= k);
    const V x = min(s, k);
    const V x2 = x * x;
    const V r = fastmath::asinCoreR(x2, c.r);
    const V onePlusK = c.one + k;
    const V sinTheta = c.two * s * k;
    const V obtuseTheta = c.pi - c.two * (x + x * x2 * r);
    const V numerator = select(acute, x2 * (r * onePlusK + c.one), obtuseTheta - sinTheta);
    const V denominator = select(acute, k * onePlusK, sinTheta);
    return c.half * (numerator + denominator) / denominator;
  }

  const MvcCage& cage_;
  const Constants<V> constants_;
  std::vector<VertexTerms<V>> vertices_;
  std::vector<EdgeTerms<V>> edges_;
  std::vector<EdgeRefs> edgeRefs_;
  std::vector<TriangleRefs> triangleRefs_;
  std::vector<int32_t> wideEdges_;  // edges with θ > π/3 in some lane (one spare slot)
  std::vector<double> robust_;
};

// Two lanes (one f64x2 / v128 per operation) are fastest in wasm and with SSE2; with AVX the
// four-lane type maps to single 256-bit instructions. CD_MVC_BATCH overrides (experiments).
#ifndef CD_MVC_BATCH
#if defined(__AVX__)
#define CD_MVC_BATCH f64x4
#else
#define CD_MVC_BATCH f64x2
#endif
#endif
using Batch = CD_MVC_BATCH;

}  // namespace

Status meanValueCoordinates(const double* points, int pointCount, const double* cageVertices,
                            int cageVertexCount, const int32_t* cageTriangles, int cageTriangleCount,
                            float* weights, int64_t rowStride) {
  Status status = validateMvcArguments(points, pointCount, cageVertices, cageVertexCount, cageTriangles,
                                       cageTriangleCount, weights);
  if (status != Status::Ok) return status;
  if (rowStride != 0 && rowStride < pointCount) return Status::InvalidArgument;
  const size_t stride = static_cast<size_t>(rowStride != 0 ? rowStride : pointCount);
  MvcCage cage;
  status = prepareMvcCage(cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, cage);
  if (status != Status::Ok || pointCount == 0) return status;

  // Rows of vertices that no usable triangle references stay 0.
  std::vector<char> used(cageVertexCount, 0);
  for (int32_t id : cage.vertexIds) used[id] = 1;
  for (int c = 0; c < cageVertexCount; ++c)
    if (!used[c]) std::fill(weights + c * stride, weights + c * stride + pointCount, 0.0f);

  Kernel<Batch> kernel(cage);
  for (int first = 0; first < pointCount; first += Kernel<Batch>::L) kernel.run(points, pointCount, first, weights, stride);
  return Status::Ok;
}

}  // namespace cagedeform
