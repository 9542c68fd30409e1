// Joins the 6-connected components of the solid voxel set into one, so the cage is a single
// closed surface: breadth-first search from the largest component through non-solid cells
// to the nearest cell of another component; the cells of that shortest path become solid.
// Repeats until one component is left (or `maxBridges` paths were added).
#pragma once
#include <cstdint>

#include "cage/voxel_grid.h"

namespace cagedeform {

// @param[in] grid  solid cells are kFeature or kFilled
// @return number of 6-connected solid components
int countSolidComponents(const VoxelGrid& grid);

// @param[in,out] grid        path cells are set to kFilled
// @param[in]     maxBridges  upper bound on the number of paths added
// @return number of paths added
int bridgeSolidComponents(VoxelGrid& grid, int maxBridges);

}  // namespace cagedeform
