// Automatic coarse bounding cages (Xian, Lin, Gao 2009, "Automatic cage generation by
// improved OBBs for mesh deformation"), made to truly enclose the mesh:
//  1. PCA frame (pca_frame.h; the world axes with a symmetry axis), box in that frame
//     enlarged by 2 % plus 2 empty cell layers;
//  2. cubic voxel grid with n = sqrt(#V * sparseness / 6) cells across the longest side, or,
//     for a target face count, the finest n whose voxel surface has at most 12x the target
//     (at most 10,000 triangles; generator version 6; 20x in versions 4-5): fine enough to
//     follow the mesh and keep limbs apart;
//  3. feature cells by exact triangle/box overlap (voxelize.h);
//  4. outer cells by flood fill, enclosed cells made solid (flood_fill.h); pinching edge or
//     corner contacts filled (manifold_voxels.h); solid pieces joined (bridge_components.h);
//  5. the boundary of the solid as a closed, outward 2-manifold (extract_surface.h);
//  6. implicit cotangent smoothing with the crossing guard (smooth_cage.h), with a target
//     (generator 3 on) a pull of those positions toward the mesh (pull_toward_mesh.h), then
//     per-vertex back-off toward the voxel positions until no cage triangle touches the mesh
//     or another cage triangle and every mesh vertex is inside (enclose_cage.h);
//  7. with a target, edge collapses down to it that keep all of that (simplify_cage.h), then
//     a shrink-wrap toward the mesh under the same checks (tighten_cage.h), from generator 5
//     shrinking edge flips (flip_cage.h) and another shrink-wrap, from generator 6 one that
//     also slides vertices along the mesh, from generator 7 rounds that move faces to where
//     the gap to the mesh is largest (redistribute_cage.h), from generator 8 a joint
//     optimisation of all vertex positions (optimize_cage.h) and a last sliding shrink-wrap.
// Deterministic: the same input gives a byte-identical cage. Timings use a steady clock and
// never influence the result.
#pragma once
#include "cage/cage_quality.h"
#include "cage/progress.h"
#include "common/status.h"
#include "common/triangle_mesh.h"

namespace cagedeform {

// Generator versions: the same mesh and settings give the same cage under one version, so a
// share link that names a generated cage by its settings and version rebuilds it exactly.
//   1: target path from a voxel surface of 3x the target faces; shrink-wrap to 0.1 of the mean
//      edge in 4 sweeps, a refused step halved up to twice (the generator before 2026-12-15);
//   2: 30x the target faces (at most 15,000); 0.02 of the mean edge, 8 sweeps, up to 4 halvings
//      (the generator of 2026-12-15 before generator 3);
//   3: as 2, but the smoothed fine cage is pulled toward the mesh (to 0.5 of its mean edge)
//      before the enclosure back-off, and the shrink-wrap tries the line to the nearest mesh
//      point before the normal (the generator of 2026-12-15 before generator 4);
//   4: as 3 from a voxel surface of 20x the target faces (at most 10,000), pulled to 0.4 of
//      its mean edge (about the same distance as 3's finer surface at 0.5), shrink-wrapped in
//      4 sweeps: about as tight as 3, in about two thirds of the time;
//   5: as 4, but s_F only chooses the face count (that of the voxel surface at s_F's
//      resolution, what versions 1-4 returned), and the cage is then made as for that target;
//      after the shrink-wrap, edge flips that shrink the cage (flip_cage.h) and one more
//      shrink-wrap (not with a symmetry axis); the touch tolerance covers the rounding of
//      meshes far from the origin; the symmetry option (CageParams::symmetryAxis) exists from
//      this version on.
//   6: as 5 from a voxel surface of 12x the target faces (at most 10,000), and the last
//      shrink-wrap (after the flips, or after the first one with a symmetry axis) also slides
//      vertices that cannot move inward nearly along their tangent plane (tighten_cage.h) in 2
//      sweeps: tighter at every size (the slides), and faster up to 800 faces (the smaller
//      fine surface); see docs/cage-generator.md.
//   7: as 6, then up to 2 rounds that redistribute the face budget (redistribute_cage.h:
//      split the 5 % of edges with the largest gap, shrink-wrap, flip, collapse back to the
//      target, shrink-wrap; a round is kept only when the volume went down), not with a
//      symmetry axis. Selectable, not the default: at 300 faces it is tighter on most meshes
//      (armadillo volume ratio 1.36 -> 1.31) but takes about twice as long and does not bring
//      knight under 1.30 (docs/cage-generator.md).
//   8: as 7, then up to 10 iterations of a joint optimisation of the vertex positions
//      (optimize_cage.h: descent steps on the volume projected onto the linearised clearance
//      to the mesh, validated exactly with backtracking) and one more sliding shrink-wrap, not
//      with a symmetry axis. Selectable, not the default: tighter than 7 at every size
//      (armadillo at 300 faces 1.30), but about 3.7 times as slow as 6 (docs/cage-generator.md).
constexpr int kCageGeneratorVersion = 6;     // the default
constexpr int kCageGeneratorMaxVersion = 8;  // the newest one
constexpr int kCageGeneratorMinVersion = 1;

struct CageParams {
  double sparseness = 0.5;  // s_F of the paper, used when targetFaces == 0; in (0, 100]
  int targetFaces = 0;      // > 0: aim for this many cage triangles (e.g. 300-2000)
  int smoothIterations = 2; // implicit smoothing steps, 0..100
  double lambda = 0.5;      // smoothing step, >= 0
  int generatorVersion = kCageGeneratorVersion;  // kCageGeneratorMinVersion..kCageGeneratorMaxVersion
  // 0, 1, 2: a cage symmetric about the plane through the mesh's bounding-box centre normal to
  // world axis x, y or z (mirror_symmetry.h; generator 5 on), enclosing the mesh and its
  // reflection; -1: none.
  int symmetryAxis = -1;
};

// Seconds per step, in this order across the C ABI. `extract` includes building the mesh BVH,
// `voxelize`/`floodFill` sum over the resolutions tried for a target, `simplify` includes the
// shrink-wrap.
struct CageTimings {
  double pca = 0, voxelize = 0, floodFill = 0, extract = 0, smooth = 0, enclose = 0, simplify = 0, total = 0;
};

// Step indices passed to the progress callback.
enum CageStep : int {
  kStepPca = 0,
  kStepVoxelize = 1,
  kStepFloodFill = 2,
  kStepExtract = 3,
  kStepSmooth = 4,
  kStepEnclose = 5,
  kStepSimplify = 6,
};

// Step names by index: exported (cd_cage_step_name), the source of the TypeScript names.
inline constexpr const char* kCageStepNames[] = {"pca", "voxelize", "floodFill", "extract", "smooth", "enclose", "simplify"};
inline constexpr int kCageStepCount = static_cast<int>(sizeof(kCageStepNames) / sizeof(kCageStepNames[0]));
static_assert(kCageStepCount == kStepSimplify + 1, "one name per step");

// Largest grid resolution (cells across the longest side); bounds memory and time.
constexpr int kMaxCageCells = 256;

// @param[in]  mesh      triangle mesh to enclose (open meshes and several pieces are fine)
// @param[in]  params    see CageParams
// @param[out] cage      closed, manifold, outward cage enclosing every mesh vertex, touching
//                       neither the mesh nor itself
// @param[out] timings   seconds per step
// @param[in]  progress  optional; returning false cancels
// @param[out] cageSide  optional: the cage side of the cage check of the result, what
//                       evaluateCage(mesh, cage, *cageSide, {kCageQualityCageSide, true}) gives
//                       bit for bit, measured through the generator's own tree of the mesh (so
//                       the check need not build it again: for 2M triangles ~0.4 GB and 0.35 s)
// @return Ok, EmptyMesh, NonFiniteInput (also when the bounding box or the cage around it does
//         not fit in a double), InvalidArgument (bad indices or parameters),
//         Cancelled, or InternalError (a factorization failed)
Status generateCage(const TriangleMesh& mesh, const CageParams& params, TriangleMesh& cage, CageTimings& timings,
                    ProgressCallback progress = nullptr, void* context = nullptr, CageQuality* cageSide = nullptr);

}  // namespace cagedeform
