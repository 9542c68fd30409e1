// Shrink-wrapping of a valid coarse cage: sweeps over the vertices (in index order) move each
// one inward by part of its remaining distance to the mesh above a clearance, along its
// area-weighted normal (and, when asked, first straight toward its nearest mesh point),
// halving the step up to `halvings` times when CageEditor refuses the move. When asked, a
// vertex that cannot move inward slides: it tries steps nearly along its tangent plane, tilted
// inward (kSlideTilt from the inward normal, kSlideDirections directions around it). The
// volume's gradient at a vertex is its area-weighted normal, so such a step still shrinks the
// cage a little, and it moves the vertex's triangles off the mesh points that held them, so
// that the vertex and its neighbours can move in further on the next sweeps. Each accepted
// move keeps the cage closed, manifold, outward, enclosing and free of intersections, and the
// moved vertex at least `clearance` away from the mesh. Deterministic.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/mirror_symmetry.h"
#include "cage/progress.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

struct TightenOptions {
  double clearance = 0.0;  // distance to the mesh a vertex move never goes below
  int sweeps = 8;          // passes over all vertices (fewer when a pass moves nothing)
  int halvings = 4;        // times a refused step is halved and tried again
  // Try the straight line to the vertex's nearest mesh point before the normal: it shortens
  // the vertex's distance by the whole step, and is often free where the normal is blocked.
  bool towardNearest = false;
  // When given (one entry per cage vertex), only vertices v with (*movable)[v] != 0 move; the
  // others keep their positions bit for bit. Not with a mirror pairing. Null: all move.
  const std::vector<uint8_t>* movable = nullptr;
  // > 0: a vertex refused both moves above tries to slide by this fraction of the mean edge
  // of its triangles (one halving), kept only at `clearance` from the mesh or more; 0: never.
  double slide = 0.0;
};

constexpr int kSlideDirections = 6;  // around the normal, evenly spaced
constexpr double kSlideTilt = 1.45;  // radians from the inward normal (about 83 degrees)

struct TightenStats {
  int moves = 0;  // accepted vertex moves over all sweeps
};

// @param[in]     mesh             BVH of the mesh triangles
// @param[in]     representatives  points that must stay inside (one per mesh piece)
// @param[in]     tolerance        clearance (length) counted as touching in the checks
// @param[in]     options          see TightenOptions
// @param[in,out] V, F             the cage
// @param[in]     mirror           optional pairing of a mirror-symmetric cage: a vertex's move
//                                 is kept only when its partner's mirrored move is accepted too
//                                 (vertices on the plane move within it)
// @return Ok, Cancelled, or InvalidArgument (options.movable of the wrong size, or with `mirror`)
Status tightenCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                   const TightenOptions& options, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                   TightenStats& stats, const Progress& progress, const MirrorPairs* mirror = nullptr);

}  // namespace cagedeform
