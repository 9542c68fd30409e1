// One representative vertex per connected piece of a mesh (vertices linked through shared
// triangles; a vertex in no triangle is a piece of its own). If a closed, non-self-
// intersecting cage does not touch the mesh, each piece is entirely inside or entirely
// outside it, so testing the representatives tests every vertex.
#pragma once
#include <cstdint>
#include <vector>

namespace cagedeform {

// @param[in] vertexCount  #V
// @param[in] triangles    #T by 3 row-major indices (in range)
// @return the smallest vertex index of every piece, ascending
std::vector<int32_t> componentRepresentatives(int vertexCount, const std::vector<int32_t>& triangles);

}  // namespace cagedeform
