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

}  // namespace cagedeform
