#include "cage/cotangent_laplacian.h"

#include <algorithm>

namespace cagedeform {

Eigen::SparseMatrix<double> cotangentWeights(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F,
                                             double lowest, double highest) {
  const int n = static_cast<int>(V.size());
  // Sum half-cotangents per undirected edge first, then clamp the edge total.
  std::vector<Eigen::Triplet<double>> raw;
  raw.reserve(F.size() * 3);
  for (const auto& f : F) {
    for (int k = 0; k < 3; ++k) {
      const int32_t i = f[(k + 1) % 3], j = f[(k + 2) % 3], o = f[k];  // edge (i, j) opposite o
      const Vec3 a = V[i] - V[o], b = V[j] - V[o];
      const double s = a.cross(b).norm();
      const double cot = s > 0.0 ? a.dot(b) / s : highest;
      raw.emplace_back(std::min(i, j), std::max(i, j), 0.5 * cot);
    }
  }
  Eigen::SparseMatrix<double> upper(n, n);
  upper.setFromTriplets(raw.begin(), raw.end());
  std::vector<Eigen::Triplet<double>> sym;
  sym.reserve(2 * static_cast<size_t>(upper.nonZeros()));
  for (int c = 0; c < upper.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(upper, c); it; ++it) {
      const double w = std::clamp(it.value(), lowest, highest);
      sym.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), w);
      sym.emplace_back(static_cast<int>(it.col()), static_cast<int>(it.row()), w);
    }
  Eigen::SparseMatrix<double> W(n, n);
  W.setFromTriplets(sym.begin(), sym.end());
  return W;
}

Eigen::SparseMatrix<double> laplacianFromWeights(const Eigen::SparseMatrix<double>& W) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(W.nonZeros() + W.rows()));
  for (int c = 0; c < W.outerSize(); ++c) {
    double sum = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(W, c); it; ++it) {
      entries.emplace_back(static_cast<int>(it.row()), c, it.value());
      sum += it.value();
    }
    entries.emplace_back(c, c, -sum);  // W is symmetric: column sums are row sums
  }
  Eigen::SparseMatrix<double> L(W.rows(), W.cols());
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

}  // namespace cagedeform
