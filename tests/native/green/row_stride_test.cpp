// The row stride of the two fast kernels (meanValueCoordinates, greenCoordinates): with
// rowStride ≥ pointCount each row is written at row * rowStride, bit for bit the packed
// result's row, and the gaps between rows are left as they were; a stride below pointCount
// is refused. Runs on every fixture pair (a tail of points that is not a whole SIMD tile
// included) and on a cube cage with an unused vertex, whose row the kernels zero.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "green/green_coordinates.h"
#include "mvc/mvc_test_util.h"

namespace cagedeform::testing {
namespace {

constexpr float kUntouched = -12345.0f;  // what the gaps hold before the call

enum class Kind { Mvc, Green };

Status run(Kind kind, const std::vector<double>& points, const TriangleMesh& cage, float* out, int64_t stride) {
  const int n = static_cast<int>(points.size() / 3);
  return kind == Kind::Mvc
             ? meanValueCoordinates(points.data(), n, cage.vertices.data(), cage.vertexCount(), cage.triangles.data(),
                                    cage.triangleCount(), out, stride)
             : greenCoordinates(points.data(), n, cage.vertices.data(), cage.vertexCount(), cage.triangles.data(),
                                cage.triangleCount(), out, stride);
}

int rowsOf(Kind kind, const TriangleMesh& cage) {
  return kind == Kind::Mvc ? cage.vertexCount() : cage.vertexCount() + cage.triangleCount();
}

// Packed and strided results of the same call; expects them equal row by row and the gaps untouched.
void expectStridedMatchesPacked(Kind kind, const std::vector<double>& points, const TriangleMesh& cage, int64_t pad) {
  const int n = static_cast<int>(points.size() / 3), rows = rowsOf(kind, cage);
  const int64_t stride = n + pad;
  std::vector<float> packed(static_cast<size_t>(rows) * n, kUntouched);
  std::vector<float> strided(static_cast<size_t>(rows) * stride, kUntouched);
  ASSERT_EQ(run(kind, points, cage, packed.data(), 0), Status::Ok);
  ASSERT_EQ(run(kind, points, cage, strided.data(), stride), Status::Ok);
  int differingRows = 0, touchedGaps = 0;
  for (int r = 0; r < rows; ++r) {
    const float* a = packed.data() + static_cast<size_t>(r) * n;
    const float* b = strided.data() + static_cast<size_t>(r) * stride;
    if (std::memcmp(a, b, sizeof(float) * n) != 0) ++differingRows;
    for (int64_t g = n; g < stride; ++g) touchedGaps += b[g] != kUntouched;
  }
  EXPECT_EQ(differingRows, 0) << "of " << rows << " rows, stride " << stride << " for " << n << " points";
  EXPECT_EQ(touchedGaps, 0);
}

class RowStrideFixture : public ::testing::TestWithParam<MeshCagePair> {};

TEST_P(RowStrideFixture, StridedRowsAreThePackedRowsAndGapsStayUntouched) {
  const TriangleMesh mesh = readObj(fixturePath(std::string(GetParam().mesh) + ".obj"));
  const TriangleMesh cage = readObj(fixturePath(std::string(GetParam().cage) + ".obj"));
  // Every 3rd vertex, an odd count (a partial SIMD tile at the end).
  std::vector<double> points;
  for (int v = 0; v < mesh.vertexCount(); v += 3) points.insert(points.end(), &mesh.vertices[3 * v], &mesh.vertices[3 * v + 3]);
  if ((points.size() / 3) % 2 == 0) points.resize(points.size() - 3);
  for (Kind kind : {Kind::Mvc, Kind::Green}) {
    expectStridedMatchesPacked(kind, points, cage, 16);
    expectStridedMatchesPacked(kind, points, cage, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFixturePair, RowStrideFixture, ::testing::ValuesIn(fixturePairs()),
                         [](const auto& info) { return std::string(info.param.cage); });

TEST(RowStride, UnusedVertexRowIsZeroedOnlyWithinItsPoints) {
  TriangleMesh cage = unitCube();
  cage.vertices.insert(cage.vertices.end(), {5.0, 5.0, 5.0});  // vertex 8: in no triangle
  const std::vector<double> points = {0.5, 0.5, 0.5, 0.2, 0.7, 0.4, 0.9, 0.1, 0.3, 0.6, 0.6, 0.05, 0.3, 0.3, 0.3};
  for (Kind kind : {Kind::Mvc, Kind::Green}) {
    const int n = 5, stride = 37;
    std::vector<float> out(static_cast<size_t>(rowsOf(kind, cage)) * stride, kUntouched);
    ASSERT_EQ(run(kind, points, cage, out.data(), stride), Status::Ok);
    for (int p = 0; p < n; ++p) EXPECT_EQ(out[8 * stride + p], 0.0f);
    for (int g = n; g < stride; ++g) EXPECT_EQ(out[8 * stride + g], kUntouched);
    expectStridedMatchesPacked(kind, points, cage, 32);
  }
}

TEST(RowStride, StrideBelowThePointCountIsRefused) {
  const TriangleMesh cage = unitCube();
  const std::vector<double> points = {0.5, 0.5, 0.5, 0.2, 0.7, 0.4};
  std::vector<float> out(64, kUntouched);
  for (Kind kind : {Kind::Mvc, Kind::Green}) {
    EXPECT_EQ(run(kind, points, cage, out.data(), 1), Status::InvalidArgument);
    EXPECT_EQ(run(kind, points, cage, out.data(), -4), Status::InvalidArgument);
  }
  for (float v : out) EXPECT_EQ(v, kUntouched);
}

}  // namespace
}  // namespace cagedeform::testing
