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

namespace {

// What both halves of the report start from: the cage in the mesh's unit frame, its topology
// and tree, the mesh's positions in that frame.
struct Rating {
  TriangleMesh cage;
  TopologyReport topo;
  std::vector<Vec3> meshV, cageV;
  std::vector<Triangle3> cageT;
  TriangleBvh cageBvh;
  double tol = 0.0, diagonal = 0.0;
  bool inUnitFrame = true;  // false: a cage too large for the mesh's unit frame, rated in place
};

Status prepareRating(const TriangleMesh& inputMesh, const TriangleMesh& inputCage, Rating& r) {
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
  // The mesh itself is not copied: only its positions are (meshV), as a large mesh's arrays
  // would otherwise be held twice more.
  if (!toFrame(inputCage, unit, r.cage)) {
    r.inUnitFrame = false;
    unit = CoordinateFrame();
    toFrame(inputCage, unit, r.cage);
  }
  r.topo = analyzeTopology(r.cage.vertices.data(), r.cage.vertexCount(), r.cage.triangles.data(), r.cage.triangleCount());
  r.meshV = positionsInFrame(inputMesh, unit);
  r.cageV = positions(r.cage);
  r.cageT = corners(r.cage, r.cageV);
  r.cageBvh.build(r.cageT);
  Aabb box;
  for (const Vec3& p : r.meshV) box.extend(p);
  r.diagonal = box.diagonal();
  r.tol = 1e-9 * r.diagonal;  // touchTolerance of the mesh in the unit frame
  return Status::Ok;
}

// Intersections, mean distance, cage -> mesh distance, volume ratio: through the mesh's tree.
// The mesh's triangles live only in its tree (for a 2M-triangle mesh a second copy is 144 MB);
// the sums and maxima below read them in the tree's order.
void rateCageSide(const TriangleBvh& meshBvh, const Rating& r, bool generated, CageQuality& quality) {
  const TriangleMesh& cage = r.cage;
  if (!generated) {
    for (const Triangle3& t : r.cageT) quality.intersections += countMeshHits(meshBvh, t, r.tol);
    for (int a = 0; a < cage.triangleCount(); ++a) {
      const Aabb box = triangleBounds(r.cageT[a]).inflated(r.tol);
      r.cageBvh.traverse([&](const Aabb& node) { return node.overlaps(box); },
                         [&](int32_t b, const Triangle3& tb) {
                           if (b > a && triangleBounds(tb).overlaps(box) &&
                               meshTrianglesIntersect(&cage.triangles[3 * a], r.cageT[a], &cage.triangles[3 * b], tb, r.tol))
                             ++quality.selfIntersections;
                           return true;
                         });
    }
  }
  double sum = 0.0;
  for (const Vec3& p : r.cageV) sum += std::sqrt(meshBvh.squaredDistance(p));
  if (r.diagonal > 0.0) {
    quality.meanDistance = sum / cage.vertexCount() / r.diagonal;
    quality.hausdorff = directedSurfaceDistance(r.cageT, meshBvh, kHausdorffTolerance * r.diagonal) / r.diagonal;
  }
  const double meshVolume = std::abs(enclosedVolume(meshBvh.triangles()));
  quality.volumeRatio = meshVolume > 0.0 ? enclosedVolume(r.cageT) / meshVolume : 0.0;
}

// Inside fraction and mesh -> cage distance: through the cage's tree only.
void rateMeshSide(const TriangleMesh& inputMesh, const Rating& r, bool generated, CageQuality& quality) {
  if (generated) {
    quality.insideFraction = 1.0;
  } else {
    // A ray's signed crossing count is the winding number of any closed, oriented 2-cycle.
    const TopologyReport& topo = r.topo;
    const bool cycle = topo.closed() && topo.nonManifoldEdges == 0 && topo.consistentlyOriented() &&
                       topo.degenerateTriangles == 0;
    std::vector<std::array<int32_t, 3>> cageF(r.cage.triangleCount());
    for (int f = 0; f < r.cage.triangleCount(); ++f)
      cageF[f] = {r.cage.triangles[3 * f], r.cage.triangles[3 * f + 1], r.cage.triangles[3 * f + 2]};
    int inside = 0;
    for (const Vec3& q : r.meshV) {
      int winding = 0;
      const double w = cycle && windingNumberByRay(r.cageBvh, q, winding) ? winding : windingNumberDirect(r.cageV, cageF, q);
      inside += w >= 0.5;
    }
    quality.insideFraction = static_cast<double>(inside) / inputMesh.vertexCount();
  }
  // Per mesh vertex, each measured once against the small cage tree, the triangles in input order.
  if (r.diagonal > 0.0)
    quality.hausdorff =
        directedSurfaceDistance(r.meshV, inputMesh.triangles, {}, r.cageBvh, kHausdorffTolerance * r.diagonal) / r.diagonal;
}

// evaluateCage, with the cage side through `meshTree` when it is given and the rating is in the
// unit frame that tree was built in (else through a tree built here).
Status evaluate(const TriangleMesh& inputMesh, const TriangleMesh& inputCage, CageQuality& quality,
                const CageCheckOptions& options, const TriangleBvh* meshTree) {
  quality = CageQuality();
  if (options.parts < 1 || options.parts > kCageQualityAll) return Status::InvalidArgument;
  Rating r;
  const Status status = prepareRating(inputMesh, inputCage, r);
  if (status != Status::Ok) return status;
  quality.closed = r.topo.closed();
  quality.manifold = r.topo.manifold();
  quality.outward = r.topo.outward();
  CageQuality cageSide = quality, meshSide = quality;
  if (options.parts & kCageQualityCageSide) {
    TriangleBvh built;
    if (!meshTree || !r.inUnitFrame) built.build(r.meshV, inputMesh.triangles);
    rateCageSide(meshTree && r.inUnitFrame ? *meshTree : built, r, options.generatedForMesh, cageSide);
  }
  if (options.parts & kCageQualityMeshSide) rateMeshSide(inputMesh, r, options.generatedForMesh, meshSide);
  quality = cageSide;
  quality.insideFraction = meshSide.insideFraction;
  quality.hausdorff = std::max(cageSide.hausdorff, meshSide.hausdorff);
  return Status::Ok;
}

}  // namespace

Status evaluateCage(const TriangleMesh& inputMesh, const TriangleMesh& inputCage, CageQuality& quality,
                    const CageCheckOptions& options) {
  return evaluate(inputMesh, inputCage, quality, options, nullptr);
}

Status evaluateCageSide(const TriangleMesh& mesh, const TriangleMesh& cage, const TriangleBvh& meshTree,
                        bool generatedForMesh, CageQuality& quality) {
  return evaluate(mesh, cage, quality, {kCageQualityCageSide, generatedForMesh}, &meshTree);
}

}  // namespace cagedeform
