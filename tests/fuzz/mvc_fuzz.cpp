// libFuzzer target: mean value coordinates (optimized kernel and reference) and the
// interpolation kernel, on cages and points decoded from the fuzzer's bytes.
//
// Layout: [mode] [scale] then the cage, then [#points] and per point a selector and its data.
//   mode bits 0-1: cage kind (0, 3: triangle soup of up to 24 vertices / 48 triangles;
//                  1: jittered octahedron; 2: jittered box), closed kinds may get extra
//                  duplicate or degenerate triangles;
//   mode bits 2-3: coordinate encoding (fuzz_input.h), bit 4: raw int32 indices.
//   point selectors: free, on a cage vertex, on an edge, on a face, in a face's plane,
//                    far away along a vertex direction.
// Checks: the status is the one the arguments call for (InvalidArgument for a bad index before
// NonFiniteInput before EmptyMesh); on Ok every weight is finite, each point's weights sum to
// 1, unreferenced cage vertices get 0; on a closed star-shaped cage Σ w_i v_i = p (linear
// precision); the reference agrees on the status and is finite; W · cage is finite.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "coordinate_cases.h"
#include "fuzz_input.h"
#include "mvc/interpolate.h"
#include "mvc/mean_value_coordinates.h"
#include "mvc/mvc_reference.h"

using cagedeform::Status;
using namespace cagedeform::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  CoordinateCase decoded = decodeCoordinateCase(in);
  const Cage& cage = decoded.cage;
  const std::vector<double>& P = decoded.points;
  const std::vector<bool>& near = decoded.near;
  const int nP = static_cast<int>(near.size());

  const int nC = static_cast<int>(cage.V.size() / 3), nT = static_cast<int>(cage.F.size() / 3);
  if (std::getenv("CD_FUZZ_DUMP")) dump(cage, P);
  std::vector<float> W(static_cast<size_t>(nC) * nP + 1, -7.0f);
  const Status status =
      cagedeform::meanValueCoordinates(P.data(), nP, cage.V.data(), nC, cage.F.data(), nT, W.data());
  requireCoordinateStatus(status, cage, P);

  std::vector<double> R(static_cast<size_t>(nC) * nP + 1, -7.0);
  const Status reference =
      cagedeform::meanValueCoordinatesReference(P.data(), nP, cage.V.data(), nC, cage.F.data(), nT, R.data());
  // Fixed: a cage wider than DBL_MAX made the reference say EmptyMesh
  // (crashes/mvc-reference-status-cage-wider-than-dbl-max now replays clean).
  require(reference == status, "reference status differs", static_cast<int>(reference));
  if (status != Status::Ok) return 0;

  std::vector<bool> used(nC, false);
  std::vector<double> magnitudes(nP);
  for (int32_t i : cage.F) used[i] = true;
  const double diagonal = diagonalOf(cage.V);
  for (int p = 0; p < nP; ++p) {
    double sum = 0, magnitude = 0, refSum = 0, refMagnitude = 0, x[3] = {0, 0, 0};
    for (int c = 0; c < nC; ++c) {
      const double w = W[static_cast<size_t>(c) * nP + p], r = R[static_cast<size_t>(c) * nP + p];
      require(std::isfinite(w), "weight not finite", w);
      require(std::isfinite(r), "reference weight not finite", r);
      if (!used[c]) require(w == 0 && r == 0, "unreferenced cage vertex has a weight", w);
      sum += w, magnitude += std::fabs(w), refSum += r, refMagnitude += std::fabs(r);
      for (int k = 0; k < 3; ++k) x[k] += w * cage.V[3 * c + k];
    }
    magnitudes[p] = magnitude;
    // float32 rounding of each weight: at most 2^-24 of its magnitude.
    require(std::fabs(sum - 1) <= 1e-6 * (1 + magnitude), "weights do not sum to 1", sum);
    require(std::fabs(refSum - 1) <= 1e-9 * (1 + refMagnitude), "reference weights do not sum to 1", refSum);
    if (cage.closedStar && near[p] && std::isfinite(diagonal)) {
      double error = 0;
      for (int k = 0; k < 3; ++k) error = std::max(error, std::fabs(x[k] - P[3 * p + k]));
      // Relative to the cage size, and to the weights' magnitude (float32 weights, exterior).
      require(error <= 1e-5 * diagonal * (1 + magnitude), "linear precision", error / diagonal);
    }
  }

  // W · cage must be finite wherever it fits float32 (Σ|w| · largest coordinate < 1e30).
  double largest = 0;
  for (double x : cage.V) largest = std::max(largest, std::fabs(x));
  // (Displacement form with a zero base and the cage itself as the vectors: out = W · cage.)
  std::vector<float> out(3 * static_cast<size_t>(nP) + 1), zero(3 * static_cast<size_t>(nP) + 1, 0.0f);
  cagedeform::interpolateFull(W.data(), cagedeform::WeightStore::Float32, nP, nC, cage.V.data(), zero.data(), out.data());
  for (int p = 0; p < nP; ++p)
    if (magnitudes[p] * largest < 1e30)
      for (int k = 0; k < 3; ++k) require(std::isfinite(out[3 * p + k]), "interpolated point not finite", out[3 * p + k]);
  return 0;
}
