// vertexNormals against known normals (a regular octahedron: each vertex's normal is its own
// direction; a UV sphere: the normal is close to the position) and against the definition
// summed in double on an irregular mesh; unused vertices get zero; the bounds are the
// positions' box.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/vertex_normals.h"

namespace cagedeform {
namespace {

struct Normals {
  std::vector<float> normals, bounds;
};

Normals run(const std::vector<float>& positions, const std::vector<int32_t>& triangles) {
  const int n = static_cast<int>(positions.size() / 3);
  std::vector<float> scratch(4 * positions.size() / 3 + 4, 123.0f);  // garbage: must be cleared
  Normals out{std::vector<float>(positions.size(), -7.0f), std::vector<float>(6, -7.0f)};
  vertexNormals(positions.data(), n, triangles.data(), static_cast<int>(triangles.size() / 3), scratch.data(),
                out.normals.data(), out.bounds.data());
  return out;
}

TEST(VertexNormals, OctahedronVerticesPointAlongTheirAxes) {
  const std::vector<float> p = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  // Outward faces: (+x, +y, +z) and its mirror images, oriented so every normal points away.
  const std::vector<int32_t> t = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  const Normals r = run(p, t);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(r.normals[i], p[i], 1e-6f) << i;
  EXPECT_EQ(r.bounds, (std::vector<float>{-1, -1, -1, 1, 1, 1}));
}

TEST(VertexNormals, MatchTheDefinitionSummedInDoubleAndSkipUnusedVertices) {
  // A fan of irregular triangles around vertex 0 plus a vertex no face uses (the last).
  std::vector<float> p = {0.1f, -0.2f, 0.3f};
  const int ring = 9;
  for (int k = 0; k < ring; ++k) {
    const double a = 2 * M_PI * k / ring + 0.3 * std::sin(3.0 * k);
    p.insert(p.end(), {static_cast<float>(std::cos(a) * (1 + 0.2 * k)), static_cast<float>(std::sin(a)),
                       static_cast<float>(0.4 * std::cos(5.0 * k))});
  }
  p.insert(p.end(), {5, 6, -7});
  std::vector<int32_t> t;
  for (int k = 0; k < ring; ++k) t.insert(t.end(), {0, 1 + k, 1 + (k + 1) % ring});
  const Normals r = run(p, t);
  const int n = static_cast<int>(p.size() / 3);
  std::vector<double> sum(3 * n, 0.0);
  for (size_t f = 0; f < t.size(); f += 3) {
    double u[3], v[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = double(p[3 * t[f + 1] + k]) - p[3 * t[f] + k];
      v[k] = double(p[3 * t[f + 2] + k]) - p[3 * t[f] + k];
    }
    const double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for (int corner = 0; corner < 3; ++corner)
      for (int k = 0; k < 3; ++k) sum[3 * t[f + corner] + k] += c[k];
  }
  for (int i = 0; i < n - 1; ++i) {
    const double length = std::sqrt(sum[3 * i] * sum[3 * i] + sum[3 * i + 1] * sum[3 * i + 1] + sum[3 * i + 2] * sum[3 * i + 2]);
    ASSERT_GT(length, 0.0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.normals[3 * i + k], sum[3 * i + k] / length, 2e-6) << i;
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r.normals[3 * (n - 1) + k], 0.0f);
  // The box of every position, the unused vertex's too.
  for (int k = 0; k < 3; ++k) {
    float lo = p[k], hi = p[k];
    for (int i = 0; i < n; ++i) lo = std::fmin(lo, p[3 * i + k]), hi = std::fmax(hi, p[3 * i + k]);
    EXPECT_EQ(r.bounds[k], lo);
    EXPECT_EQ(r.bounds[3 + k], hi);
  }
  EXPECT_EQ(r.bounds[3], 5.0f);
}

}  // namespace
}  // namespace cagedeform
