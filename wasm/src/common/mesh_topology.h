// Edge-based checks of a triangle mesh: closed, edge-manifold, consistently oriented,
// vertex-manifold, the sign of its enclosed volume (outward = positive), and the geometric
// degeneracies that make a closed mesh useless as a cage: faces without area, no volume.
// "Zero" is relative to the bounding-box diagonal d of the vertices: a face is without area
// when |(b - a) x (c - a)| <= kFlatTolerance * d^2, the mesh without volume when
// |volume| <= kFlatTolerance * d^3. Both are computed on coordinates divided by d, so they hold
// at any scale a double can hold (no overflow near 1e200, no underflow near 1e-200).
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
  int zeroAreaTriangles = 0;    // distinct-index triangles without area (collinear corners)
  int unusedVertices = 0;       // vertices no triangle uses
  double signedVolume = 0.0;    // divergence-theorem volume; > 0 when faces point outward
  double diagonal = 0.0;        // bounding-box diagonal of all vertices
  double relativeVolume = 0.0;  // the volume of the mesh scaled to unit diagonal

  bool closed() const { return boundaryEdges == 0; }
  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0 && degenerateTriangles == 0; }
  bool consistentlyOriented() const { return inconsistentEdges == 0; }
  bool outward() const { return consistentlyOriented() && volumeSign() > 0; }
  // +1 outward, -1 inward, 0 without volume (within the tolerance).
  int volumeSign() const;
};

inline constexpr double kFlatTolerance = 1e-12;

// @param[in] vertices   #V by 3 row-major positions
// @param[in] triangles  #T by 3 row-major 0-based indices, all < vertexCount (checked by caller)
TopologyReport analyzeTopology(const double* vertices, int vertexCount, const int32_t* triangles,
                               int triangleCount);

}  // namespace cagedeform
