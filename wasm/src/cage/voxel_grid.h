// Cubic voxel grid in the PCA frame, with the states the cage construction assigns to cells.
#pragma once
#include <cstdint>
#include <vector>

#include "cage/aabb.h"

namespace cagedeform {

enum VoxelState : uint8_t {
  kEmpty = 0,    // not yet classified (or not solid before the flood fill)
  kFeature = 1,  // overlaps the mesh
  kOuter = 2,    // reachable from the grid boundary without crossing a feature voxel
  kFilled = 3,   // solid without touching the mesh: enclosed, or added to fix the topology
};

struct VoxelGrid {
  int dims[3] = {0, 0, 0};  // cells per axis
  double cell = 1.0;        // edge length of the cubic cells
  Vec3 origin = Vec3::Zero();  // local-frame position of the grid corner (0, 0, 0)
  std::vector<uint8_t> state;  // per cell, x fastest

  int64_t cellCount() const { return static_cast<int64_t>(dims[0]) * dims[1] * dims[2]; }
  int64_t index(int i, int j, int k) const { return (static_cast<int64_t>(k) * dims[1] + j) * dims[0] + i; }
  bool inside(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < dims[0] && j < dims[1] && k < dims[2];
  }
  // Solid = feature or filled; cells outside the grid are not solid.
  bool solid(int i, int j, int k) const {
    if (!inside(i, j, k)) return false;
    const uint8_t s = state[index(i, j, k)];
    return s == kFeature || s == kFilled;
  }
  Vec3 corner(int i, int j, int k) const { return origin + cell * Vec3(i, j, k); }
};

// Grid over `bounds` (local frame): `cells` cubic cells across the longest side of the box
// enlarged by `marginFraction` of that side on every face, at least 2 cells on the other
// sides, plus `padding` empty layers all around.
// @param[in] bounds          local-frame bounding box of the mesh (may be flat)
// @param[in] cells           cells across the longest side (>= 1)
// @param[in] marginFraction  relative margin (e.g. 0.02)
// @param[in] padding         extra cell layers on each side (>= 1 keeps the boundary empty)
VoxelGrid makeVoxelGrid(const Aabb& bounds, int cells, double marginFraction, int padding);

}  // namespace cagedeform
