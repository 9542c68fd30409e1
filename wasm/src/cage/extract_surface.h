// Boundary of the solid voxel set as a triangle mesh: every face between a solid cell and a
// non-solid cell (or the outside of the grid) becomes two triangles, oriented outward, with
// vertices shared through their grid corner. When every 2x2x2 block is manifold (see
// manifold_voxels.h) the result is a closed, consistently oriented 2-manifold.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/voxel_grid.h"

namespace cagedeform {

// @param[in]  grid       classified grid
// @param[out] corners    #C local-frame vertex positions (grid corners), in order of first use
// @param[out] triangles  #F outward triangles
// @param[in]  mirrorAxis with a grid symmetric about its centre plane normal to this axis
//                        (mirror_symmetry.h; an even cell count there): the square faces of
//                        the upper half are split along the reflection of their mirror face's
//                        diagonal, so the triangulation is symmetric too; -1: checkerboard only
// @param[out] mirror     with mirrorAxis >= 0: per corner, the corner at its reflection (itself
//                        on the plane; -1 when the solid set is not symmetric there)
void extractVoxelSurface(const VoxelGrid& grid, std::vector<Vec3>& corners,
                         std::vector<std::array<int32_t, 3>>& triangles, int mirrorAxis = -1,
                         std::vector<int32_t>* mirror = nullptr);

// Number of triangles extractVoxelSurface would produce.
int64_t countVoxelSurfaceTriangles(const VoxelGrid& grid);

}  // namespace cagedeform
