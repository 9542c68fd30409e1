#include "cage/shrink_region.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "cage/cage_quality.h"
#include "cage/flip_cage.h"
#include "cage/mesh_components.h"
#include "cage/mesh_intersection.h"
#include "cage/tighten_cage.h"
#include "cage/winding_number.h"

namespace cagedeform {
namespace {

constexpr double kFlipMinQuality = 0.2;  // least quality of a face a flip makes (as the generator's)

// Every directed edge once and its reverse once: closed, manifold edges, one orientation.
Status checkCageTopology(const std::vector<std::array<int32_t, 3>>& F) {
  std::vector<std::pair<int32_t, int32_t>> edges;
  edges.reserve(3 * F.size());
  for (const auto& f : F)
    for (int k = 0; k < 3; ++k) edges.push_back({f[k], f[(k + 1) % 3]});
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].first == edges[i].second) return Status::NonManifoldCage;
    if (i > 0 && edges[i] == edges[i - 1]) return Status::NonManifoldCage;
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(edges[i].second, edges[i].first)))
      return Status::OpenCage;
  }
  return Status::Ok;
}

std::vector<Vec3> pointsOf(const std::vector<double>& xyz) {
  std::vector<Vec3> P(xyz.size() / 3);
  for (size_t v = 0; v < P.size(); ++v) P[v] = Vec3(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
  return P;
}

// Triangles with a movable corner, and their mean edge length (each side once per triangle).
std::vector<int32_t> regionFaces(const std::vector<Vec3>& V, const std::vector<std::array<int32_t, 3>>& F,
                                 const std::vector<uint8_t>& movable, double& meanEdge) {
  std::vector<int32_t> faces;
  double sum = 0.0;
  for (int32_t f = 0; f < static_cast<int32_t>(F.size()); ++f) {
    if (!movable[F[f][0]] && !movable[F[f][1]] && !movable[F[f][2]]) continue;
    faces.push_back(f);
    for (int k = 0; k < 3; ++k) sum += (V[F[f][k]] - V[F[f][(k + 1) % 3]]).norm();
  }
  meanEdge = faces.empty() ? 0.0 : sum / (3.0 * faces.size());
  return faces;
}

}  // namespace

Status shrinkRegion(const TriangleMesh& mesh, const std::vector<uint8_t>& movable, TriangleMesh& cage,
                    const RegionShrinkOptions& options, RegionShrinkResult& result, const Progress& progress) {
  result = RegionShrinkResult();
  Status status = validateMesh(mesh);
  if (status == Status::Ok) status = validateMesh(cage);
  if (status != Status::Ok) return status;
  if (movable.size() != static_cast<size_t>(cage.vertexCount()) || !(options.clearance >= 0.0) || options.sweeps < 0 ||
      options.halvings < 0)
    return Status::InvalidArgument;
  std::vector<Vec3> V = pointsOf(cage.vertices);
  std::vector<std::array<int32_t, 3>> F(cage.triangleCount());
  for (size_t f = 0; f < F.size(); ++f) F[f] = {cage.triangles[3 * f], cage.triangles[3 * f + 1], cage.triangles[3 * f + 2]};
  status = checkCageTopology(F);
  if (status != Status::Ok) return status;

  const std::vector<Vec3> meshPoints = pointsOf(mesh.vertices);
  TriangleBvh meshBvh;
  meshBvh.build(meshPoints, mesh.triangles);
  const double tolerance = touchTolerance(mesh);
  double meanEdge = 0.0;
  const std::vector<int32_t> faces = regionFaces(V, F, movable, meanEdge);
  // The checks keep a valid cage valid: refuse a region that is not clear of the mesh, and a
  // cage that already leaves a mesh piece outside.
  MeshContactQuery contacts(meshBvh);
  for (int32_t f : faces)
    if (contacts.hits(Triangle3{{V[F[f][0]], V[F[f][1]], V[F[f][2]]}}, tolerance)) ++result.touchingFaces;
  std::vector<Vec3> representatives;
  for (int32_t v : componentRepresentatives(mesh.vertexCount(), mesh.triangles)) {
    representatives.push_back(meshPoints[v]);
    if (!(windingNumberDirect(V, F, meshPoints[v]) > 0.5)) ++result.outsidePieces;
  }
  if (result.refused() || faces.empty()) return Status::Ok;

  TightenOptions tighten;
  tighten.clearance = options.clearance * meanEdge;
  tighten.sweeps = options.sweeps;
  tighten.halvings = options.halvings;
  tighten.towardNearest = true;
  tighten.movable = &movable;
  TightenStats stats;
  const int rounds = std::max(0, options.flipRounds);
  const double share = 1.0 / (1 + 2 * rounds);
  status = tightenCage(meshBvh, representatives, tolerance, tighten, V, F, stats, progress.part(0.0, share));
  result.moves = stats.moves;
  for (int round = 0; round < rounds && status == Status::Ok; ++round) {
    const double from = share * (1 + 2 * round);
    FlipStats flips;
    status = flipToShrink(meshBvh, representatives, tolerance, kFlipMinQuality, 4, V, F, flips,
                          progress.part(from, from + share), &movable);
    result.flips += flips.flips;
    if (status == Status::Ok)
      status = tightenCage(meshBvh, representatives, tolerance, tighten, V, F, stats, progress.part(from + share, from + 2 * share));
    result.moves += stats.moves;
  }
  if (status != Status::Ok || !progress.report(1.0)) return status == Status::Ok ? Status::Cancelled : status;
  for (size_t v = 0; v < V.size(); ++v)
    if (movable[v])
      for (int k = 0; k < 3; ++k) cage.vertices[3 * v + k] = V[v][k];
  for (size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) cage.triangles[3 * f + k] = F[f][k];
  return Status::Ok;
}

}  // namespace cagedeform
