#include "cage/cage_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "cage/enclosed_volume.h"
#include "cage/mesh_intersection.h"
#include "cage/normalize_coordinates.h"
#include "cage/surface_distance.h"
#include "cage/triangle_bvh.h"
#include "cage/triangle_intersection.h"
#include "cage/winding_number.h"
#include "common/mesh_topology.h"

namespace cagedeform {
namespace {

std::vector<Vec3> positions(const TriangleMesh& m) {
  std::vector<Vec3> p(m.vertexCount());
  for (int v = 0; v < m.vertexCount(); ++v) p[v] = Vec3(m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]);
  return p;
}

// The mesh's positions in `frame`, as toFrame computes them, without a copy of its triangles.
std::vector<Vec3> positionsInFrame(const TriangleMesh& m, const CoordinateFrame& frame) {
  std::vector<Vec3> p(m.vertexCount());
  for (int v = 0; v < m.vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) p[v][k] = (m.vertices[3 * v + k] - frame.centre[k]) / frame.diagonal;
  return p;
}

std::vector<Triangle3> corners(const TriangleMesh& m, const std::vector<Vec3>& p) {
  std::vector<Triangle3> t(m.triangleCount());
  for (int f = 0; f < m.triangleCount(); ++f)
    t[f] = {{p[m.triangles[3 * f]], p[m.triangles[3 * f + 1]], p[m.triangles[3 * f + 2]]}};
  return t;
}

}  // namespace

double touchTolerance(const TriangleMesh& mesh) {
  Aabb box;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    box.extend(Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]));
  return 1e-9 * box.diagonal();
}

Status validateMesh(const TriangleMesh& mesh) {
  if (mesh.vertices.size() % 3 != 0 || mesh.triangles.size() % 3 != 0) return Status::InvalidArgument;
  if (mesh.vertices.empty() || mesh.triangles.empty()) return Status::EmptyMesh;
  for (double x : mesh.vertices)
    if (!std::isfinite(x)) return Status::NonFiniteInput;
  const int32_t n = mesh.vertexCount();
  for (int32_t i : mesh.triangles)
    if (i < 0 || i >= n) return Status::InvalidArgument;
  return Status::Ok;
}

Status evaluateCage(const TriangleMesh& inputMesh, const TriangleMesh& inputCage, CageQuality& quality) {
  quality = CageQuality();
  Status status = validateMesh(inputMesh);
  if (status != Status::Ok) return status;
  status = validateMesh(inputCage);
  if (status != Status::Ok) return status;
  // Rated on copies centred at the mesh's box centre and scaled to unit diagonal, as
  // generateCage works, so that the predicates hold at any scale. A cage too large to scale
  // that way is rated in place.
  CoordinateFrame unit;
  status = boundingFrame(inputMesh, unit);
  if (status != Status::Ok) return status;
  // The mesh itself is not copied: only its positions are (meshV below), as a large mesh's
  // arrays would otherwise be held twice more.
  TriangleMesh cage;
  if (!toFrame(inputCage, unit, cage)) {
    unit = CoordinateFrame();
    toFrame(inputCage, unit, cage);
  }

  const TopologyReport topo =
      analyzeTopology(cage.vertices.data(), cage.vertexCount(), cage.triangles.data(), cage.triangleCount());
  quality.closed = topo.closed();
  quality.manifold = topo.manifold();
  quality.outward = topo.outward();

  const std::vector<Vec3> meshV = positionsInFrame(inputMesh, unit), cageV = positions(cage);
  const std::vector<Triangle3> cageT = corners(cage, cageV);
  TriangleBvh meshBvh, cageBvh;
  // The mesh's triangles live only in its tree (for a 2M-triangle mesh a second copy is 144 MB);
  // the sums and maxima below read them in the tree's order.
  meshBvh.build(meshV, inputMesh.triangles);
  const std::vector<Triangle3>& meshT = meshBvh.triangles();
  cageBvh.build(cageT);
  Aabb box;
  for (const Vec3& p : meshV) box.extend(p);
  const double tol = 1e-9 * box.diagonal();  // touchTolerance of the mesh in the unit frame

  for (const Triangle3& t : cageT) quality.intersections += countMeshHits(meshBvh, t, tol);
  for (int a = 0; a < cage.triangleCount(); ++a) {
    const Aabb box = triangleBounds(cageT[a]).inflated(tol);
    cageBvh.traverse([&](const Aabb& node) { return node.overlaps(box); },
                     [&](int32_t b, const Triangle3& tb) {
                       if (b > a && triangleBounds(tb).overlaps(box) &&
                           meshTrianglesIntersect(&cage.triangles[3 * a], cageT[a], &cage.triangles[3 * b], tb, tol))
                         ++quality.selfIntersections;
                       return true;
                     });
  }

  // A ray's signed crossing count is the winding number of any closed, oriented 2-cycle.
  const bool cycle = topo.closed() && topo.nonManifoldEdges == 0 && topo.consistentlyOriented() &&
                     topo.degenerateTriangles == 0;
  std::vector<std::array<int32_t, 3>> cageF(cage.triangleCount());
  for (int f = 0; f < cage.triangleCount(); ++f)
    cageF[f] = {cage.triangles[3 * f], cage.triangles[3 * f + 1], cage.triangles[3 * f + 2]};
  int inside = 0;
  for (const Vec3& q : meshV) {
    int winding = 0;
    const double w = cycle && windingNumberByRay(cageBvh, q, winding) ? winding : windingNumberDirect(cageV, cageF, q);
    inside += w >= 0.5;
  }
  quality.insideFraction = static_cast<double>(inside) / inputMesh.vertexCount();

  double sum = 0.0;
  for (const Vec3& p : cageV) sum += std::sqrt(meshBvh.squaredDistance(p));
  const double diagonal = box.diagonal();
  if (diagonal > 0.0) {
    quality.meanDistance = sum / cage.vertexCount() / diagonal;
    const double tolerance = kHausdorffTolerance * diagonal;
    // Mesh -> cage per mesh vertex (each measured once against the small cage tree), the
    // triangles in the mesh tree's order as before.
    quality.hausdorff = std::max(directedSurfaceDistance(meshV, inputMesh.triangles, meshBvh.ids(), cageBvh, tolerance),
                                 directedSurfaceDistance(cageT, meshBvh, tolerance)) /
                        diagonal;
  }
  const double meshVolume = std::abs(enclosedVolume(meshT));
  quality.volumeRatio = meshVolume > 0.0 ? enclosedVolume(cageT) / meshVolume : 0.0;
  return Status::Ok;
}

}  // namespace cagedeform
