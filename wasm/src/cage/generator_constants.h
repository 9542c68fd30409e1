// What differs between generator versions (CageParams::generatorVersion, generate_cage.h):
// one row per version, never changed once released (tests/native/cage/generator_versions_test.cpp).
#pragma once
#include <cstdint>

#include "cage/generate_cage.h"

namespace cagedeform {

// What differs between generator versions (see CageParams::generatorVersion).
struct GeneratorConstants {
  // Voxel cage faces per target face before simplifying, up to a cap (0: none): a fine voxel
  // surface follows the mesh closely and keeps limbs apart; the simplification's cost grows with it.
  int targetOversampling;
  int64_t maxVoxelFaces;
  double clearance;  // shrink-wrap clearance, relative to the mean cage edge
  int tightenSweeps;
  int tightenHalvings;  // times a refused shrink-wrap step is halved and retried
  bool towardNearest;   // the shrink-wrap tries the straight line to the nearest mesh point first
  // With a target: the smoothed voxel cage is pulled toward the mesh to this fraction of its
  // mean edge before the enclosure back-off (pull_toward_mesh.h); 0: not.
  double pullClearance;
  // Without a target, s_F only chooses the face count (that of the voxel surface at the old
  // resolution n = sqrt(#V s_F / 6)), and the cage is made as for that target; false: the old
  // loose pipeline (the smoothed voxel surface itself).
  bool sparsenessAsTarget;
  // The touch tolerance covers the rounding of mapping the cage back from the normalized frame
  // (a mesh far from the origin: relative error of about eps * |centre| / diagonal there).
  bool roundingTolerance;
  // Rounds of edge flips that shrink the coarse cage, each followed by another shrink-wrap
  // (flip_cage.h); 0: none. Not with a symmetry axis (a flip has no mirrored partner yet).
  int flipRounds;
  // > 0: the last shrink-wrap also slides vertices that cannot move inward (TightenOptions::
  // slide, this fraction of their mean edge), in `slideSweeps` sweeps; 0: it does not.
  double slide;
  int slideSweeps;
  // Rounds of face-budget redistribution after the last shrink-wrap (redistribute_cage.h), each
  // splitting this fraction of the target count of edges; 0: none. Not with a symmetry axis.
  int redistributeRounds;
  double redistributeSplit;
  // Iterations of the joint optimisation of the vertex positions after everything else
  // (optimize_cage.h), followed by one more sliding shrink-wrap; 0: none. Not with a
  // symmetry axis.
  int optimizeIterations;
};
inline constexpr GeneratorConstants kGenerators[] = {
    {3, 0, 0.1, 4, 2, false, 0.0, false, false, 0, 0.0, 0, 0, 0.0, 0},        // version 1
    {30, 15000, 0.02, 8, 4, false, 0.0, false, false, 0, 0.0, 0, 0, 0.0, 0},  // version 2
    {30, 15000, 0.02, 8, 4, true, 0.5, false, false, 0, 0.0, 0, 0, 0.0, 0},   // version 3
    {20, 10000, 0.02, 4, 4, true, 0.4, false, false, 0, 0.0, 0, 0, 0.0, 0},   // version 4
    {20, 10000, 0.02, 4, 4, true, 0.4, true, true, 1, 0.0, 0, 0, 0.0, 0},     // version 5
    {12, 10000, 0.02, 4, 4, true, 0.4, true, true, 1, 0.2, 2, 0, 0.0, 0},     // version 6
    {12, 10000, 0.02, 4, 4, true, 0.4, true, true, 1, 0.2, 2, 2, 0.05, 0},  // version 7
    {12, 10000, 0.02, 4, 4, true, 0.4, true, true, 1, 0.2, 2, 2, 0.05, 10},  // version 8
};
static_assert(sizeof(kGenerators) / sizeof(kGenerators[0]) == kCageGeneratorMaxVersion - kCageGeneratorMinVersion + 1,
              "one set of constants per generator version");

}  // namespace cagedeform
