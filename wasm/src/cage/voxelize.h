// Feature voxels: every cell whose (slightly inflated) closed box overlaps a mesh triangle or
// contains a mesh vertex. Only the cells inside each triangle's bounding box are tested.
#pragma once
#include <cstdint>
#include <vector>

#include "cage/voxel_grid.h"

namespace cagedeform {

// @param[in] local       #V local-frame vertex positions
// @param[in] triangles   #T by 3 row-major vertex indices (in range)
// @param[in] inflation   absolute amount added to each cell's half size, so cells that only
//                        nearly touch the mesh still count as features (conservative)
// @param[in,out] grid    cells overlapping the mesh are set to kFeature
// @return number of feature cells
int64_t markFeatureVoxels(const std::vector<Vec3>& local, const std::vector<int32_t>& triangles, double inflation,
                          VoxelGrid& grid);

}  // namespace cagedeform
