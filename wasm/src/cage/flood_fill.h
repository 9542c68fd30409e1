// Outer voxels by an iterative (queue-based, no recursion) 6-connected flood fill from every
// non-solid cell on the grid boundary; non-solid cells it cannot reach are enclosed and
// become solid (kFilled), so the solid set has no cavities.
#pragma once
#include <cstdint>

#include "cage/voxel_grid.h"

namespace cagedeform {

// @param[in,out] grid  kOuter and kEmpty cells are reclassified as kOuter (reached) or
//                      kFilled (enclosed); kFeature and kFilled cells are kept
// @return number of cells newly set to kFilled
int64_t floodFillOuter(VoxelGrid& grid);

}  // namespace cagedeform
