#include "cage/cage_contacts.h"

#include <algorithm>

#include "cage/cage_quality.h"
#include "cage/mesh_intersection.h"
#include "cage/winding_number.h"
#include "common/mesh_topology.h"

namespace cagedeform {

Status CageContacts::prepare(const TriangleMesh& mesh) {
  prepared_ = false;
  Status status = validateMesh(mesh);
  if (status != Status::Ok) return status;
  status = boundingFrame(mesh, frame_);
  if (status != Status::Ok) return status;
  meshV_.resize(mesh.vertexCount());
  Aabb box;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    for (int k = 0; k < 3; ++k) meshV_[v][k] = (mesh.vertices[3 * v + k] - frame_.centre[k]) / frame_.diagonal;
    box.extend(meshV_[v]);
  }
  meshBvh_.build(meshV_, mesh.triangles);
  tol_ = 1e-9 * box.diagonal();
  lastV_.clear();
  lastF_.clear();
  prepared_ = true;
  return Status::Ok;
}

Status CageContacts::check(const TriangleMesh& input, std::vector<uint8_t>& outside, std::vector<uint8_t>& crossing, bool incremental) {
  if (!prepared_) return Status::InvalidArgument;
  const Status status = validateMesh(input);
  if (status != Status::Ok) return status;
  const int nV = input.vertexCount(), nF = input.triangleCount();
  std::vector<Vec3> V(nV);
  for (int v = 0; v < nV; ++v)
    for (int k = 0; k < 3; ++k) V[v][k] = (input.vertices[3 * v + k] - frame_.centre[k]) / frame_.diagonal;
  std::vector<Triangle3> T(nF);
  for (int f = 0; f < nF; ++f) T[f] = {{V[input.triangles[3 * f]], V[input.triangles[3 * f + 1]], V[input.triangles[3 * f + 2]]}};

  const bool same = incremental && lastF_ == input.triangles && static_cast<int>(lastV_.size()) == nV;
  std::vector<char> movedVertex(nV, 1);
  if (same)
    for (int v = 0; v < nV; ++v) movedVertex[v] = V[v] != lastV_[v];
  Aabb region;  // old and new corners of the moved triangles
  if (!same) {
    crossing_.assign(nF, 0);
    outside_.assign(meshV_.size(), 0);
  }
  MeshContactQuery contacts(meshBvh_);
  for (int f = 0; f < nF; ++f) {
    const int32_t* c = &input.triangles[3 * f];
    if (same && !movedVertex[c[0]] && !movedVertex[c[1]] && !movedVertex[c[2]]) continue;
    crossing_[f] = contacts.hits(T[f], tol_) ? 1 : 0;
    for (int k = 0; k < 3; ++k) {
      region.extend(V[c[k]]);
      if (same) region.extend(lastV_[c[k]]);
    }
  }

  const TopologyReport topo = analyzeTopology(input.vertices.data(), nV, input.triangles.data(), nF);
  const bool cycle = topo.closed() && topo.nonManifoldEdges == 0 && topo.consistentlyOriented() && topo.degenerateTriangles == 0;
  TriangleBvh cageBvh;
  cageBvh.build(T);
  std::vector<std::array<int32_t, 3>> F(nF);
  for (int f = 0; f < nF; ++f) F[f] = {input.triangles[3 * f], input.triangles[3 * f + 1], input.triangles[3 * f + 2]};
  const Aabb box = region.inflated(tol_);
  lastTested_ = 0;
  for (size_t p = 0; p < meshV_.size(); ++p) {
    if (same && !box.contains(meshV_[p])) continue;
    ++lastTested_;
    int winding = 0;
    const double w = cycle && windingNumberByRay(cageBvh, meshV_[p], winding) ? winding : windingNumberDirect(V, F, meshV_[p]);
    outside_[p] = w < 0.5 ? 1 : 0;
  }
  lastV_ = std::move(V);
  lastF_ = input.triangles;
  outside = outside_;
  crossing = crossing_;
  return Status::Ok;
}

}  // namespace cagedeform
