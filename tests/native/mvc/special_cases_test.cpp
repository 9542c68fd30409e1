// Special cases on a unit cube cage: symmetry, points on and very near faces, edges and
// vertices (the ill-conditioned region), coplanar points outside a face, degenerate
// triangles, unused vertices, and inputs at extreme scales. Never NaN.
#include <gtest/gtest.h>

#include "mvc_test_util.h"

namespace cagedeform::testing {
namespace {

std::vector<float> cubeWeights(const std::vector<double>& points) { return fastWeights(points, unitCube()); }

// Asserts finite weights summing to 1 and linear precision for each point.
void expectValidInterpolation(const std::vector<double>& points, const TriangleMesh& cage,
                              const std::vector<float>& w, double linearTolerance) {
  const int n = static_cast<int>(points.size() / 3), c = cage.vertexCount();
  ASSERT_EQ(w.size(), static_cast<size_t>(n) * c);
  for (int p = 0; p < n; ++p) {
    double sum = 0;
    for (int v = 0; v < c; ++v) {
      ASSERT_TRUE(std::isfinite(w[static_cast<size_t>(v) * n + p]));
      sum += w[static_cast<size_t>(v) * n + p];
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << "point " << p;
    double x[3];
    combine(w, n, p, cage.vertices, x);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x[k], points[3 * p + k], linearTolerance) << "point " << p << " axis " << k;
  }
}

// A regular octahedron (vertices ±x, ±y, ±z): its symmetries fix the weights.
TriangleMesh octahedron() {
  TriangleMesh o;
  o.vertices = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  o.triangles = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  return o;
}

TEST(MvcSpecialCases, SymmetricCageGivesSymmetricWeights) {
  const std::vector<double> points = {0, 0, 0, 0.3, 0, 0};
  const std::vector<float> w = fastWeights(points, octahedron());
  ASSERT_EQ(w.size(), 12u);
  for (int v = 0; v < 6; ++v) EXPECT_NEAR(w[2 * v], 1.0f / 6, 1e-7f) << "centre, vertex " << v;
  // On the x axis: the four vertices ±y, ±z weigh the same, +x more than −x.
  for (int v = 3; v < 6; ++v) EXPECT_NEAR(w[2 * v + 1], w[2 * 2 + 1], 1e-7f) << v;
  EXPECT_GT(w[1], w[3]);
  EXPECT_NEAR(w[1] - w[3], 0.3f, 1e-6f);  // linear precision along x
}

TEST(MvcSpecialCases, WeightsInsideAConvexCageArePositive) {
  std::vector<double> points;
  for (double x : {0.05, 0.5, 0.95})
    for (double y : {0.1, 0.5, 0.9})
      for (double z : {0.02, 0.5, 0.98}) points.insert(points.end(), {x, y, z});
  const std::vector<float> w = cubeWeights(points);
  for (float wi : w) EXPECT_GT(wi, 0.0f);
  expectValidInterpolation(points, unitCube(), w, 1e-7);
}

TEST(MvcSpecialCases, PointOnAFaceGetsTheTrianglesBarycentricWeights) {
  // (0.25, 0.5, 0) lies in triangle (0, 3, 2) of the bottom face: 0.5 v0 + 0.25 v3 + 0.25 v2.
  const std::vector<float> w = cubeWeights({0.25, 0.5, 0.0});
  const float expected[8] = {0.5f, 0, 0.25f, 0.25f, 0, 0, 0, 0};
  for (int v = 0; v < 8; ++v) EXPECT_NEAR(w[v], expected[v], 1e-7f) << v;
}

TEST(MvcSpecialCases, PointOnAnEdgeInterpolatesItsEndpoints) {
  const std::vector<float> onDiagonal = cubeWeights({0.3, 0.3, 0.0});  // edge 0–2, shared by two triangles
  const std::vector<float> onBorder = cubeWeights({0.0, 0.0, 0.7});    // cube edge 0–4
  for (int v = 0; v < 8; ++v) {
    EXPECT_NEAR(onDiagonal[v], v == 0 ? 0.7f : (v == 2 ? 0.3f : 0.0f), 1e-7f) << v;
    EXPECT_NEAR(onBorder[v], v == 0 ? 0.3f : (v == 4 ? 0.7f : 0.0f), 1e-7f) << v;
  }
}

TEST(MvcSpecialCases, LinearPrecisionHoldsVeryNearFacesEdgesAndVertices) {
  std::vector<double> points;
  for (double h : {1e-13, 1e-11, 1e-9, 3e-8, 1e-7, 1e-6, 1e-4, 1e-2}) {
    for (double s : {h, -h}) {
      points.insert(points.end(), {0.25, 0.5, s});       // above/below a face
      points.insert(points.end(), {0.3 + s, 0.3 - s, s});  // near the diagonal edge 0–2
      points.insert(points.end(), {s, s, 0.7});          // near the cube edge 0–4
      points.insert(points.end(), {1 + s, 1 - s, 1 + s});  // near vertex 6
    }
  }
  expectValidInterpolation(points, unitCube(), cubeWeights(points), 1e-7);
}

TEST(MvcSpecialCases, WeightsApproachTheBarycentricOnesContinuously) {
  const std::vector<float> onFace = cubeWeights({0.25, 0.5, 0.0});
  for (double h : {1e-9, 1e-7, 1e-5, 1e-3}) {
    const std::vector<float> above = cubeWeights({0.25, 0.5, h});
    float worst = 0;
    for (int v = 0; v < 8; ++v) worst = std::max(worst, std::abs(above[v] - onFace[v]));
    EXPECT_LT(worst, 50 * h + 1e-7) << "height " << h;
  }
}

TEST(MvcSpecialCases, CoplanarPointsOutsideAFaceAreInterpolatedExactly) {
  // In the planes of cube faces but outside the cube.
  const std::vector<double> points = {2.0, 0.5, 0.0, -0.5, 0.25, 1.0, 0.5, 3.0, 1.0, 1.0, 0.5, -2.0};
  const std::vector<float> w = cubeWeights(points);
  expectValidInterpolation(points, unitCube(), w, 1e-6);
  const std::vector<double> reference = referenceWeights(points, unitCube());
  for (size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(w[i], reference[i], 1e-6) << i;
}

TEST(MvcSpecialCases, DegenerateTrianglesAreSkipped) {
  TriangleMesh cage = unitCube();
  cage.vertices.insert(cage.vertices.end(), {0.5, 0.0, 0.0});             // vertex 8: on edge 0–1
  cage.triangles.insert(cage.triangles.end(), {0, 0, 1, 0, 8, 1, 2, 2, 2});  // repeated, collinear
  std::vector<double> points = {0.5, 0.5, 0.5, 0.1, 0.2, 0.3, 0.5, 0.0, 0.0, 2.0, -1.0, 0.5};
  const std::vector<float> plain = fastWeights(points, unitCube()), padded = fastWeights(points, cage);
  ASSERT_EQ(padded.size(), plain.size() + points.size() / 3);
  for (size_t i = 0; i < plain.size(); ++i) EXPECT_NEAR(padded[i], plain[i], 1e-7f) << i;
  for (size_t p = 0; p < points.size() / 3; ++p) EXPECT_EQ(padded[plain.size() + p], 0.0f) << "vertex 8 is unused";
  const std::vector<double> reference = referenceWeights(points, cage);
  for (size_t i = 0; i < padded.size(); ++i) EXPECT_NEAR(padded[i], reference[i], 1e-6) << i;
}

TEST(MvcSpecialCases, UnusedCageVerticesGetZero) {
  TriangleMesh cage = unitCube();
  cage.vertices.insert(cage.vertices.begin(), {0.5, 0.5, 0.5});  // vertex 0: not in any triangle
  for (int32_t& i : cage.triangles) ++i;
  const std::vector<double> points = {0.5, 0.5, 0.5, 0.2, 0.9, 0.4};
  const std::vector<float> w = fastWeights(points, cage);
  ASSERT_EQ(w.size(), 18u);
  EXPECT_EQ(w[0], 0.0f);
  EXPECT_EQ(w[1], 0.0f);
  expectValidInterpolation(points, cage, w, 1e-6);
}

TEST(MvcSpecialCases, ExtremeScalesAndDistancesStayFinite) {
  for (double scale : {1e-150, 1e-8, 1.0, 1e8, 1e150}) {
    TriangleMesh cage = unitCube();
    for (double& x : cage.vertices) x = x * scale + 3 * scale;
    std::vector<double> points = {3.5 * scale, 3.5 * scale, 3.5 * scale, 3.2 * scale, 3.9 * scale, 3.1 * scale};
    for (double far : {1e3, 1e6, 1e12, 1e100}) points.insert(points.end(), {far * scale, -far * scale, 0.5 * far * scale});
    points.insert(points.end(), {1e300, -1e300, 1e300});   // far beyond any cage
    points.insert(points.end(), {3 * scale + 1e-300, 3 * scale, 3 * scale});  // next to vertex 0
    const int n = static_cast<int>(points.size() / 3);
    const std::vector<float> w = fastWeights(points, cage);
    ASSERT_EQ(w.size(), 8u * n);
    for (int p = 0; p < n; ++p) {
      double sum = 0, magnitude = 0;
      for (int v = 0; v < 8; ++v) {
        ASSERT_TRUE(std::isfinite(w[v * n + p])) << "scale " << scale << " point " << p;
        sum += w[v * n + p];
        magnitude += std::abs(w[v * n + p]);
      }
      // Far away, linear precision forces Σ|w| ≥ distance / cage size: the float32 sum is
      // then 1 only up to rounding of weights that large.
      EXPECT_NEAR(sum, 1.0, 1e-6 * std::max(1.0, magnitude)) << "scale " << scale << " point " << p;
    }
    // Inside points keep linear precision at every scale.
    for (int p = 0; p < 2; ++p) {
      double x[3];
      combine(w, n, p, cage.vertices, x);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(x[k], points[3 * p + k], 1e-6 * scale);
    }
    EXPECT_EQ(w[0 * n + n - 1], 1.0f) << "the point next to vertex 0 takes its weight";
  }
}

TEST(MvcSpecialCases, PointsOutsideTheCageGetTheMvcExtension) {
  // Outside points: not a convex combination, but still linear precision (MVC extends).
  const std::vector<double> points = {1.5, 0.5, 0.5, -2.0, -2.0, -2.0, 0.5, 0.5, 4.0, 10.0, 0.0, 0.0};
  expectValidInterpolation(points, unitCube(), cubeWeights(points), 1e-6);
}

}  // namespace
}  // namespace cagedeform::testing
