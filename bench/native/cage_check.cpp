// evaluateCage on a generated torus (the grid of tests/support/torus.ts) against a cage
// generated for it: seconds (median of `runs`) and the figures, so a change in speed can be
// checked for an unchanged result. Prints one JSON object.
// Usage: bench_cage_check [runs] [around] [tube] [cageFaces] [generatorVersion]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cage/cage_quality.h"
#include "cage/generate_cage.h"
#include "cage/mesh_intersection.h"
#include "cage/surface_distance.h"
#include "cage/triangle_bvh.h"
#include "cage/winding_number.h"

using namespace cagedeform;

namespace {

TriangleMesh torus(int around, int tube) {
  TriangleMesh m;
  m.vertices.reserve(3 * size_t(around) * tube);
  for (int i = 0; i < around; ++i) {
    const double u = 2 * M_PI * i / around;
    for (int j = 0; j < tube; ++j) {
      const double v = 2 * M_PI * j / tube;
      const double r = 0.35 * (1 + 0.05 * std::sin(3 * u + 2 * v));
      m.vertices.push_back((1 + r * std::cos(v)) * std::cos(u));
      m.vertices.push_back((1 + r * std::cos(v)) * std::sin(u));
      m.vertices.push_back(r * std::sin(v));
    }
  }
  const auto id = [&](int i, int j) { return (i % around) * tube + (j % tube); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j)
      for (int k : {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)})
        m.triangles.push_back(k);
  return m;
}

std::vector<Triangle3> corners(const TriangleMesh& m) {
  std::vector<Triangle3> t(m.triangleCount());
  const auto p = [&](int v) { return Vec3(m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]); };
  for (int f = 0; f < m.triangleCount(); ++f)
    t[f] = {{p(m.triangles[3 * f]), p(m.triangles[3 * f + 1]), p(m.triangles[3 * f + 2])}};
  return t;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const int around = argc > 2 ? std::atoi(argv[2]) : 1000, tube = argc > 3 ? std::atoi(argv[3]) : 1000;
  const int faces = argc > 4 ? std::atoi(argv[4]) : 400;
  const TriangleMesh mesh = torus(around, tube);
  // The cage is generated for a coarser torus of the same shape (generation is not under test).
  CageParams params;
  params.targetFaces = faces;
  if (argc > 5) params.generatorVersion = std::atoi(argv[5]);
  TriangleMesh cage;
  CageTimings timings;
  if (generateCage(torus(std::min(around, 200), std::min(tube, 200)), params, cage, timings) != Status::Ok) return 1;
  std::vector<double> times;
  CageQuality q;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    if (evaluateCage(mesh, cage, q) != Status::Ok) return 1;
    times.push_back(seconds(start));
  }
  std::sort(times.begin(), times.end());
  // One run of the main steps alone (in the input frame), to see which dominates.
  std::vector<Vec3> points(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
    points[v] = Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
  auto t0 = std::chrono::steady_clock::now();
  TriangleBvh meshBvh, cageBvh;
  meshBvh.build(points, mesh.triangles);  // as evaluateCage builds it
  const double buildMesh = seconds(t0);
  cageBvh.build(corners(cage));
  t0 = std::chrono::steady_clock::now();
  int hits = 0;
  for (const Triangle3& t : corners(cage)) hits += countMeshHits(meshBvh, t, 1e-9);
  const double intersect = seconds(t0);
  t0 = std::chrono::steady_clock::now();
  int inside = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    int w = 0;
    windingNumberByRay(cageBvh, Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]), w);
    inside += w > 0;
  }
  const double winding = seconds(t0);
  const double tol = 1e-3 * meshBvh.bounds().diagonal();
  t0 = std::chrono::steady_clock::now();
  directedSurfaceDistance(points, mesh.triangles, meshBvh.ids(), cageBvh, tol);
  const double meshToCage = seconds(t0);
  t0 = std::chrono::steady_clock::now();
  directedSurfaceDistance(corners(cage), meshBvh, tol);
  const double cageToMesh = seconds(t0);
  std::fprintf(stderr, "phases (s): meshBvh %.3f, intersections %.3f (%d), inside %.3f (%d), meshToCage %.3f, cageToMesh %.3f\n",
               buildMesh, intersect, hits, winding, inside, meshToCage, cageToMesh);
  std::printf("{\"bench\": \"cage_check\", \"vertices\": %d, \"triangles\": %d, \"cageFaces\": %d, \"runs\": %d, "
              "\"medianSeconds\": %.3f, \"closed\": %s, \"manifold\": %s, \"outward\": %s, \"inside\": %.9f, "
              "\"intersections\": %d, \"selfIntersections\": %d, \"meanDistance\": %.9f, \"hausdorff\": %.9f, "
              "\"volumeRatio\": %.9f}\n",
              mesh.vertexCount(), mesh.triangleCount(), cage.triangleCount(), runs, times[times.size() / 2],
              q.closed ? "true" : "false", q.manifold ? "true" : "false", q.outward ? "true" : "false",
              q.insideFraction, q.intersections, q.selfIntersections, q.meanDistance, q.hausdorff, q.volumeRatio);
  return 0;
}
