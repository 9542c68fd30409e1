// Redistribution of a coarse cage's face budget (generator 7): greedy per-vertex moves get
// stuck where the cage's vertices are too few to follow the mesh, while elsewhere (flat or
// convex parts) faces lie on the mesh with nothing left to gain. Each round
//  1. splits at their midpoints the edges with the largest gap: the distance from the edge's
//     midpoint to the mesh times the area of its two triangles (about the volume a new vertex
//     there can remove by moving in); at most one split edge per triangle, so each split
//     replaces two triangles by four in the same plane and the cage is exactly what it was;
//  2. shrink-wraps (tighten_cage.h, with the slides), flips edges that shrink the cage
//     (flip_cage.h) and shrink-wraps again;
//  3. collapses edges back to the target face count (simplify_cage.h: its quadrics come from
//     the coarse cage's own planes, so the cheapest collapses are where it is flattest and add
//     least volume) and shrink-wraps again;
// and is kept only when the enclosed volume went down; the first round that does not shrink
// the cage ends it, and the cage of the round before is returned. Every edit goes through
// CageEditor, so the cage stays closed, manifold, outward, enclosing and free of contacts with
// the mesh and itself. Not with a symmetry axis (a split has no mirrored partner). Deterministic.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/progress.h"
#include "cage/tighten_cage.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

struct RedistributeOptions {
  int rounds = 0;                // at most; 0: nothing is done
  double splitFraction = 0.1;    // edges split per round, as a fraction of the target face count
  double flipMinQuality = 0.2;   // least quality of a triangle a shrinking flip makes
  TightenOptions tighten;        // every shrink-wrap of a round (movable must be null)
};

struct RedistributeStats {
  int rounds = 0;  // rounds kept
  int splits = 0;  // edges split in the rounds kept
};

// Splits edges (a, b) at their midpoints. Each triangle may hold at most one of them, and each
// must be an edge of two triangles of (V, F). The triangle (a, b, c) becomes (a, m, c) in its
// slot and (m, b, c) appended; new vertices are appended in the order of `edges`.
// @return false (nothing changed) when an edge is not shared by two triangles or two edges
//         share a triangle
bool splitEdgesAtMidpoints(const std::vector<std::array<int32_t, 2>>& edges, std::vector<Vec3>& V,
                           std::vector<std::array<int32_t, 3>>& F);

// The edges step 1 splits: at most `count`, by decreasing gap (ties by vertex ids), no two on
// one triangle.
std::vector<std::array<int32_t, 2>> edgesWithLargestGap(const TriangleBvh& mesh, const std::vector<Vec3>& V,
                                                        const std::vector<std::array<int32_t, 3>>& F, int count);

// @param[in]     mesh             BVH of the mesh triangles
// @param[in]     representatives  points that must stay inside (one per mesh piece)
// @param[in]     tolerance        clearance (length) counted as touching
// @param[in]     targetFaces      the face count every kept round returns to (at most)
// @param[in,out] V, F             a valid cage with at most targetFaces triangles
// @return Ok or Cancelled (V, F then as after the last round kept)
Status redistributeFaces(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                         int targetFaces, const RedistributeOptions& options, std::vector<Vec3>& V,
                         std::vector<std::array<int32_t, 3>>& F, RedistributeStats& stats, const Progress& progress);

}  // namespace cagedeform
