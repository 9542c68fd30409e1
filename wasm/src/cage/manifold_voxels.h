// Makes the boundary of the solid voxel set a 2-manifold. Around every grid vertex the 8
// incident cells must be "manifold": all solid, all non-solid, or both the solid and the
// non-solid cells 6-connected within the 2x2x2 block (this excludes the edge-only and
// corner-only contacts that pinch the surface). Offending blocks get the fewest non-solid
// cells filled (lowest bit pattern on ties) until every block is manifold; filling only ever
// grows the solid, so the cage keeps enclosing the mesh.
#pragma once
#include <cstdint>

#include "cage/voxel_grid.h"

namespace cagedeform {

// @param[in] block  bit (dx + 2 dy + 4 dz) set when that cell of a 2x2x2 block is solid
// @return true when the solid/non-solid boundary inside the block is a disc (or empty)
bool manifoldVoxelBlock(uint8_t block);

// @param[in,out] grid  kOuter/kEmpty cells that must become solid are set to kFilled
// @return number of cells filled
int64_t makeVoxelSurfaceManifold(VoxelGrid& grid);

}  // namespace cagedeform
