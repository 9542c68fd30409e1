// Helpers shared by the MVC tests: fixture pairs, a unit cube cage, weight evaluation.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/triangle_mesh.h"
#include "mvc/mean_value_coordinates.h"
#include "mvc/mvc_reference.h"
#include "test_support.h"

namespace cagedeform::testing {

struct MeshCagePair {
  const char* mesh;
  const char* cage;
};

// The mesh/cage fixture pairs every invariant runs on.
inline const std::vector<MeshCagePair>& fixturePairs() {
  static const std::vector<MeshCagePair> pairs = {
      {"spot", "spot_cage200"},       {"cow", "cow_lazycage200"},         {"camel", "camel_lazycage500"},
      {"man", "man_cage320"},         {"diplodocus", "diplodocus_cage200"}, {"bunny", "bunny_cage200"},
  };
  return pairs;
}

// A unit cube [0,1]^3, 8 vertices, 12 outward triangles.
inline TriangleMesh unitCube() {
  TriangleMesh cube;
  cube.vertices = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  cube.triangles = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                    1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  return cube;
}

inline double boundingBoxDiagonal(const std::vector<double>& xyz) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < xyz.size(); ++i) lo[i % 3] = std::min(lo[i % 3], xyz[i]), hi[i % 3] = std::max(hi[i % 3], xyz[i]);
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

inline std::vector<int32_t> flippedTriangles(const std::vector<int32_t>& triangles) {
  std::vector<int32_t> flipped = triangles;
  for (size_t t = 0; t < flipped.size(); t += 3) std::swap(flipped[t + 1], flipped[t + 2]);
  return flipped;
}

// Optimized weights, #C by #P (cage-vertex-major); fails the test on a non-Ok status.
inline std::vector<float> fastWeights(const std::vector<double>& points, const TriangleMesh& cage,
                                      const std::vector<int32_t>* triangles = nullptr) {
  const std::vector<int32_t>& t = triangles ? *triangles : cage.triangles;
  const int n = static_cast<int>(points.size() / 3);
  std::vector<float> w(static_cast<size_t>(n) * cage.vertexCount());
  const Status s = meanValueCoordinates(points.data(), n, cage.vertices.data(), cage.vertexCount(), t.data(),
                                        static_cast<int>(t.size() / 3), w.data());
  if (s != Status::Ok) w.clear();
  return w;
}

inline std::vector<double> referenceWeights(const std::vector<double>& points, const TriangleMesh& cage) {
  const int n = static_cast<int>(points.size() / 3);
  std::vector<double> w(static_cast<size_t>(n) * cage.vertexCount());
  const Status s = meanValueCoordinatesReference(points.data(), n, cage.vertices.data(), cage.vertexCount(),
                                                 cage.triangles.data(), cage.triangleCount(), w.data());
  if (s != Status::Ok) w.clear();
  return w;
}

// Σ_c w[c][p] · map(cage_c) for one point, in double.
template <class Weights>
inline void combine(const Weights& w, int pointCount, int p, const std::vector<double>& cageVertices, double* out) {
  out[0] = out[1] = out[2] = 0;
  const int c = static_cast<int>(cageVertices.size() / 3);
  for (int v = 0; v < c; ++v)
    for (int k = 0; k < 3; ++k) out[k] += static_cast<double>(w[static_cast<size_t>(v) * pointCount + p]) * cageVertices[3 * v + k];
}

}  // namespace cagedeform::testing
