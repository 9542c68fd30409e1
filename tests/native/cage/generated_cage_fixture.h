// A fixture mesh with a generator-6 cage in the editing steps' form (positions, triangle
// triples, the mesh's tree and one representative per mesh piece), the input of the tests of
// the steps that run after generator 6's pipeline (redistribute_cage.h, optimize_cage.h).
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "cage/generate_cage.h"
#include "cage/mesh_components.h"
#include "cage/triangle_bvh.h"
#include "test_support.h"

namespace cagedeform::testing {

struct GeneratedCage {
  TriangleMesh mesh, cage;
  std::vector<Vec3> V;
  std::vector<std::array<int32_t, 3>> F;
  TriangleBvh bvh;
  std::vector<Vec3> reps;
};

inline GeneratedCage generatedCage(const char* name, int faces) {
  GeneratedCage g;
  g.mesh = readObj(fixturePath(name));
  CageParams params;
  params.targetFaces = faces;
  params.generatorVersion = 6;
  CageTimings timings;
  EXPECT_EQ(generateCage(g.mesh, params, g.cage, timings), Status::Ok);
  std::vector<Vec3> points(g.mesh.vertexCount());
  for (int v = 0; v < g.mesh.vertexCount(); ++v)
    points[v] = Vec3(g.mesh.vertices[3 * v], g.mesh.vertices[3 * v + 1], g.mesh.vertices[3 * v + 2]);
  for (int v = 0; v < g.cage.vertexCount(); ++v)
    g.V.emplace_back(g.cage.vertices[3 * v], g.cage.vertices[3 * v + 1], g.cage.vertices[3 * v + 2]);
  for (int f = 0; f < g.cage.triangleCount(); ++f)
    g.F.push_back({g.cage.triangles[3 * f], g.cage.triangles[3 * f + 1], g.cage.triangles[3 * f + 2]});
  g.bvh.build(points, g.mesh.triangles);
  for (int32_t v : componentRepresentatives(g.mesh.vertexCount(), g.mesh.triangles)) g.reps.push_back(points[v]);
  return g;
}

}  // namespace cagedeform::testing
