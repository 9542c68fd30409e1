// Argument checks of both MVC entry points: each bad input maps to its Status.
#include <gtest/gtest.h>

#include <cmath>

#include "mvc_test_util.h"

namespace cagedeform::testing {
namespace {

struct Call {
  std::vector<double> points = {0.5, 0.5, 0.5};
  TriangleMesh cage = unitCube();
  int pointCount = 1, vertexCount = 8, triangleCount = 12;
  bool nullPoints = false, nullCage = false, nullTriangles = false, nullWeights = false;

  Status fast() {
    std::vector<float> w(8 * 4);
    return meanValueCoordinates(nullPoints ? nullptr : points.data(), pointCount, nullCage ? nullptr : cage.vertices.data(),
                                vertexCount, nullTriangles ? nullptr : cage.triangles.data(), triangleCount,
                                nullWeights ? nullptr : w.data());
  }
  Status reference() {
    std::vector<double> w(8 * 4);
    return meanValueCoordinatesReference(nullPoints ? nullptr : points.data(), pointCount,
                                         nullCage ? nullptr : cage.vertices.data(), vertexCount,
                                         nullTriangles ? nullptr : cage.triangles.data(), triangleCount,
                                         nullWeights ? nullptr : w.data());
  }
};

void expectBoth(Call call, Status expected) {
  EXPECT_EQ(call.fast(), expected);
  EXPECT_EQ(call.reference(), expected);
}

TEST(MvcArguments, ValidCallIsOk) { expectBoth(Call{}, Status::Ok); }

TEST(MvcArguments, NullPointersAreInvalid) {
  Call a; a.nullPoints = true; expectBoth(a, Status::InvalidArgument);
  Call b; b.nullCage = true; expectBoth(b, Status::InvalidArgument);
  Call c; c.nullTriangles = true; expectBoth(c, Status::InvalidArgument);
  Call d; d.nullWeights = true; expectBoth(d, Status::InvalidArgument);
}

TEST(MvcArguments, NoPointsNeedNoBuffers) {
  Call a; a.pointCount = 0; a.nullPoints = a.nullWeights = true; expectBoth(a, Status::Ok);
}

TEST(MvcArguments, NegativeCountsAreInvalid) {
  Call a; a.pointCount = -1; expectBoth(a, Status::InvalidArgument);
  Call b; b.vertexCount = -1; expectBoth(b, Status::InvalidArgument);
  Call c; c.triangleCount = -3; expectBoth(c, Status::InvalidArgument);
}

TEST(MvcArguments, IndicesOutOfRangeAreInvalid) {
  Call a; a.cage.triangles[4] = 8; expectBoth(a, Status::InvalidArgument);
  Call b; b.cage.triangles[0] = -1; expectBoth(b, Status::InvalidArgument);
  Call c; c.vertexCount = 7; expectBoth(c, Status::InvalidArgument);
}

TEST(MvcArguments, NonFiniteCoordinatesAreRefused) {
  Call a; a.points[1] = NAN; expectBoth(a, Status::NonFiniteInput);
  Call b; b.cage.vertices[5] = INFINITY; expectBoth(b, Status::NonFiniteInput);
  Call c; c.points[2] = -INFINITY; expectBoth(c, Status::NonFiniteInput);
}

TEST(MvcArguments, NoUsableTrianglesIsAnEmptyMesh) {
  Call a; a.triangleCount = 0; expectBoth(a, Status::EmptyMesh);
  Call b; b.cage.triangles = {0, 0, 1, 2, 2, 2}; b.triangleCount = 2; expectBoth(b, Status::EmptyMesh);
  Call c; c.cage.vertices.assign(24, 1.0); expectBoth(c, Status::EmptyMesh);  // every vertex in one place
}

}  // namespace
}  // namespace cagedeform::testing
