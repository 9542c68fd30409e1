// analyzeTopology: the edge checks and the geometric ones that make a closed mesh useless as a
// cage (faces without area, no enclosed volume, vertices no face uses), at any scale.
#include <gtest/gtest.h>

#include <vector>

#include "common/mesh_topology.h"

namespace cagedeform {
namespace {

const std::vector<double> kCube = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
const std::vector<int32_t> kCubeFaces = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                         1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
// The four faces of a tetrahedron, outward when vertex 3 is above the triangle 0 1 2.
const std::vector<int32_t> kTetraFaces = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};

TopologyReport analyze(const std::vector<double>& v, const std::vector<int32_t>& f) {
  return analyzeTopology(v.data(), static_cast<int>(v.size() / 3), f.data(), static_cast<int>(f.size() / 3));
}

std::vector<double> scaled(std::vector<double> v, double s) {
  for (double& x : v) x *= s;
  return v;
}

TEST(MeshTopology, ACubeIsClosedManifoldOutwardWithVolumeAtEveryScale) {
  for (double s : {1e-200, 1e-6, 1.0, 1e6, 1e200}) {
    const TopologyReport r = analyze(scaled(kCube, s), kCubeFaces);
    EXPECT_TRUE(r.closed() && r.manifold() && r.outward()) << s;
    EXPECT_EQ(r.volumeSign(), 1) << s;
    EXPECT_EQ(r.zeroAreaTriangles, 0) << s;
    EXPECT_EQ(r.unusedVertices, 0) << s;
    EXPECT_EQ(r.components, 1) << s;
  }
}

TEST(MeshTopology, ATetrahedronFlattenedIntoAPlaneHasNoVolume) {
  const std::vector<double> upright = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.3, 1};
  EXPECT_EQ(analyze(upright, kTetraFaces).volumeSign(), 1);
  // Vertex 3 inside triangle 0 1 2: every face keeps its area, the volume is zero.
  const std::vector<double> flat = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.3, 0};
  const TopologyReport r = analyze(flat, kTetraFaces);
  EXPECT_TRUE(r.closed() && r.manifold());
  EXPECT_EQ(r.volumeSign(), 0);
  EXPECT_EQ(r.zeroAreaTriangles, 0);
  // Vertex 3 on the edge 0 1: the face 0 1 3 has no area either.
  const std::vector<double> onEdge = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0, 0};
  const TopologyReport e = analyze(onEdge, kTetraFaces);
  EXPECT_EQ(e.volumeSign(), 0);
  EXPECT_EQ(e.zeroAreaTriangles, 1);
}

TEST(MeshTopology, NearlyFlatWithinTheToleranceCountsAsFlatAndAboveItDoesNot) {
  for (double s : {1e-100, 1.0, 1e100}) {
    const std::vector<double> barely = scaled({0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.3, 1e-14}, s);
    EXPECT_EQ(analyze(barely, kTetraFaces).volumeSign(), 0) << s;
    const std::vector<double> thin = scaled({0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.3, 1e-9}, s);
    EXPECT_EQ(analyze(thin, kTetraFaces).volumeSign(), 1) << s;
  }
}

TEST(MeshTopology, CountsVerticesNoFaceUses) {
  std::vector<double> v = kCube;
  v.insert(v.end(), {5, 5, 5, 0.5, 0.5, 0.5});
  const TopologyReport r = analyze(v, kCubeFaces);
  EXPECT_EQ(r.unusedVertices, 2);
  EXPECT_TRUE(r.closed() && r.manifold() && r.outward());
}

TEST(MeshTopology, ARepeatedIndexIsDegenerateNotZeroArea) {
  std::vector<int32_t> f = kCubeFaces;
  f.insert(f.end(), {0, 0, 1});
  const TopologyReport r = analyze(kCube, f);
  EXPECT_EQ(r.degenerateTriangles, 1);
  EXPECT_EQ(r.zeroAreaTriangles, 0);
}

}  // namespace
}  // namespace cagedeform
