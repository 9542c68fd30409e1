// Generalized winding number of a triangle surface at a point: the sum of signed solid angles
// over 4 pi (exact for any surface, O(#F) per point), and for closed, consistently oriented
// surfaces the signed count of crossings along a ray through a BVH (an integer, O(log #F)).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/triangle_bvh.h"

namespace cagedeform {

// Signed solid angle of triangle t seen from q (Van Oosterom & Strackee); positive when q is
// on the side its counter-clockwise normal points away from.
double solidAngle(const Triangle3& t, const Vec3& q);

// @param[in] V, F  any triangle surface
// @return sum of solid angles / (4 pi): 1 inside and 0 outside a closed outward surface
double windingNumberDirect(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F, const Vec3& q);

// Signed crossing count along a ray from q; several fixed directions are tried when a ray
// passes too close to an edge or q lies on the surface.
// @param[in]  surface  BVH of a closed, consistently oriented surface
// @param[out] winding  the winding number at q
// @return false when every direction was ambiguous (q on or extremely near the surface)
bool windingNumberByRay(const TriangleBvh& surface, const Vec3& q, int& winding);

}  // namespace cagedeform
