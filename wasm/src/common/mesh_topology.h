// Edge-based checks of a triangle mesh: closed, edge-manifold, consistently oriented,
// vertex-manifold, and the sign of its enclosed volume (outward = positive).
#pragma once
#include <cstdint>

namespace cagedeform {

struct TopologyReport {
  int boundaryEdges = 0;        // undirected edges used by exactly one triangle
  int nonManifoldEdges = 0;     // undirected edges used by three or more triangles
  int inconsistentEdges = 0;    // edges traversed twice in the same direction
  int nonManifoldVertices = 0;  // vertices whose triangle fan is not a single disc/cycle
  int degenerateTriangles = 0;  // triangles with a repeated vertex index
  int components = 0;           // edge-connected triangle components
  double signedVolume = 0.0;    // divergence-theorem volume; > 0 when faces point outward

  bool closed() const { return boundaryEdges == 0; }
  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0 && degenerateTriangles == 0; }
  bool consistentlyOriented() const { return inconsistentEdges == 0; }
  bool outward() const { return consistentlyOriented() && signedVolume > 0.0; }
};

// @param[in] vertices   #V by 3 row-major positions
// @param[in] triangles  #T by 3 row-major 0-based indices, all < vertexCount (checked by caller)
TopologyReport analyzeTopology(const double* vertices, int vertexCount, const int32_t* triangles,
                               int triangleCount);

}  // namespace cagedeform
