// Principal axes of a point set: the frame the cage's voxel grid is aligned with (the
// "improved OBB" of Xian et al. 2009).
#pragma once
#include <Eigen/Core>

#include "cage/aabb.h"

namespace cagedeform {

struct PcaFrame {
  Vec3 origin = Vec3::Zero();                    // centroid of the points
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: principal axes, right-handed

  Vec3 toLocal(const Vec3& p) const { return axes.transpose() * (p - origin); }
  Vec3 toWorld(const Vec3& q) const { return origin + axes * q; }
};

// Deterministic convention: axes sorted by decreasing variance, each flipped so that its
// largest-magnitude component is positive (first such component on ties), except
// the third is the cross product of the first two (a right-handed rotation).
// @param[in] vertices  #V by 3 row-major positions (finite)
// @param[in] count     #V (>= 1)
PcaFrame computePcaFrame(const double* vertices, int count);

}  // namespace cagedeform
