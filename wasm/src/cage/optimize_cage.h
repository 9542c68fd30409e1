// Joint optimisation of a valid coarse cage's vertex positions (generator 8): the shrink-wrap
// moves one vertex at a time, and a vertex often cannot move in alone because one of its
// triangles would cross the mesh, while a triangle whose corners move together (or rotate
// about the mesh point that holds it) could. Each iteration
//  1. takes for every vertex a step against the volume's gradient (its area-weighted normal;
//     d vol / d x_v = (1/3) sum of its triangles' area vectors), of length `trust` times its
//     mean star edge, smoothed by Laplacian passes so that neighbours move together;
//  2. linearises the clearance to the mesh: for the mesh points under each triangle f (mesh
//     triangle corners in a band below f, and the mesh points nearest to samples of f; the
//     most constraining one in each of 4 barycentric regions), with p's projection
//     sum_i l_i x_i on f, outward unit normal n and height s = n . (x_0 - p), the height after
//     the step is s + n . sum_i l_i d_i to first order (n's own change is orthogonal to
//     x - p), so the constraint is n . sum_i l_i d_i >= min(0, c - s); the steps are projected
//     onto these half-spaces and onto each vertex's ball of radius `trust` edges, cyclically;
//  3. validates the moved cage exactly (orientation, quality and degeneracy of every moved
//     triangle, no contact with the mesh, no intersection with the rest of the cage, every
//     moved vertex at the clearance, every mesh piece's representative inside) and halves the
//     steps of the vertices of offending triangles, re-checking only what changed, up to
//     `halvings` times before such a vertex stays where it was;
//  4. keeps the result when the enclosed volume went down; when it went down by less than
//     `minDecrease` of it the trust radius halves, and the optimisation ends below `minTrust`.
// Every cage it returns keeps the promises of CageEditor: closed, manifold (the connectivity
// never changes), outward, enclosing, free of contacts with the mesh and itself.
// Deterministic. Not with a symmetry axis (the steps are not mirrored).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/progress.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

struct OptimizeOptions {
  int iterations = 0;          // at most; 0: nothing is done
  double clearance = 0.0;      // least distance of a moved vertex (and target of a triangle) from the mesh
  double trust = 0.25;         // first step, relative to each vertex's mean star edge
  double minTrust = 0.02;      // the optimisation ends when the trust radius falls below this
  int smoothing = 2;           // Laplacian passes over the steps
  int halvings = 3;            // times a vertex's step is halved before it stays put
  int projectionPasses = 8;    // cyclic passes over the linearised constraints
  double minDecrease = 2e-3;   // relative volume decrease below which the trust radius halves
};

struct OptimizeStats {
  int iterations = 0;          // iterations run
  int kept = 0;                // iterations whose cage was kept
  double volumeBefore = 0.0, volumeAfter = 0.0;
};

// @param[in]     mesh             BVH of the mesh triangles
// @param[in]     representatives  points that must stay inside (one per mesh piece)
// @param[in]     tolerance        clearance (length) counted as touching in the checks
// @param[in,out] V, F             a valid cage; only V changes
// @return Ok or Cancelled (V then as after the last iteration kept)
Status optimizeCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    const OptimizeOptions& options, std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F,
                    OptimizeStats& stats, const Progress& progress);

}  // namespace cagedeform
