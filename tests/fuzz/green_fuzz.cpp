// libFuzzer target: Green coordinates (optimized kernel and the paper's Algorithm 1) and the
// Green per-frame kernels, on cages and points decoded as for mvc_fuzz (coordinate_cases.h;
// byte layout at the top of mvc_fuzz.cpp).
//
// Checks: the status is the one the arguments call for and the reference agrees; on Ok every
// φ and ψ is finite (green_coordinates.h promises it for any point, on the cage included),
// vertices no triangle references get φ = 0 and triangles with a repeated corner ψ = 0. On a
// closed star-shaped cage, for points off the cage (farther than 1e-6 of the diagonal from
// every face) and not far away: Σφ = 1, linear precision Σ φ_c v_c + Σ ψ_t n_t = x, and the
// per-frame kernels (interpolateFull on φ, greenFaceVectors + addFaceColumns on ψ) reproduce x
// for the rest cage and 2x + (1, −2, 3)·diagonal for the cage scaled by 2 and translated
// (s_t = 2, n'_t = n_t: a similarity moves the point by the same similarity).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cage/point_triangle_distance.h"
#include "coordinate_cases.h"
#include "fuzz_input.h"
#include "green/green_cage.h"
#include "green/green_coordinates.h"
#include "green/green_interpolate.h"
#include "green/green_reference.h"
#include "mvc/interpolate.h"

using cagedeform::Status;
using namespace cagedeform::fuzz;

namespace {

// Distance from p to the nearest non-degenerate-looking face (any face with in-range indices).
double distanceToCage(const Cage& cage, const double* p) {
  double best = INFINITY;
  for (size_t t = 0; t + 2 < cage.F.size(); t += 3) {
    cagedeform::Triangle3 tri;
    for (int i = 0; i < 3; ++i) {
      const double* v = &cage.V[3 * cage.F[t + i]];
      tri.p[i] = cagedeform::Vec3(v[0], v[1], v[2]);
    }
    best = std::min(best, cagedeform::pointTriangleSquaredDistance(cagedeform::Vec3(p[0], p[1], p[2]), tri));
  }
  return std::sqrt(best);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  const CoordinateCase decoded = decodeCoordinateCase(in);
  const Cage& cage = decoded.cage;
  const std::vector<double>& P = decoded.points;
  const int nP = static_cast<int>(decoded.near.size());
  const int nC = static_cast<int>(cage.V.size() / 3), nT = static_cast<int>(cage.F.size() / 3);
  if (std::getenv("CD_FUZZ_DUMP")) dump(cage, P);
  const size_t rows = static_cast<size_t>(nC) + nT;
  std::vector<float> G(rows * nP + 1, -7.0f);
  const Status status = cagedeform::greenCoordinates(P.data(), nP, cage.V.data(), nC, cage.F.data(), nT, G.data());
  requireCoordinateStatus(status, cage, P);
  std::vector<double> R(rows * nP + 1, -7.0);
  const Status reference =
      cagedeform::greenCoordinatesReference(P.data(), nP, cage.V.data(), nC, cage.F.data(), nT, R.data());
  require(reference == status, "reference status differs", static_cast<int>(reference));
  if (status != Status::Ok) return 0;

  for (size_t i = 0; i < rows * nP; ++i) require(std::isfinite(G[i]), "coordinate not finite", G[i]);
  std::vector<bool> used(nC, false);
  for (int32_t i : cage.F) used[i] = true;
  for (int c = 0; c < nC; ++c)
    for (int p = 0; p < nP && !used[c]; ++p) require(G[static_cast<size_t>(c) * nP + p] == 0, "unreferenced vertex has a φ", c);
  for (int t = 0; t < nT; ++t) {
    const int32_t* f = &cage.F[3 * t];
    if (f[0] != f[1] && f[1] != f[2] && f[2] != f[0]) continue;
    for (int p = 0; p < nP; ++p) require(G[(static_cast<size_t>(nC) + t) * nP + p] == 0, "degenerate face has a ψ", t);
  }
  const double diagonal = diagonalOf(cage.V);
  if (!cage.closedStar || !std::isfinite(diagonal) || !(diagonal > 0)) return 0;

  // Unit outward normals of the rest faces, as the kernels see them (0 for degenerate ones).
  const int orientation = cagedeform::greenCageOrientation(cage.V.data(), cage.F.data(), nT);
  std::vector<double> normals(3 * static_cast<size_t>(nT) + 1), moved(cage.V.size()), stretched(3 * static_cast<size_t>(nT) + 1);
  cagedeform::greenFaceVectors(cage.V.data(), cage.V.data(), nullptr, cage.F.data(), orientation, nullptr, nT, normals.data());
  const double shift[3] = {1 * diagonal, -2 * diagonal, 3 * diagonal};
  for (size_t i = 0; i < cage.V.size(); ++i) moved[i] = 2 * cage.V[i] + shift[i % 3];
  cagedeform::greenFaceVectors(cage.V.data(), moved.data(), nullptr, cage.F.data(), orientation, nullptr, nT, stretched.data());
  std::vector<float> zero(3 * static_cast<size_t>(nP) + 1, 0.0f), rest(3 * static_cast<size_t>(nP) + 1), posed(3 * static_cast<size_t>(nP) + 1);
  cagedeform::interpolateFull(G.data(), cagedeform::WeightStore::Float32, nP, nC, cage.V.data(), zero.data(), rest.data());
  cagedeform::addFaceColumns(G.data() + static_cast<size_t>(nC) * nP, nP, nullptr, nT, normals.data(), rest.data());
  cagedeform::interpolateFull(G.data(), cagedeform::WeightStore::Float32, nP, nC, moved.data(), zero.data(), posed.data());
  cagedeform::addFaceColumns(G.data() + static_cast<size_t>(nC) * nP, nP, nullptr, nT, stretched.data(), posed.data());

  double largest = 0;
  for (double x : cage.V) largest = std::max(largest, std::fabs(x));
  for (int p = 0; p < nP; ++p) {
    const double* x = &P[3 * p];
    if (!decoded.near[p] || distanceToCage(cage, x) <= 1e-6 * diagonal) continue;
    double sum = 0, phiMagnitude = 0, psiMagnitude = 0, y[3] = {0, 0, 0};
    for (int c = 0; c < nC; ++c) {
      const double w = G[static_cast<size_t>(c) * nP + p];
      sum += w, phiMagnitude += std::fabs(w);
      for (int k = 0; k < 3; ++k) y[k] += w * cage.V[3 * c + k];
    }
    for (int t = 0; t < nT; ++t) {
      const double w = G[(static_cast<size_t>(nC) + t) * nP + p];
      psiMagnitude += std::fabs(w);
      for (int k = 0; k < 3; ++k) y[k] += w * normals[3 * t + k];
    }
    require(std::fabs(sum - 1) <= 1e-5 * (1 + phiMagnitude), "φ do not sum to 1", sum);
    // float32 coordinates: each rounds by 2^-24 of itself, times a cage coordinate or 1.
    const double tolerance = 1e-5 * (diagonal + phiMagnitude * largest + psiMagnitude);
    for (int k = 0; k < 3; ++k) {
      require(std::fabs(y[k] - x[k]) <= tolerance, "linear precision", (y[k] - x[k]) / diagonal);
      require(std::fabs(rest[3 * p + k] - x[k]) <= tolerance, "per-frame kernels at rest", (rest[3 * p + k] - x[k]) / diagonal);
      require(std::fabs(posed[3 * p + k] - (2 * x[k] + shift[k])) <= 2 * tolerance + 1e-6 * std::fabs(shift[k]),
              "a similarity of the cage moves the point by it", (posed[3 * p + k] - 2 * x[k] - shift[k]) / diagonal);
    }
  }
  return 0;
}
