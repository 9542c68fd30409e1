// Edge flips that shrink a valid coarse cage: where the two triangles on an edge form a ridge
// that bridges a concave part of the mesh, the other diagonal of their quad encloses less. Each
// pass rates every edge by the volume its flip removes, then tries them largest first; a flip is
// kept only when CageEditor accepts it (no contact with the mesh or the rest of the cage, no
// mesh piece crossing sides, no flipped or squashed triangle), so the cage stays closed,
// manifold, outward, enclosing and free of intersections. Ties are broken by vertex ids:
// deterministic. A shrink-wrap (tighten_cage.h) afterwards can then move vertices further in.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/progress.h"
#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

struct FlipStats {
  int flips = 0;
  int refused = 0;
};

// @param[in]     mesh             BVH of the mesh triangles
// @param[in]     representatives  points that must stay inside (one per mesh piece)
// @param[in]     tolerance        clearance (length) counted as touching
// @param[in]     minQuality       least quality of a new triangle (cage_editor.cpp; 1 = equilateral)
// @param[in]     passes           passes over the edges (fewer when one flips nothing)
// @param[in,out] V, F             the cage
// @param[in]     movable          optional, one entry per vertex: only an edge with an end v
//                                 where (*movable)[v] != 0 flips, so with the vertices whose
//                                 every face is in a region, only faces of that region change
//                                 (in place: the same two slots of F)
// @return Ok or Cancelled
Status flipToShrink(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    double minQuality, int passes, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                    FlipStats& stats, const Progress& progress, const std::vector<uint8_t>* movable = nullptr);

}  // namespace cagedeform
