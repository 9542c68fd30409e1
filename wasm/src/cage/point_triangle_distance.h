// Closest point of a triangle to a query point (also correct for degenerate triangles).
#pragma once
#include "cage/aabb.h"

namespace cagedeform {

// @param[in] q  query point
// @param[in] t  triangle
// @return squared Euclidean distance from q to the closed triangle
double pointTriangleSquaredDistance(const Vec3& q, const Triangle3& t);

// @return the point of the closed triangle nearest to q
Vec3 closestPointOnTriangle(const Vec3& q, const Triangle3& t);

}  // namespace cagedeform
