// Quality of a cage for a mesh: topology, enclosure, intersections and tightness. Works for
// any cage (also broken or hand-made ones), so reference cages can be compared with ours.
#pragma once
#include "common/status.h"
#include "common/triangle_mesh.h"

namespace cagedeform {

struct CageQuality {
  bool closed = false;    // no boundary edges
  bool manifold = false;  // edge- and vertex-manifold, no degenerate triangles
  bool outward = false;   // consistently oriented with positive volume
  double insideFraction = 0.0;  // mesh vertices with cage winding number >= 0.5
  int intersections = 0;        // intersecting (cage triangle, mesh triangle) pairs
  int selfIntersections = 0;    // pairs of cage triangles meeting beyond shared corners/edges
  // Tightness, all lengths over the mesh's bounding-box diagonal:
  double meanDistance = 0.0;  // mean distance from a cage vertex to the mesh surface
  double hausdorff = 0.0;     // max of the surface-to-surface distances mesh -> cage and cage -> mesh,
                              // within kHausdorffTolerance below the true value (surface_distance.h)
  // Cage volume over mesh volume, both by the divergence theorem about the mesh's box centre
  // (enclosed_volume.h; for an open mesh, the volume of it closed by cones to that centre);
  // 0 when the mesh encloses no volume.
  double volumeRatio = 0.0;
};

// Absolute accuracy of CageQuality::hausdorff (relative to the diagonal).
constexpr double kHausdorffTolerance = 1e-3;

// Distance (length) below which a cage and a mesh count as touching: 1e-9 of the mesh's
// bounding-box diagonal. Generation and evaluation use the same value.
double touchTolerance(const TriangleMesh& mesh);

// Checks vertex/index ranges and finiteness of a mesh.
// @return Ok, InvalidArgument (bad sizes or indices), NonFiniteInput or EmptyMesh
Status validateMesh(const TriangleMesh& mesh);

// The two halves of the report, which can be measured apart (e.g. on two threads) and merged
// (web/core/cage.ts mergeCageQuality: the cage side's figures, the mesh side's inside fraction,
// the larger `hausdorff`): each figure is then what one evaluation of both gives, bit for bit.
//   kCageQualityCageSide: topology, cage/mesh and cage/cage intersections, mean distance, the
//     cage -> mesh distance (as `hausdorff`), volume ratio: these build the mesh's BVH;
//   kCageQualityMeshSide: topology, inside fraction, the mesh -> cage distance (as `hausdorff`):
//     these need only the cage's BVH and the mesh's positions.
enum CageQualityPart : int { kCageQualityCageSide = 1, kCageQualityMeshSide = 2, kCageQualityAll = 3 };

struct CageCheckOptions {
  int parts = kCageQualityAll;  // a CageQualityPart or both; the other half's figures stay at their defaults
  // The cage is generateCage's output for this very mesh, which guarantees (generate_cage.h) that
  // it encloses every mesh vertex and touches neither the mesh nor itself: insideFraction is
  // then 1 and both intersection counts 0 without measuring them (the ray casts and the
  // triangle pair tests). Topology and tightness are measured as always.
  bool generatedForMesh = false;
};

// Winding numbers by ray crossings through a BVH when the cage is closed and consistently
// oriented, by summing solid angles otherwise; intersections through a BVH of the mesh.
// @param[in]  mesh     the enclosed mesh
// @param[in]  cage     the cage to rate
// @param[out] quality  the figures above (those of options.parts)
// Both are rated after translating by the mesh's bounding-box centre and scaling by 1 / its
// diagonal, so the figures do not depend on the magnitude of the coordinates.
// @return Ok, the validation status of mesh or cage, NonFiniteInput when the mesh's bounding
//         box does not fit in a double, or InvalidArgument for parts outside kCageQualityAll
Status evaluateCage(const TriangleMesh& mesh, const TriangleMesh& cage, CageQuality& quality,
                    const CageCheckOptions& options = {});

class TriangleBvh;

// evaluateCage(mesh, cage, quality, {kCageQualityCageSide, generatedForMesh}) with the mesh's
// tree given instead of built: `meshTree` must be the tree that half builds (the mesh's
// triangles over its positions in the unit frame of boundingFrame(mesh), as generateCage
// builds it for a mesh without a mirror), and then the result is the same bit for bit.
Status evaluateCageSide(const TriangleMesh& mesh, const TriangleMesh& cage, const TriangleBvh& meshTree,
                        bool generatedForMesh, CageQuality& quality);

}  // namespace cagedeform
