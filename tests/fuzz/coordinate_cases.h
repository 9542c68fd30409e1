// Decoding shared by the coordinate fuzz targets (mvc_fuzz, green_fuzz): a cage and points
// from the fuzzer's bytes, in the layout described at the top of mvc_fuzz.cpp, and the status
// the arguments call for.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/status.h"
#include "fuzz_input.h"

namespace cagedeform::fuzz {

const double kOctahedron[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const int32_t kOctahedronFaces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                        {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
const double kBox[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const int32_t kBoxFaces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                  {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

struct Cage {
  std::vector<double> V;
  std::vector<int32_t> F;
  bool closedStar = false;  // closed, star-shaped about the origin, no duplicate faces
};

// A unit-ish polytope scaled to 8, every vertex moved by at most 1/4 of that per axis in the
// lattice encodings: it stays star-shaped about the origin, so it has an inside.
template <int NV, int NF>
inline Cage jittered(FuzzInput& in, const double (&V)[NV][3], const int32_t (&F)[NF][3], int encoding, double scale) {
  Cage cage;
  for (int v = 0; v < NV; ++v)
    for (int k = 0; k < 3; ++k) {
      const double jitter = encoding == 0 ? in.rawDouble() : static_cast<int8_t>(in.byte()) / 64.0;
      cage.V.push_back((8.0 * V[v][k] + jitter) * (encoding == 2 ? scale : 1.0));
    }
  for (const auto& f : F) cage.F.insert(cage.F.end(), f, f + 3);
  cage.closedStar = encoding != 0;
  // Extra triangles: duplicates of a face (the cage is then no longer a 2-manifold), or
  // degenerate ones with a repeated corner (which the kernel must skip).
  const int extra = in.byte() % 4;
  for (int e = 0; e < extra; ++e) {
    const uint8_t kind = in.byte();
    const int f = in.byte() % NF;
    if (kind % 2 == 0) {
      cage.F.insert(cage.F.end(), F[f], F[f] + 3);
      cage.closedStar = false;
    } else {
      const int32_t a = F[f][0], b = F[f][1];
      const int32_t tri[3] = {a, a, b};
      cage.F.insert(cage.F.end(), tri, tri + 3);
    }
  }
  return cage;
}

inline Cage soup(FuzzInput& in, int encoding, bool rawIndices, double scale) {
  Cage cage;
  const int nV = in.byte() % 25, nT = in.byte() % 49;
  for (int i = 0; i < 3 * nV; ++i) cage.V.push_back(in.coordinate(encoding, scale));
  for (int i = 0; i < 3 * nT; ++i) cage.F.push_back(in.index(rawIndices ? 0 : 1, nV));
  return cage;
}

// Appends one point; returns false for a far-away one (linear precision is then out of reach
// of double arithmetic: the exterior weights cancel to O(1/distance³)).
inline bool point(FuzzInput& in, const Cage& cage, int encoding, double scale, std::vector<double>& P) {
  const int nV = static_cast<int>(cage.V.size() / 3), nT = static_cast<int>(cage.F.size() / 3);
  const uint8_t selector = in.byte() % 6;
  double p[3];
  auto vertex = [&](int32_t v, int k) { return v >= 0 && v < nV ? cage.V[3 * v + k] : 0.0; };
  if (selector == 0 || nV == 0 || nT == 0) {
    for (double& x : p) x = in.coordinate(encoding, scale);
  } else if (selector == 1) {
    const int v = in.byte() % nV;
    for (int k = 0; k < 3; ++k) p[k] = vertex(v, k);
  } else if (selector == 5) {
    // Far away: a vertex position times 10^(1..20).
    const int v = in.byte() % nV;
    const double far = std::pow(10.0, 1 + in.byte() % 20);
    for (int k = 0; k < 3; ++k) p[k] = vertex(v, k) * far;
  } else {
    const int t = in.byte() % nT;
    const int32_t* f = &cage.F[3 * t];
    double u, w;
    if (selector == 2) {  // on the edge (f0, f1)
      u = in.byte() / 255.0;
      w = 0;
    } else if (selector == 3) {  // on the face
      u = in.byte() / 255.0;
      w = (1 - u) * (in.byte() / 255.0);
    } else {  // in the face's plane, inside or outside it
      u = static_cast<int8_t>(in.byte()) / 32.0;
      w = static_cast<int8_t>(in.byte()) / 32.0;
    }
    for (int k = 0; k < 3; ++k) {
      const double a = vertex(f[0], k);
      p[k] = a + u * (vertex(f[1], k) - a) + w * (vertex(f[2], k) - a);
    }
  }
  P.insert(P.end(), p, p + 3);
  return selector != 5 || nV == 0 || nT == 0;
}

inline cagedeform::Status expectedStatus(const Cage& cage, const std::vector<double>& P) {
  const int nV = static_cast<int>(cage.V.size() / 3);
  for (int32_t i : cage.F)
    if (i < 0 || i >= nV) return Status::InvalidArgument;
  for (double x : cage.V)
    if (!std::isfinite(x)) return Status::NonFiniteInput;
  for (double x : P)
    if (!std::isfinite(x)) return Status::NonFiniteInput;
  if (cage.F.empty()) return Status::EmptyMesh;
  return Status::Ok;
}

inline double diagonalOf(const std::vector<double>& V) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < V.size(); ++i) lo[i % 3] = std::min(lo[i % 3], V[i]), hi[i % 3] = std::max(hi[i % 3], V[i]);
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

// CD_FUZZ_DUMP=1 ./mvc_fuzz crash-file prints the decoded case (for bug reports).
inline void dump(const Cage& cage, const std::vector<double>& P) {
  std::fprintf(stderr, "cage vertices:\n");
  for (size_t i = 0; i < cage.V.size(); i += 3)
    std::fprintf(stderr, "  %.17g, %.17g, %.17g,\n", cage.V[i], cage.V[i + 1], cage.V[i + 2]);
  std::fprintf(stderr, "cage triangles:\n");
  for (size_t i = 0; i + 2 < cage.F.size(); i += 3)
    std::fprintf(stderr, "  %d, %d, %d,\n", cage.F[i], cage.F[i + 1], cage.F[i + 2]);
  std::fprintf(stderr, "points:\n");
  for (size_t i = 0; i < P.size(); i += 3) std::fprintf(stderr, "  %.17g, %.17g, %.17g,\n", P[i], P[i + 1], P[i + 2]);
}


// The checks every kernel's status must pass: in range; the one the arguments call for
// (InvalidArgument for a bad index before NonFiniteInput before EmptyMesh); for valid
// arguments Ok, EmptyMesh (all triangles degenerate) or NonFiniteInput (a cage wider than
// DBL_MAX).
inline void requireCoordinateStatus(cagedeform::Status status, const Cage& cage, const std::vector<double>& P) {
  const int code = static_cast<int>(status);
  require(code >= 0 && code <= static_cast<int>(Status::InternalError), "status out of range", code);
  const Status expected = expectedStatus(cage, P);
  if (expected != Status::Ok) {
    require(status == expected, "status differs from the argument checks", code);
  } else {
    require(status == Status::Ok || status == Status::EmptyMesh || status == Status::NonFiniteInput,
            "unexpected status for valid arguments", code);
  }
}

// Decodes [mode] [scale] cage [#points] points (mvc_fuzz.cpp's layout). near[p]: false for a
// far-away point.
struct CoordinateCase {
  Cage cage;
  std::vector<double> points;
  std::vector<bool> near;
};
inline CoordinateCase decodeCoordinateCase(FuzzInput& in) {
  CoordinateCase out;
  const uint8_t mode = in.byte();
  const double scale = decodeScale(in.byte());
  const int kind = mode & 3, encoding = std::min((mode >> 2) & 3, 2);
  const bool rawIndices = (mode >> 4) & 1;
  out.cage = kind == 1   ? jittered(in, kOctahedron, kOctahedronFaces, encoding, scale)
             : kind == 2 ? jittered(in, kBox, kBoxFaces, encoding, scale)
                         : soup(in, encoding, rawIndices, scale);
  const int nP = in.byte() % 17;
  for (int i = 0; i < nP; ++i) out.near.push_back(point(in, out.cage, encoding, scale, out.points));
  return out;
}

}  // namespace cagedeform::fuzz
