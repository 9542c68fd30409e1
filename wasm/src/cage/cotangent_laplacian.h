// Cotangent weights of a triangle mesh, w_ij = (cot alpha_ij + cot beta_ij) / 2, and the
// Laplacian L = W - diag(W 1), whose rows sum to zero (constants are in its null space).
#pragma once
#include <Eigen/Sparse>
#include <array>
#include <cstdint>
#include <vector>

#include "cage/aabb.h"

namespace cagedeform {

// @param[in] V       #V positions
// @param[in] F       #F triangles
// @param[in] lowest  weights are clamped to [lowest, highest] so the smoothing system stays
// @param[in] highest   positive definite on obtuse or degenerate triangles
// @return #V by #V symmetric weight matrix W (zero diagonal)
Eigen::SparseMatrix<double> cotangentWeights(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F,
                                             double lowest, double highest);

// @return L = W - diag(row sums of W)
Eigen::SparseMatrix<double> laplacianFromWeights(const Eigen::SparseMatrix<double>& W);

}  // namespace cagedeform
