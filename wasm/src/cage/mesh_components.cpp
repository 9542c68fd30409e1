#include "cage/mesh_components.h"

#include <cstddef>
#include <numeric>
#include <utility>

namespace cagedeform {
namespace {

int32_t findRoot(std::vector<int32_t>& parent, int32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<int32_t> componentRepresentatives(int vertexCount, const std::vector<int32_t>& triangles) {
  std::vector<int32_t> parent(vertexCount);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t t = 0; t + 2 < triangles.size(); t += 3)
    for (int k = 1; k < 3; ++k) {
      int32_t a = findRoot(parent, triangles[t]), b = findRoot(parent, triangles[t + k]);
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      parent[b] = a;  // the root stays the smallest index of its set
    }
  std::vector<int32_t> representatives;
  for (int32_t v = 0; v < vertexCount; ++v)
    if (findRoot(parent, v) == v) representatives.push_back(v);
  return representatives;
}

}  // namespace cagedeform
