#include "cage/pca_frame.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace cagedeform {

PcaFrame computePcaFrame(const double* vertices, int count) {
  PcaFrame frame;
  if (count <= 0) return frame;
  Vec3 sum = Vec3::Zero();
  for (int v = 0; v < count; ++v) sum += Vec3(vertices[3 * v], vertices[3 * v + 1], vertices[3 * v + 2]);
  frame.origin = sum / count;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int v = 0; v < count; ++v) {
    const Vec3 d = Vec3(vertices[3 * v], vertices[3 * v + 1], vertices[3 * v + 2]) - frame.origin;
    covariance += d * d.transpose();
  }
  covariance /= count;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success) return frame;  // identity axes still give a valid box
  // Eigen sorts ascending; we want descending variance.
  Eigen::Matrix3d axes;
  for (int k = 0; k < 3; ++k) axes.col(k) = solver.eigenvectors().col(2 - k);
  for (int k = 0; k < 2; ++k) {
    int big = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(axes(i, k)) > std::abs(axes(big, k))) big = i;
    if (axes(big, k) < 0.0) axes.col(k) = -axes.col(k);
  }
  // The third axis is fixed by handedness, which keeps the frame a rotation.
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  frame.axes = axes;
  return frame;
}

}  // namespace cagedeform
