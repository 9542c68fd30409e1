#include "cage/generate_cage.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "cage/bridge_components.h"
#include "cage/enclose_cage.h"
#include "cage/extract_surface.h"
#include "cage/flip_cage.h"
#include "cage/flood_fill.h"
#include "cage/generator_constants.h"
#include "cage/manifold_voxels.h"
#include "cage/mesh_components.h"
#include "cage/mirror_symmetry.h"
#include "cage/normalize_coordinates.h"
#include "cage/optimize_cage.h"
#include "cage/pca_frame.h"
#include "cage/pull_toward_mesh.h"
#include "cage/redistribute_cage.h"
#include "cage/simplify_cage.h"
#include "cage/smooth_cage.h"
#include "cage/tighten_cage.h"
#include "cage/voxelize.h"

namespace cagedeform {
namespace {

constexpr double kMarginFraction = 0.02;  // box enlargement per side, relative to its longest side
constexpr int kPadding = 2;               // empty cell layers around the box
constexpr double kInflation = 1e-5;       // feature test slack, relative to the cell size
constexpr int kMaxBridges = 256;
constexpr double kFlipMinQuality = 0.2;   // least quality of a triangle a shrinking flip makes

// `fraction` of the cage's mean edge length (each edge counted once per triangle side),
// evaluated as versions 1 and 2 always did, so that their cages stay bit for bit the same.
double ofMeanEdge(double fraction, const std::vector<Vec3>& P, const std::vector<std::array<int32_t, 3>>& F) {
  double edges = 0.0;
  for (const auto& f : F)
    for (int k = 0; k < 3; ++k) edges += (P[f[k]] - P[f[(k + 1) % 3]]).norm();
  return fraction * edges / std::max<size_t>(1, 3 * F.size());
}

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

struct VoxelInput {
  std::vector<Vec3> local;  // mesh vertices in the PCA frame
  Aabb bounds;              // their bounding box
  const std::vector<int32_t>* triangles;
  int mirrorAxis = -1;      // >= 0: the grid and the solid are kept symmetric about x_axis = 0
};

// Steps 2-4 at resolution n: a classified grid whose solid boundary is one closed manifold.
// `progress`, when given, is moved to the flood-fill step between the two halves.
VoxelGrid buildSolid(const VoxelInput& in, int n, CageTimings& timings, Progress* progress, bool& cancelled) {
  Stopwatch clock;
  VoxelGrid grid = makeVoxelGrid(in.bounds, n, kMarginFraction, kPadding);
  const bool mirrored = in.mirrorAxis >= 0;
  if (mirrored) alignGridToMirror(grid, in.mirrorAxis);
  markFeatureVoxels(in.local, *in.triangles, kInflation * grid.cell, grid);
  if (mirrored) symmetrizeVoxels(grid, in.mirrorAxis);  // the feature test is not exactly symmetric
  timings.voxelize += clock.lap();
  if (progress) {
    progress->step = kStepFloodFill;
    cancelled = !progress->report(0.0);
    if (cancelled) return grid;
  }
  floodFillOuter(grid);
  for (int round = 0; round < 16; ++round) {
    int64_t changed = makeVoxelSurfaceManifold(grid);
    if (mirrored) changed += symmetrizeVoxels(grid, in.mirrorAxis);  // only grows: this ends
    changed += floodFillOuter(grid);  // filling may enclose cavities
    if (changed == 0 && bridgeSolidComponents(grid, kMaxBridges) == 0) break;
  }
  timings.floodFill += clock.lap();
  return grid;
}

// Finest n in [2, kMaxCageCells] whose voxel surface has at most `goal` triangles (n = 2 when
// even that has more), with its grid: secant guesses on faces ~ n^2 kept inside the bracket,
// then bisection.
int resolutionForFaces(const VoxelInput& in, int64_t goal, CageTimings& timings, const Progress& progress,
                       VoxelGrid& best, bool& cancelled) {
  int lo = 1, hi = kMaxCageCells + 1;  // faces(lo) <= goal < faces(hi), by convention at the ends
  int n = 16;
  for (int evaluations = 1; hi - lo > 1; ++evaluations) {
    if (!progress.report(std::min(0.9, 0.1 * evaluations))) {
      cancelled = true;
      return 2;
    }
    VoxelGrid grid = buildSolid(in, n, timings, nullptr, cancelled);
    const int64_t faces = countVoxelSurfaceTriangles(grid);
    if (faces <= goal || n == 2) {
      lo = n;
      best = std::move(grid);
    } else {
      hi = n;
    }
    if (hi - lo <= 1) break;
    const double ratio = static_cast<double>(goal) / static_cast<double>(std::max<int64_t>(faces, 1));
    int next = static_cast<int>(std::lround(n * std::sqrt(ratio)));
    if (evaluations >= 6) next = lo + (hi - lo) / 2;  // guesses converge slowly: bisect
    n = std::clamp(next, std::max(lo + 1, 2), std::min(hi - 1, kMaxCageCells));
  }
  return lo;
}

Status validateParams(const CageParams& p) {
  if (p.targetFaces < 0 || p.smoothIterations < 0 || p.smoothIterations > 100) return Status::InvalidArgument;
  if (!std::isfinite(p.lambda) || p.lambda < 0.0) return Status::InvalidArgument;
  if (p.generatorVersion < kCageGeneratorMinVersion || p.generatorVersion > kCageGeneratorMaxVersion)
    return Status::InvalidArgument;
  if (p.targetFaces == 0 && !(std::isfinite(p.sparseness) && p.sparseness > 0.0 && p.sparseness <= 100.0))
    return Status::InvalidArgument;
  if (p.symmetryAxis < -1 || p.symmetryAxis > 2 || (p.symmetryAxis >= 0 && p.generatorVersion < 5))
    return Status::InvalidArgument;
  return Status::Ok;
}

// The mesh the steps work on, in the normalized frame: with a symmetry axis, its union with
// its reflection (mirror_symmetry.h).
struct WorkMesh {
  std::vector<Vec3> world;
  std::vector<int32_t> triangles;
  int inputVertices = 0;  // of the mesh given, before any reflection
};

WorkMesh workMesh(const TriangleMesh& mesh, int axis) {
  WorkMesh w;
  w.inputVertices = mesh.vertexCount();
  w.world.resize(w.inputVertices);
  for (int v = 0; v < w.inputVertices; ++v)
    w.world[v] = Vec3(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
  w.triangles = mesh.triangles;
  if (axis >= 0) {
    std::vector<Vec3> V;
    std::vector<int32_t> T;
    mirroredUnion(w.world, w.triangles, axis, V, T);
    w.world = std::move(V);
    w.triangles = std::move(T);
  }
  return w;
}

// The clearance counted as touching: touchTolerance of the mesh the steps see (with its
// reflection when mirrored), with `rounding` at least the rounding of mapping back from `unit`.
double touchToleranceOf(const WorkMesh& mesh, const TriangleMesh& normalized, bool mirrored, bool rounding,
                        const CoordinateFrame& unit) {
  TriangleMesh checked;
  if (mirrored) {
    checked.triangles = mesh.triangles;
    for (const Vec3& p : mesh.world) checked.vertices.insert(checked.vertices.end(), {p.x(), p.y(), p.z()});
  }
  const double tolerance = touchTolerance(mirrored ? checked : normalized);
  if (!rounding) return tolerance;
  return std::max(tolerance, 64.0 * std::numeric_limits<double>::epsilon() *
                                 (1.0 + unit.centre.cwiseAbs().maxCoeff() / unit.diagonal));
}

// Steps 2-4: the classified grid, at s_F's resolution or the finest one for the target.
// `targetFaces` is 0 for the old s_F pipeline.
Status voxelSolid(const VoxelInput& in, int targetFaces, double sparseness, int inputVertices,
                  const GeneratorConstants& gen, CageTimings& timings, Progress& progress, VoxelGrid& grid) {
  bool cancelled = false;
  if (targetFaces > 0) {
    const int64_t oversampled = int64_t{gen.targetOversampling} * targetFaces;
    const int64_t goal = gen.maxVoxelFaces > 0
                             ? std::max<int64_t>(targetFaces, std::min<int64_t>(gen.maxVoxelFaces, oversampled))
                             : oversampled;
    resolutionForFaces(in, goal, timings, progress, grid, cancelled);
    progress.step = kStepFloodFill;  // the search did both steps
    if (cancelled || !progress.report(0.0)) return Status::Cancelled;
  } else {
    const int n = static_cast<int>(std::lround(std::sqrt(inputVertices * sparseness / 6.0)));
    grid = buildSolid(in, std::clamp(n, 2, kMaxCageCells), timings, &progress, cancelled);
    if (cancelled) return Status::Cancelled;
  }
  return progress.report(1.0) ? Status::Ok : Status::Cancelled;
}

// Generator 5's face count for s_F: that of the voxel surface at s_F's resolution.
int facesForSparseness(const VoxelInput& in, double sparseness, int inputVertices, CageTimings& timings) {
  const int n = static_cast<int>(std::lround(std::sqrt(inputVertices * sparseness / 6.0)));
  bool cancelled = false;
  const VoxelGrid grid = buildSolid(in, std::clamp(n, 2, kMaxCageCells), timings, nullptr, cancelled);
  return static_cast<int>(std::clamp<int64_t>(countVoxelSurfaceTriangles(grid), 4, 1'000'000));
}

// Step 7: edge collapses down to the target, then the shrink-wrap (and from generator 7 the
// redistribution of the face budget).
Status simplifyAndTighten(const TriangleBvh& meshBvh, const std::vector<Vec3>& representatives, double tolerance,
                          int targetFaces, const GeneratorConstants& gen, std::vector<Vec3>& P,
                          std::vector<std::array<int32_t, 3>>& F, MirrorPairs& mirror, const Progress& whole) {
  // From generator 7 the faces are redistributed at the end, from generator 8 the vertex
  // positions are also optimised jointly: in the last fifth of the progress.
  const bool redistributes = gen.redistributeRounds > 0 && !mirror.active();
  const bool optimizes = gen.optimizeIterations > 0 && !mirror.active();
  const Progress progress = redistributes || optimizes ? whole.part(0.0, 0.8) : whole;
  SimplifyStats simplify;
  Status status = simplifyCage(meshBvh, representatives, tolerance, targetFaces, P, F, simplify,
                               progress.part(0.0, 0.7), &mirror);
  if (status != Status::Ok) return status;
  // Coarse cages sit a voxel or so off the mesh: shrink-wrap them, keeping a clearance of a
  // fraction of their mean edge length.
  TightenOptions options;
  options.clearance = ofMeanEdge(gen.clearance, P, F);
  options.sweeps = gen.tightenSweeps;
  options.halvings = gen.tightenHalvings;
  options.towardNearest = gen.towardNearest;
  // The last shrink-wrap slides too (generator 6 on): after the flips, or appended without them.
  TightenOptions sliding = options;
  sliding.slide = gen.slide;
  sliding.sweeps = gen.slideSweeps;
  TightenStats tighten;
  const int rounds = mirror.active() ? 0 : gen.flipRounds;
  const bool appendSlide = rounds == 0 && gen.slide > 0.0;
  const double share = 0.3 / (rounds + 1 + appendSlide);
  status = tightenCage(meshBvh, representatives, tolerance, options, P, F, tighten, progress.part(0.7, 0.7 + share), &mirror);
  for (int round = 0; round < rounds && status == Status::Ok; ++round) {
    const double from = 0.7 + share * (round + 1);
    FlipStats flips;
    status = flipToShrink(meshBvh, representatives, tolerance, kFlipMinQuality, 4, P, F, flips, progress.part(from, from + 0.5 * share));
    const TightenOptions& last = round + 1 == rounds && gen.slide > 0.0 ? sliding : options;
    if (status == Status::Ok)
      status = tightenCage(meshBvh, representatives, tolerance, last, P, F, tighten, progress.part(from + 0.5 * share, from + share), &mirror);
  }
  if (appendSlide && status == Status::Ok)
    status = tightenCage(meshBvh, representatives, tolerance, sliding, P, F, tighten, progress.part(1.0 - share, 1.0), &mirror);
  if (status != Status::Ok) return status;
  if (redistributes) {
    RedistributeOptions redistribute;
    redistribute.rounds = gen.redistributeRounds;
    redistribute.splitFraction = gen.redistributeSplit;
    redistribute.flipMinQuality = kFlipMinQuality;
    redistribute.tighten = sliding;
    RedistributeStats stats;
    status = redistributeFaces(meshBvh, representatives, tolerance, targetFaces, redistribute, P, F, stats,
                               whole.part(0.8, optimizes ? 0.9 : 1.0));
  }
  if (status != Status::Ok || !optimizes) return status;
  // Generator 8: the joint optimisation moves triangles off the mesh points that held them,
  // and a last sliding shrink-wrap moves single vertices in where that made room.
  OptimizeOptions optimize;
  optimize.iterations = gen.optimizeIterations;
  optimize.clearance = options.clearance;
  OptimizeStats stats;
  status = optimizeCage(meshBvh, representatives, tolerance, optimize, P, F, stats, whole.part(0.9, 0.97));
  if (status != Status::Ok) return status;
  return tightenCage(meshBvh, representatives, tolerance, sliding, P, F, tighten, whole.part(0.97, 1.0));
}

Status copyOut(const std::vector<Vec3>& P, const std::vector<std::array<int32_t, 3>>& F, const CoordinateFrame& unit,
               TriangleMesh& cage) {
  cage.vertices.resize(3 * P.size());
  for (size_t v = 0; v < P.size(); ++v)
    for (int k = 0; k < 3; ++k) cage.vertices[3 * v + k] = P[v][k];
  cage.triangles.resize(3 * F.size());
  for (size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) cage.triangles[3 * f + k] = F[f][k];
  if (!fromFrame(unit, cage.vertices)) {  // a cage around a mesh near DBL_MAX may not fit
    cage = TriangleMesh();
    return Status::NonFiniteInput;
  }
  return Status::Ok;
}

}  // namespace

Status generateCage(const TriangleMesh& input, const CageParams& params, TriangleMesh& cage, CageTimings& timings,
                    ProgressCallback callback, void* context, CageQuality* cageSide) {
  timings = CageTimings();
  cage = TriangleMesh();
  Status status = validateMesh(input);
  if (status != Status::Ok) return status;
  status = validateParams(params);
  if (status != Status::Ok) return status;
  const GeneratorConstants& gen = kGenerators[params.generatorVersion - kCageGeneratorMinVersion];
  Stopwatch total, clock;
  // Everything below runs on a copy centred at the origin with unit bounding-box diagonal, so
  // that the geometry neither overflows nor underflows at any scale; the cage is mapped back.
  CoordinateFrame unit;
  status = boundingFrame(input, unit);
  if (status != Status::Ok) return status;
  TriangleMesh normalized;
  if (!toFrame(input, unit, normalized)) return Status::NonFiniteInput;
  Progress progress{callback, context, kStepPca};
  const auto enter = [&](int step) {
    progress.step = step;
    return progress.report(0.0);
  };
  MirrorPairs mirror;
  mirror.axis = params.symmetryAxis;

  // 1. PCA frame (the world axes about a mirror plane).
  if (!enter(kStepPca)) return Status::Cancelled;
  const WorkMesh mesh = workMesh(normalized, mirror.axis);
  const int nv = static_cast<int>(mesh.world.size());
  const PcaFrame frame = mirror.active() ? PcaFrame() : computePcaFrame(normalized.vertices.data(), nv);
  VoxelInput in;
  in.triangles = &mesh.triangles;
  in.mirrorAxis = mirror.axis;
  in.local.resize(nv);
  for (int v = 0; v < nv; ++v) {
    in.local[v] = frame.toLocal(mesh.world[v]);
    in.bounds.extend(in.local[v]);
  }
  timings.pca = clock.lap();

  // 2-4. Resolution, feature voxels, flood fill and topology fixes.
  if (!enter(kStepVoxelize)) return Status::Cancelled;
  int targetFaces = params.targetFaces;
  if (targetFaces == 0 && gen.sparsenessAsTarget)
    targetFaces = facesForSparseness(in, params.sparseness, mesh.inputVertices, timings);
  VoxelGrid grid;
  status = voxelSolid(in, targetFaces, params.sparseness, mesh.inputVertices, gen, timings, progress, grid);
  if (status != Status::Ok) return status;
  clock.lap();

  // 5. Voxel surface, in world coordinates from here on.
  if (!enter(kStepExtract)) return Status::Cancelled;
  std::vector<Vec3> P0;
  std::vector<std::array<int32_t, 3>> F;
  extractVoxelSurface(grid, P0, F, mirror.axis, &mirror.partner);
  for (Vec3& p : P0) p = frame.toWorld(p);
  symmetrizePositions(mirror, P0);
  TriangleBvh meshBvh;
  meshBvh.build(mesh.world, mesh.triangles);
  std::vector<Vec3> representatives;
  for (int32_t v : componentRepresentatives(nv, mesh.triangles)) representatives.push_back(mesh.world[v]);
  const double tolerance = touchToleranceOf(mesh, normalized, mirror.active(), gen.roundingTolerance, unit);
  timings.extract = clock.lap();

  // 6. Smoothing, then back-off until the cage truly encloses the mesh.
  if (!enter(kStepSmooth)) return Status::Cancelled;
  std::vector<Vec3> P1 = P0;
  int reverted = 0;
  status = smoothCage(P1, F, params.smoothIterations, params.lambda, meshBvh, tolerance, reverted);
  if (status != Status::Ok) return status;
  timings.smooth = clock.lap();
  if (!enter(kStepEnclose)) return Status::Cancelled;
  std::vector<Vec3> P;
  EncloseStats enclose;
  // With a target, the fine cage's vertices aim at the mesh (to a clearance), not only at
  // their smoothed positions: the simplification then starts from a surface near the mesh, so
  // its quadrics place the coarse vertices near the mesh too. The back-off below keeps it valid.
  if (targetFaces > 0 && gen.pullClearance > 0.0) pullTowardMesh(meshBvh, ofMeanEdge(gen.pullClearance, P1, F), P1);
  symmetrizePositions(mirror, P1);
  status = encloseCage(meshBvh, representatives, tolerance, F, P0, P1, P, enclose, progress,
                       mirror.active() ? &mirror.partner : nullptr);
  if (status != Status::Ok) return status;
  timings.enclose = clock.lap();

  // 7. Simplification to the target face count.
  if (!enter(kStepSimplify)) return Status::Cancelled;
  if (targetFaces > 0) {
    status = simplifyAndTighten(meshBvh, representatives, tolerance, targetFaces, gen, P, F, mirror, progress);
    if (status != Status::Ok) return status;
  }
  timings.simplify = clock.lap();
  if (!progress.report(1.0)) return Status::Cancelled;
  status = copyOut(P, F, unit, cage);
  // The tree was built over the normalized mesh, which is the check's unit frame; with a
  // mirror it holds the reflection too, so the check's own tree is built then.
  if (status == Status::Ok && cageSide)
    status = mirror.active() ? evaluateCage(input, cage, *cageSide, {kCageQualityCageSide, true})
                             : evaluateCageSide(input, cage, meshBvh, true, *cageSide);
  timings.total = total.lap();
  return status;
}

}  // namespace cagedeform
