// Implicit Laplacian smoothing of the voxel cage, (I - lambda Delta) V' = V with the
// normalized cotangent Laplacian Delta = D^-1 (W - D), solved as the symmetric system
// ((1 + lambda) D - lambda W) V' = D V with a sparse LDL^T factorization. Guard of Xian et
// al.: a vertex whose move would cross the mesh keeps its previous position.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/triangle_bvh.h"
#include "common/status.h"

namespace cagedeform {

// @param[in,out] V           #V cage positions
// @param[in]     F           #F cage triangles (closed manifold)
// @param[in]     iterations  number of implicit steps (>= 0)
// @param[in]     lambda      step size (> 0)
// @param[in]     mesh        BVH of the mesh triangles
// @param[in]     tolerance   moves that come within this distance of the mesh count as crossing
// @param[out]    reverted    number of vertex moves undone by the guard (summed over steps)
// @return Ok, or InternalError when the factorization fails
Status smoothCage(std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F, int iterations, double lambda,
                  const TriangleBvh& mesh, double tolerance, int& reverted);

// True when the segment [p, q] comes within `tolerance` of a mesh triangle.
bool segmentHitsMesh(const TriangleBvh& mesh, const Vec3& p, const Vec3& q, double tolerance);

}  // namespace cagedeform
