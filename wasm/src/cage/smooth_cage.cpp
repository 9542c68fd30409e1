#include "cage/smooth_cage.h"

#include <Eigen/SparseCholesky>

#include "cage/cotangent_laplacian.h"
#include "cage/triangle_intersection.h"

namespace cagedeform {

bool segmentHitsMesh(const TriangleBvh& mesh, const Vec3& p, const Vec3& q, double tolerance) {
  Aabb box;
  box.extend(p);
  box.extend(q);
  box = box.inflated(tolerance);
  bool hit = false;
  mesh.traverse([&](const Aabb& node) { return node.overlaps(box); },
                [&](int32_t, const Triangle3& t) {
                  if (!triangleBounds(t).overlaps(box)) return true;
                  hit = segmentTriangleIntersect(p, q, t, tolerance);
                  return !hit;
                });
  return hit;
}

Status smoothCage(std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F, int iterations, double lambda,
                  const TriangleBvh& mesh, double tolerance, int& reverted) {
  reverted = 0;
  const int n = static_cast<int>(V.size());
  if (iterations <= 0 || n == 0) return Status::Ok;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  Eigen::MatrixXd X(n, 3), rhs(n, 3);
  for (int step = 0; step < iterations; ++step) {
    const Eigen::SparseMatrix<double> W = cotangentWeights(V, F, 1e-2, 1e2);
    const Eigen::VectorXd D = W * Eigen::VectorXd::Ones(n);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<size_t>(W.nonZeros() + n));
    for (int c = 0; c < W.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(W, c); it; ++it)
        entries.emplace_back(static_cast<int>(it.row()), c, -lambda * it.value());
    for (int i = 0; i < n; ++i) entries.emplace_back(i, i, (1.0 + lambda) * D[i]);
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(entries.begin(), entries.end());
    if (step == 0) solver.analyzePattern(A);
    solver.factorize(A);
    if (solver.info() != Eigen::Success) return Status::InternalError;
    for (int i = 0; i < n; ++i) rhs.row(i) = D[i] * V[i].transpose();
    X = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !X.allFinite()) return Status::InternalError;
    for (int i = 0; i < n; ++i) {
      const Vec3 next = X.row(i).transpose();
      if (segmentHitsMesh(mesh, V[i], next, tolerance)) {
        ++reverted;
        continue;
      }
      V[i] = next;
    }
  }
  return Status::Ok;
}

}  // namespace cagedeform
