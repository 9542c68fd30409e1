// Invariants of the optimized Green coordinates of every fixture mesh vertex in its cage:
// partition of unity inside, linear precision, similarity reproduction, shape preservation
// under a non-uniform stretch (against MVC), finiteness, independence of the orientation.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>

#include "green_test_util.h"

namespace cagedeform::testing {
namespace {

struct PairData {
  TriangleMesh mesh, cage;
  std::vector<float> coordinates;  // (#C + #T) by #P for all mesh vertices
  std::vector<char> inside;
  double diagonal = 0;
};

const PairData& pairData(const MeshCagePair& pair) {
  static std::map<std::string, std::unique_ptr<PairData>> cache;
  auto& slot = cache[pair.cage];
  if (!slot) {
    slot = std::make_unique<PairData>();
    slot->mesh = readObj(fixturePath(std::string(pair.mesh) + ".obj"));
    slot->cage = readObj(fixturePath(std::string(pair.cage) + ".obj"));
    slot->coordinates = greenFast(slot->mesh.vertices, slot->cage);
    slot->inside = insideCage(slot->mesh.vertices, slot->cage);
    slot->diagonal = boundingBoxDiagonal(slot->mesh.vertices);
  }
  return *slot;
}

class GreenFixture : public ::testing::TestWithParam<MeshCagePair> {};

TEST_P(GreenFixture, CoordinatesAreFiniteAndPhiSumsToOneInside) {
  const PairData& d = pairData(GetParam());
  const int n = d.mesh.vertexCount(), c = d.cage.vertexCount(), t = d.cage.triangleCount();
  ASSERT_EQ(d.coordinates.size(), static_cast<size_t>(n) * (c + t));
  for (float w : d.coordinates) ASSERT_TRUE(std::isfinite(w));
  double worst = 0;
  int inside = 0;
  for (int p = 0; p < n; ++p) {
    if (!d.inside[p]) continue;
    ++inside;
    double sum = 0;
    for (int v = 0; v < c; ++v) sum += d.coordinates[static_cast<size_t>(v) * n + p];
    worst = std::max(worst, std::abs(sum - 1.0));
  }
  ASSERT_GT(inside, n / 2);
  std::printf("[ sum phi ] %s: worst |Σφ − 1| %.3g over %d inside mesh vertices\n", GetParam().cage, worst, inside);
  EXPECT_LT(worst, 1e-5) << inside << " of " << n << " mesh vertices inside";
}

TEST_P(GreenFixture, LinearPrecisionAtEveryMeshVertex) {
  const PairData& d = pairData(GetParam());
  const int n = d.mesh.vertexCount();
  const std::vector<double> normals = outwardNormals(d.cage);
  double worstInside = 0, worstOutside = 0;
  for (int p = 0; p < n; ++p) {
    double x[3];
    combineGreen(d.coordinates, n, p, d.cage.vertices, normals, x);
    for (int k = 0; k < 3; ++k) {
      double& worst = d.inside[p] ? worstInside : worstOutside;
      worst = std::max(worst, std::abs(x[k] - d.mesh.vertices[3 * p + k]));
    }
  }
  std::printf("[ linear  ] %s: worst |Σφv + Σψn − x| %.3g (inside) / %.3g (outside) of the diagonal\n", GetParam().cage,
              worstInside / d.diagonal, worstOutside / d.diagonal);
  EXPECT_LE(worstInside, 1e-5 * d.diagonal);
  EXPECT_LE(worstOutside, 1e-5 * d.diagonal);  // through the exterior extension
}

TEST_P(GreenFixture, SimilarityOfTheCageMovesTheMeshByTheSameSimilarity) {
  const PairData& d = pairData(GetParam());
  // Rotation by 50° about a skew axis, scale 1.7, a large translation.
  const double axis[3] = {0.48, -0.6, 0.64}, angle = 50 * M_PI / 180, scale = 1.7;
  const double cs = std::cos(angle), sn = std::sin(angle), x = axis[0], y = axis[1], z = axis[2];
  const double r[3][3] = {{cs + x * x * (1 - cs), x * y * (1 - cs) - z * sn, x * z * (1 - cs) + y * sn},
                          {y * x * (1 - cs) + z * sn, cs + y * y * (1 - cs), y * z * (1 - cs) - x * sn},
                          {z * x * (1 - cs) - y * sn, z * y * (1 - cs) + x * sn, cs + z * z * (1 - cs)}};
  const double b[3] = {125.0, -40.0, 7.5};
  auto map = [&](const double* p, double* q) {
    for (int i = 0; i < 3; ++i) q[i] = scale * (r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2]) + b[i];
  };
  std::vector<double> moved(d.cage.vertices.size());
  for (int v = 0; v < d.cage.vertexCount(); ++v) map(&d.cage.vertices[3 * v], &moved[3 * v]);
  const std::vector<double> faces = faceVectors(d.cage, moved);
  const int n = d.mesh.vertexCount();
  double worst = 0;
  for (int p = 0; p < n; ++p) {
    double got[3], expected[3];
    combineGreen(d.coordinates, n, p, moved, faces, got);
    map(&d.mesh.vertices[3 * p], expected);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] - expected[k]));
  }
  EXPECT_LE(worst, 1e-5 * scale * d.diagonal);
}

// Mean |θ' − θ| over the corners of the mesh triangles, in degrees.
double meanAngleDistortion(const TriangleMesh& mesh, const std::vector<double>& moved) {
  auto angles = [](const double* a, const double* b, const double* c, double* out) {
    const double* p[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
      const double* o = p[i];
      const double* u = p[(i + 1) % 3];
      const double* v = p[(i + 2) % 3];
      double e[3], f[3];
      for (int k = 0; k < 3; ++k) e[k] = u[k] - o[k], f[k] = v[k] - o[k];
      const double cross[3] = {e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
      out[i] = std::atan2(std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]),
                          e[0] * f[0] + e[1] * f[1] + e[2] * f[2]);
    }
  };
  double total = 0;
  int corners = 0;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const int32_t* v = &mesh.triangles[3 * t];
    double before[3], after[3];
    angles(&mesh.vertices[3 * v[0]], &mesh.vertices[3 * v[1]], &mesh.vertices[3 * v[2]], before);
    angles(&moved[3 * v[0]], &moved[3 * v[1]], &moved[3 * v[2]], after);
    for (int i = 0; i < 3; ++i)
      if (std::isfinite(before[i]) && std::isfinite(after[i])) total += std::abs(after[i] - before[i]), ++corners;
  }
  return total / corners * 180 / M_PI;
}

TEST_P(GreenFixture, StretchTwiceAlongXDistortsAnglesLessThanMvc) {
  const PairData& d = pairData(GetParam());
  double lo = INFINITY, hi = -INFINITY;
  for (int v = 0; v < d.cage.vertexCount(); ++v) lo = std::min(lo, d.cage.vertices[3 * v]), hi = std::max(hi, d.cage.vertices[3 * v]);
  std::vector<double> stretched = d.cage.vertices;
  for (int v = 0; v < d.cage.vertexCount(); ++v) stretched[3 * v] = 0.5 * (lo + hi) + 2.0 * (stretched[3 * v] - 0.5 * (lo + hi));
  const int n = d.mesh.vertexCount();
  const std::vector<float> mvc = fastWeights(d.mesh.vertices, d.cage);
  const std::vector<double> faces = faceVectors(d.cage, stretched);
  std::vector<double> byMvc(3 * n), byGreen(3 * n);
  for (int p = 0; p < n; ++p) {
    combine(mvc, n, p, stretched, &byMvc[3 * p]);
    combineGreen(d.coordinates, n, p, stretched, faces, &byGreen[3 * p]);
  }
  const double mvcDistortion = meanAngleDistortion(d.mesh, byMvc), greenDistortion = meanAngleDistortion(d.mesh, byGreen);
  std::printf("[ stretch ] %s: mean angle distortion, 2x along x: MVC %.3f deg, Green %.3f deg\n", GetParam().cage,
              mvcDistortion, greenDistortion);
  RecordProperty("mvc_mean_angle_distortion_deg", std::to_string(mvcDistortion));
  RecordProperty("green_mean_angle_distortion_deg", std::to_string(greenDistortion));
  EXPECT_LT(greenDistortion, 0.8 * mvcDistortion);
}

TEST_P(GreenFixture, OrientationFlipGivesTheSameCoordinates) {
  const PairData& d = pairData(GetParam());
  std::vector<double> points;
  for (int p = 0; p < d.mesh.vertexCount(); p += 7) points.insert(points.end(), &d.mesh.vertices[3 * p], &d.mesh.vertices[3 * p + 3]);
  const std::vector<int32_t> flipped = flippedTriangles(d.cage.triangles);
  const std::vector<float> a = greenFast(points, d.cage), b = greenFast(points, d.cage, &flipped);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  // ψ has the unit of length: compare it relative to the diagonal.
  const size_t phiSize = static_cast<size_t>(points.size() / 3) * d.cage.vertexCount();
  double worstPhi = 0, worstPsi = 0;
  for (size_t i = 0; i < a.size(); ++i) (i < phiSize ? worstPhi : worstPsi) = std::max(i < phiSize ? worstPhi : worstPsi, static_cast<double>(std::abs(a[i] - b[i])));
  EXPECT_LT(worstPhi, 1e-6);
  EXPECT_LT(worstPsi, 1e-6 * d.diagonal);
}

TEST_P(GreenFixture, SubRangeGivesTheSameBlockAsTheWholeSet) {
  const PairData& d = pairData(GetParam());
  const int n = d.mesh.vertexCount(), rows = d.cage.vertexCount() + d.cage.triangleCount();
  const int first = n / 3, count = std::min(n - first, 1001);  // odd count: a partial SIMD batch
  std::vector<double> sub(d.mesh.vertices.begin() + 3 * first, d.mesh.vertices.begin() + 3 * (first + count));
  const std::vector<float> block = greenFast(sub, d.cage);
  ASSERT_EQ(block.size(), static_cast<size_t>(count) * rows);
  for (int r = 0; r < rows; ++r)
    for (int p = 0; p < count; ++p)
      ASSERT_EQ(block[static_cast<size_t>(r) * count + p], d.coordinates[static_cast<size_t>(r) * n + first + p]);
}

TEST_P(GreenFixture, PointsNearFacesEdgesAndVerticesGiveFiniteCoordinates) {
  const PairData& d = pairData(GetParam());
  const TriangleMesh& cage = d.cage;
  const std::vector<double> normals = outwardNormals(cage);
  const double diagonal = boundingBoxDiagonal(cage.vertices);
  // Inside, at 1e-4 … 1e-12 diagonals from a face (its centroid, a point near an edge, a
  // point near a corner), and exactly on it.
  std::vector<double> points;
  for (int t = 0; t < cage.triangleCount(); t += 3) {
    const double* a = &cage.vertices[3 * cage.triangles[3 * t]];
    const double* b = &cage.vertices[3 * cage.triangles[3 * t + 1]];
    const double* c = &cage.vertices[3 * cage.triangles[3 * t + 2]];
    for (const auto& bary : {std::array<double, 3>{1 / 3.0, 1 / 3.0, 1 / 3.0}, {0.5 - 1e-6, 0.5 - 1e-6, 2e-6}, {1 - 2e-6, 1e-6, 1e-6}})
      for (double depth : {1e-4, 1e-8, 1e-12, 0.0})
        for (int k = 0; k < 3; ++k)
          points.push_back(bary[0] * a[k] + bary[1] * b[k] + bary[2] * c[k] - depth * diagonal * normals[3 * t + k]);
  }
  const std::vector<float> w = greenFast(points, cage);
  ASSERT_FALSE(w.empty());
  for (float x : w) ASSERT_TRUE(std::isfinite(x));
  // Off the cage (depth > 0) they still reproduce themselves.
  const int n = static_cast<int>(points.size() / 3);
  double worst = 0;
  for (int p = 0; p < n; ++p) {
    if (p % 4 == 3) continue;  // exactly on the face: only finiteness is promised
    double x[3];
    combineGreen(w, n, p, cage.vertices, normals, x);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(x[k] - points[3 * p + k]));
  }
  EXPECT_LE(worst, 1e-5 * diagonal);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, GreenFixture, ::testing::ValuesIn(fixturePairs()),
                         [](const ::testing::TestParamInfo<MeshCagePair>& info) { return std::string(info.param.cage); });

}  // namespace
}  // namespace cagedeform::testing
