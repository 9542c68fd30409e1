// Shrink-wrap of one region of an edited cage ("Regenerate region" of edit cage mode): after the
// page has subdivided the region (web/core/cage_edit/region_subdivide.ts), its inner vertices
// move toward the mesh under tightenCage's checks (tighten_cage.h with a movable-vertex mask),
// then edges with a movable end flip where that shrinks the cage (flip_cage.h) and the
// shrink-wrap runs again, so each accepted move or flip keeps the cage closed, manifold, outward, enclosing, free of
// intersections and at the clearance; every other vertex keeps its position bit for bit.
//
// The checks of CageEditor are local (a move is tested against what is near it), so they keep
// a valid cage valid. An edited cage need not be valid: one whose region touches the mesh, or
// that leaves a mesh piece outside, is refused before anything moves (the counts say why).
// Works in the caller's coordinates (no normalized frame, so fixed vertices stay exact), with
// the touch tolerance of evaluateCage. Deterministic.
#pragma once
#include <cstdint>
#include <vector>

#include "cage/progress.h"
#include "common/status.h"
#include "common/triangle_mesh.h"

namespace cagedeform {

struct RegionShrinkOptions {
  double clearance = 0.02;  // distance kept from the mesh, relative to the region's mean edge
  int sweeps = 8;           // passes over the movable vertices (fewer when one moves nothing)
  int halvings = 4;         // times a refused step is halved and tried again
  // Rounds of edge flips that shrink the region (flip_cage.h, only edges with a movable end),
  // each followed by another shrink-wrap.
  int flipRounds = 1;
};

struct RegionShrinkResult {
  int moves = 0;          // accepted vertex moves
  int flips = 0;          // accepted edge flips (each rewrites two region faces in place)
  int touchingFaces = 0;  // faces around movable vertices touching the mesh (refused when > 0)
  int outsidePieces = 0;  // mesh pieces with their representative outside the cage (refused when > 0)
  bool refused() const { return touchingFaces > 0 || outsidePieces > 0; }
};

// @param[in]     mesh      the mesh the cage encloses
// @param[in]     movable   one entry per cage vertex: nonzero for the vertices that may move
// @param[in,out] cage      closed, consistently oriented, manifold cage; only movable vertices
//                          and faces around them change (faces keep their slots), and nothing
//                          when the result is refused
// @param[in]     progress  returning false cancels
// @return Ok (also when refused: see result), InvalidArgument, NonFiniteInput, EmptyMesh,
//         OpenCage, NonManifoldCage or Cancelled (the cage unchanged)
Status shrinkRegion(const TriangleMesh& mesh, const std::vector<uint8_t>& movable, TriangleMesh& cage,
                    const RegionShrinkOptions& options, RegionShrinkResult& result, const Progress& progress);

}  // namespace cagedeform
