// Mirror-symmetric cages (generator 5's symmetry option). Everything happens in the
// normalized frame (normalize_coordinates.h), where the mesh's bounding-box centre is the
// origin, so the reflection across the plane through that centre normal to world axis a is
// the exact negation of coordinate a: R(p) = p with p[a] -> -p[a], bit for bit in floating point.
//  - The mesh is replaced by its union with its reflection (mirroredUnion), so every step sees
//    a symmetric input and the cage encloses both.
//  - The voxel grid is centred on the plane with an even number of cells across it
//    (alignGridToMirror), and the solid set is closed under reflection (symmetrizeVoxels).
//  - The voxel surface is triangulated symmetrically and its vertices paired with their
//    reflections (extractVoxelSurface with a mirror axis): MirrorPairs::partner.
//  - Positions are made exactly symmetric (symmetrizePositions) after each smoothing step, and
//    the enclosure back-off, the edge collapses and the shrink-wrap move partners together.
// A partner of -1 marks a vertex whose mirrored edit was refused; it is edited on its own.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/voxel_grid.h"

namespace cagedeform {

struct MirrorPairs {
  int axis = -1;                 // 0, 1 or 2; -1: no symmetry
  std::vector<int32_t> partner;  // per vertex: its reflection's vertex (itself on the plane), or -1

  bool active() const { return axis >= 0; }
  Vec3 reflect(Vec3 p) const {
    p[axis] = -p[axis];
    return p;
  }
  bool onPlane(int32_t v) const { return active() && partner[v] == v; }
};

// @param[in]  V, T     mesh (T: 3 indices per triangle)
// @param[in]  axis     mirror axis
// @param[out] outV     V followed by the reflection of every vertex
// @param[out] outT     T followed by the reflected triangles, reversed so they stay outward
void mirroredUnion(const std::vector<Vec3>& V, const std::vector<int32_t>& T, int axis, std::vector<Vec3>& outV,
                   std::vector<int32_t>& outT);

// Grows the grid (still empty) by one cell along `axis` when it has an odd number there, so
// that it is symmetric about the plane through its centre with cell faces on the plane.
void alignGridToMirror(VoxelGrid& grid, int axis);

// Makes the solid set symmetric: a cell whose mirror cell is solid becomes solid (kFeature
// when either is a feature cell, kFilled otherwise). Only grows the solid.
// @return number of cells changed
int64_t symmetrizeVoxels(VoxelGrid& grid, int axis);

// For every vertex pair (v, w): both get the mean of p_v and R(p_w), reflected for w; vertices
// on the plane get coordinate axis 0. Unpaired vertices (-1) are left alone.
void symmetrizePositions(const MirrorPairs& mirror, std::vector<Vec3>& P);

// Fraction of the cage's vertices v whose reflection across the plane through `centre` normal
// to `axis` has its nearest cage vertex within `tolerance` (the pairing of mirror editing: with
// a tolerance of a quarter of the mean edge, issue 22). Brute force, for checks and reports.
// @param[in] V  #V cage positions
double mirrorPairedFraction(const std::vector<Vec3>& V, int axis, double centre, double tolerance);

}  // namespace cagedeform
