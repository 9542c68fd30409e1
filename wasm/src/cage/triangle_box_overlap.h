// Exact overlap test of a closed axis-aligned box and a closed triangle by the separating-axis
// theorem (the 13 axes of Akenine-Möller's test: 3 box normals, the triangle normal and the
// 9 cross products of box edges with triangle edges). Touching counts as overlapping.
#pragma once
#include "cage/aabb.h"

namespace cagedeform {

// @param[in] center    box center
// @param[in] halfSize  box half extents (>= 0); inflate them to make the test conservative
// @param[in] a, b, c   triangle corners (a degenerate triangle is tested as a segment or point)
// @return true when the closed box and the closed triangle share a point
bool triangleBoxOverlap(const Vec3& center, const Vec3& halfSize, const Vec3& a, const Vec3& b, const Vec3& c);

// The same test for one triangle against many boxes: the axes and the triangle's extent
// along each are computed once.
class TriangleBoxTester {
 public:
  TriangleBoxTester(const Vec3& a, const Vec3& b, const Vec3& c);
  bool overlaps(const Vec3& center, const Vec3& halfSize) const;

 private:
  Vec3 lo_, hi_;        // triangle bounds (box-normal axes)
  Vec3 axis_[10];       // triangle normal, then unit_i x edge_j
  Vec3 absAxis_[10];
  double min_[10], max_[10];  // triangle projection onto each axis
};

}  // namespace cagedeform
