// Flood fill, manifold repair, component bridging and surface extraction on small voxel sets,
// including edge-only and corner-only contacts: the extracted surface must be closed,
// manifold, outward, one piece, and bound exactly the solid cells.
#include <gtest/gtest.h>

#include <random>

#include "cage/bridge_components.h"
#include "cage/extract_surface.h"
#include "cage/flood_fill.h"
#include "cage/manifold_voxels.h"
#include "common/mesh_topology.h"

namespace cagedeform {
namespace {

VoxelGrid emptyGrid(int n) {
  VoxelGrid g;
  g.dims[0] = g.dims[1] = g.dims[2] = n;
  g.cell = 0.5;
  g.origin = Vec3(-1, 2, 3);
  g.state.assign(static_cast<size_t>(g.cellCount()), kEmpty);
  return g;
}

void setFeature(VoxelGrid& g, int i, int j, int k) { g.state[g.index(i, j, k)] = kFeature; }

int64_t solidCount(const VoxelGrid& g) {
  int64_t n = 0;
  for (uint8_t s : g.state) n += s == kFeature || s == kFilled;
  return n;
}

// The same repair loop generateCage runs.
void repair(VoxelGrid& g) {
  floodFillOuter(g);
  for (int round = 0; round < 16; ++round) {
    int64_t changed = makeVoxelSurfaceManifold(g);
    changed += floodFillOuter(g);
    if (changed == 0 && bridgeSolidComponents(g, 256) == 0) break;
  }
}

struct Surface {
  std::vector<double> V;
  std::vector<int32_t> F;
  TopologyReport topo;
};

Surface extract(const VoxelGrid& g) {
  std::vector<Vec3> corners;
  std::vector<std::array<int32_t, 3>> tris;
  extractVoxelSurface(g, corners, tris);
  Surface s;
  for (const Vec3& p : corners) s.V.insert(s.V.end(), {p.x(), p.y(), p.z()});
  for (const auto& t : tris) s.F.insert(s.F.end(), {t[0], t[1], t[2]});
  s.topo = analyzeTopology(s.V.data(), static_cast<int>(corners.size()), s.F.data(), static_cast<int>(tris.size()));
  EXPECT_EQ(countVoxelSurfaceTriangles(g), static_cast<int64_t>(tris.size()));
  return s;
}

void expectCleanSurface(const VoxelGrid& g, const char* what) {
  const Surface s = extract(g);
  EXPECT_TRUE(s.topo.closed()) << what;
  EXPECT_TRUE(s.topo.manifold()) << what << ": " << s.topo.nonManifoldEdges << " edges, "
                                 << s.topo.nonManifoldVertices << " vertices";
  EXPECT_TRUE(s.topo.outward()) << what;
  EXPECT_EQ(s.topo.components, 1) << what;
  // The surface bounds exactly the solid cells.
  EXPECT_NEAR(s.topo.signedVolume, solidCount(g) * g.cell * g.cell * g.cell, 1e-9) << what;
}

TEST(ManifoldVoxelBlock, RecognizesPinches) {
  EXPECT_TRUE(manifoldVoxelBlock(0));
  EXPECT_TRUE(manifoldVoxelBlock(255));
  EXPECT_TRUE(manifoldVoxelBlock(0b00000001));  // one cell
  EXPECT_TRUE(manifoldVoxelBlock(0b00000011));  // two face neighbours
  EXPECT_FALSE(manifoldVoxelBlock(0b00001001));  // cells 0 and 3 share only an edge
  EXPECT_FALSE(manifoldVoxelBlock(0b10000001));  // cells 0 and 7 share only a corner
  EXPECT_FALSE(manifoldVoxelBlock(0b01111110));  // the complement pinches at the corner
  EXPECT_TRUE(manifoldVoxelBlock(0b00001111));   // a slab
}

TEST(FloodFill, FillsTheCavityOfAHollowBoxAndLeaksThroughAHole) {
  VoxelGrid g = emptyGrid(7);
  for (int k = 1; k <= 5; ++k)
    for (int j = 1; j <= 5; ++j)
      for (int i = 1; i <= 5; ++i)
        if (i == 1 || i == 5 || j == 1 || j == 5 || k == 1 || k == 5) setFeature(g, i, j, k);
  EXPECT_EQ(floodFillOuter(g), 27);  // the 3x3x3 inside
  EXPECT_EQ(g.state[g.index(3, 3, 3)], kFilled);
  EXPECT_EQ(g.state[g.index(0, 0, 0)], kOuter);
  expectCleanSurface(g, "hollow box");

  VoxelGrid open = emptyGrid(7);
  open.state = g.state;
  for (uint8_t& s : open.state)
    if (s == kFilled) s = kEmpty;
  open.state[open.index(3, 3, 5)] = kEmpty;  // a hole in the lid
  EXPECT_EQ(floodFillOuter(open), 0);
  EXPECT_EQ(open.state[open.index(3, 3, 3)], kOuter);
}

TEST(VoxelSurface, EdgeOnlyContactIsRepaired) {
  VoxelGrid g = emptyGrid(6);
  setFeature(g, 2, 2, 2);
  setFeature(g, 3, 3, 2);
  const int64_t before = solidCount(g);
  EXPECT_FALSE(extract(g).topo.manifold());  // the pinched edge, before repair
  repair(g);
  EXPECT_EQ(g.state[g.index(2, 2, 2)], kFeature);
  EXPECT_EQ(g.state[g.index(3, 3, 2)], kFeature);
  EXPECT_EQ(solidCount(g), before + 1);  // one cell bridges the edge
  expectCleanSurface(g, "edge contact");
}

TEST(VoxelSurface, CornerOnlyContactIsRepaired) {
  VoxelGrid g = emptyGrid(6);
  setFeature(g, 2, 2, 2);
  setFeature(g, 3, 3, 3);
  EXPECT_FALSE(extract(g).topo.manifold());
  repair(g);
  EXPECT_EQ(solidCount(g), 4);  // two cells form a face-connected path
  expectCleanSurface(g, "corner contact");
}

TEST(VoxelSurface, PinchedComplementIsRepaired) {
  // A 2x2x2 block with two opposite corners missing: the empty cells touch only at corners.
  VoxelGrid g = emptyGrid(6);
  for (int b = 1; b < 7; ++b) setFeature(g, 2 + (b & 1), 2 + ((b >> 1) & 1), 2 + ((b >> 2) & 1));
  repair(g);
  expectCleanSurface(g, "pinched complement");
}

TEST(VoxelSurface, SeparatePiecesAreBridged) {
  VoxelGrid g = emptyGrid(12);
  setFeature(g, 2, 2, 2);
  setFeature(g, 9, 8, 7);
  floodFillOuter(g);
  EXPECT_EQ(countSolidComponents(g), 2);
  repair(g);
  EXPECT_EQ(countSolidComponents(g), 1);
  EXPECT_EQ(solidCount(g), 2 + 7 + 6 + 5 - 1);  // a shortest 6-connected path between them
  expectCleanSurface(g, "bridged pieces");
}

TEST(VoxelSurface, EveryTwoByTwoByTwoPatternGivesACleanSurface) {
  for (int pattern = 1; pattern < 256; ++pattern) {
    VoxelGrid g = emptyGrid(6);
    for (int b = 0; b < 8; ++b)
      if ((pattern >> b) & 1) setFeature(g, 2 + (b & 1), 2 + ((b >> 1) & 1), 2 + ((b >> 2) & 1));
    repair(g);
    for (int b = 0; b < 8; ++b)
      if ((pattern >> b) & 1) ASSERT_EQ(g.state[g.index(2 + (b & 1), 2 + ((b >> 1) & 1), 2 + ((b >> 2) & 1))], kFeature);
    expectCleanSurface(g, ("pattern " + std::to_string(pattern)).c_str());
  }
}

class RandomVoxels : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomVoxels, RepairedSetsGiveCleanSurfaces) {
  std::mt19937 rng(GetParam());
  for (int trial = 0; trial < 40; ++trial) {
    VoxelGrid g = emptyGrid(10);
    std::bernoulli_distribution on(0.08 + 0.02 * (trial % 10));
    std::vector<int64_t> features;
    for (int k = 2; k < 8; ++k)
      for (int j = 2; j < 8; ++j)
        for (int i = 2; i < 8; ++i)
          if (on(rng)) {
            setFeature(g, i, j, k);
            features.push_back(g.index(i, j, k));
          }
    if (features.empty()) continue;
    repair(g);
    for (int64_t c : features) ASSERT_EQ(g.state[c], kFeature);  // repair only adds cells
    expectCleanSurface(g, ("trial " + std::to_string(trial)).c_str());
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomVoxels, ::testing::Values(3u, 11u, 2009u),
                         [](const ::testing::TestParamInfo<unsigned>& info) {
                           return "seed" + std::to_string(info.param);
                         });

TEST(VoxelSurface, TouchingTheGridBoundaryStaysClosed) {
  VoxelGrid g = emptyGrid(3);
  for (uint8_t& s : g.state) s = kFeature;  // solid to the border: outside counts as empty
  repair(g);
  expectCleanSurface(g, "full grid");
}

}  // namespace
}  // namespace cagedeform
