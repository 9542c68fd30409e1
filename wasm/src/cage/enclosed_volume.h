// Volume enclosed by a triangle surface, by the divergence theorem: the sum over triangles of
// the signed volumes of the tetrahedra (origin, p0, p1, p2). Exact for a closed, consistently
// oriented surface (positive when outward) wherever the origin is; for an open surface it is
// the volume of the surface closed by the cone of its boundary to the origin, so it depends
// on the origin (callers pass positions centred at the bounding-box centre).
#pragma once
#include <vector>

#include "cage/aabb.h"

namespace cagedeform {

// @param[in] triangles  corner positions
// @return the signed enclosed volume
double enclosedVolume(const std::vector<Triangle3>& triangles);

}  // namespace cagedeform
