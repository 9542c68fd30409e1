// C ABI of the cage module (wasm/src/cage): automatic cage generation and cage quality.
// A generated cage lives in a heap-allocated result addressed by an integer handle until
// cd_cage_free. Statuses are cagedeform::Status as int.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "cage/generate_cage.h"
#include "cage/mirror_symmetry.h"
#include "cage/shrink_region.h"

namespace {

using cagedeform::CageTimings;

// cd_cage_timings' doubles, named by cd_cage_timing_name, in this order.
constexpr std::pair<const char*, double CageTimings::*> kTimingFields[] = {
    {"pca", &CageTimings::pca},         {"voxelize", &CageTimings::voxelize}, {"floodFill", &CageTimings::floodFill},
    {"extract", &CageTimings::extract}, {"smooth", &CageTimings::smooth},     {"enclose", &CageTimings::enclose},
    {"simplify", &CageTimings::simplify}, {"total", &CageTimings::total},
};
constexpr int kTimingCount = static_cast<int>(sizeof(kTimingFields) / sizeof(kTimingFields[0]));

// The report cd_evaluate_cage writes, one double per field, in this order.
struct QualityField {
  const char* name;
  double (*read)(const cagedeform::CageQuality&);
};
using Quality = cagedeform::CageQuality;
constexpr QualityField kQualityFields[] = {
    {"closed", [](const Quality& q) { return q.closed ? 1.0 : 0.0; }},
    {"manifold", [](const Quality& q) { return q.manifold ? 1.0 : 0.0; }},
    {"outward", [](const Quality& q) { return q.outward ? 1.0 : 0.0; }},
    {"insideFraction", [](const Quality& q) { return q.insideFraction; }},
    {"intersections", [](const Quality& q) { return static_cast<double>(q.intersections); }},
    {"selfIntersections", [](const Quality& q) { return static_cast<double>(q.selfIntersections); }},
    {"meanDistance", [](const Quality& q) { return q.meanDistance; }},
    {"hausdorff", [](const Quality& q) { return q.hausdorff; }},
    {"volumeRatio", [](const Quality& q) { return q.volumeRatio; }},
};
constexpr int kQualityCount = static_cast<int>(sizeof(kQualityFields) / sizeof(kQualityFields[0]));

struct CageResult {
  cagedeform::TriangleMesh cage;
  double timings[kTimingCount];
  bool rated = false;  // cageSide holds the cage side of the check (cd_generate_cage's rateCageSide)
  double cageSide[kQualityCount];
};

std::vector<std::unique_ptr<CageResult>> results;  // handle h -> results[h - 1]

CageResult* lookup(int32_t handle) {
  if (handle < 1 || handle > static_cast<int32_t>(results.size())) return nullptr;
  return results[handle - 1].get();
}

}  // namespace

// Calls Module.onCageProgress(step, fraction) when the page installed it; a falsy return
// value cancels the generation.
EM_JS(int, cd_js_cage_progress, (int step, double fraction), {
  if (typeof Module.onCageProgress !== 'function') return 1;
  return Module.onCageProgress(step, fraction) ? 1 : 0;
});

namespace {
bool forwardProgress(void*, int step, double fraction) { return cd_js_cage_progress(step, fraction) != 0; }
}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE int cd_cage_step_count() { return cagedeform::kCageStepCount; }

// Name of the step the progress callback reports as `i`, or null when out of range.
EMSCRIPTEN_KEEPALIVE const char* cd_cage_step_name(int i) {
  return i >= 0 && i < cagedeform::kCageStepCount ? cagedeform::kCageStepNames[i] : nullptr;
}

EMSCRIPTEN_KEEPALIVE int cd_cage_timing_count() { return kTimingCount; }

EMSCRIPTEN_KEEPALIVE const char* cd_cage_timing_name(int i) { return i >= 0 && i < kTimingCount ? kTimingFields[i].first : nullptr; }

// The generator version a cage is made with by default (CageParams::generatorVersion).
EMSCRIPTEN_KEEPALIVE int cd_cage_generator_version() { return cagedeform::kCageGeneratorVersion; }

// The newest generator version this core builds (CageParams::generatorVersion at most this).
EMSCRIPTEN_KEEPALIVE int cd_cage_generator_max_version() { return cagedeform::kCageGeneratorMaxVersion; }

// Generates a cage of the mesh (V: nV x 3 doubles, F: nF x 3 indices). targetFaces > 0 picks
// the resolution for about that many faces, otherwise sparseness is Xian et al.'s s_F;
// generatorVersion picks the pipeline (1..cd_cage_generator_max_version()); symmetryAxis 0/1/2
// mirrors the cage about the plane through the mesh's bbox centre normal to x/y/z (generator
// 5 on), -1: none. rateCageSide != 0: the cage side of the check of the result is measured too,
// through the generator's tree (cd_cage_side_quality). On success *outHandle receives the result
// handle (free it with cd_cage_free).
EMSCRIPTEN_KEEPALIVE int cd_generate_cage(const double* V, int nV, const int32_t* F, int nF, double sparseness,
                                          int targetFaces, int generatorVersion, int symmetryAxis,
                                          int rateCageSide, int32_t* outHandle) {
  if (!outHandle) return static_cast<int>(cagedeform::Status::InvalidArgument);
  *outHandle = 0;
  if ((!V && nV > 0) || (!F && nF > 0) || nV < 0 || nF < 0)
    return static_cast<int>(cagedeform::Status::InvalidArgument);
  const cagedeform::TriangleMesh mesh = cagedeform::TriangleMesh::copyOf(V, nV, F, nF);
  cagedeform::CageParams params;
  params.sparseness = sparseness;
  params.targetFaces = targetFaces;
  params.generatorVersion = generatorVersion;
  params.symmetryAxis = symmetryAxis;
  auto result = std::make_unique<CageResult>();
  cagedeform::CageTimings t;
  cagedeform::CageQuality cageSide;
  const cagedeform::Status status =
      cagedeform::generateCage(mesh, params, result->cage, t, forwardProgress, nullptr, rateCageSide ? &cageSide : nullptr);
  if (status != cagedeform::Status::Ok) return static_cast<int>(status);
  result->rated = rateCageSide != 0;
  for (int i = 0; i < kQualityCount; ++i) result->cageSide[i] = kQualityFields[i].read(cageSide);
  for (int k = 0; k < kTimingCount; ++k) result->timings[k] = t.*kTimingFields[k].second;
  for (size_t h = 0; h < results.size(); ++h)
    if (!results[h]) {
      results[h] = std::move(result);
      *outHandle = static_cast<int32_t>(h + 1);
      return 0;
    }
  results.push_back(std::move(result));
  *outHandle = static_cast<int32_t>(results.size());
  return 0;
}

EMSCRIPTEN_KEEPALIVE int cd_cage_vertex_count(int32_t handle) {
  const CageResult* r = lookup(handle);
  return r ? r->cage.vertexCount() : -1;
}

EMSCRIPTEN_KEEPALIVE const double* cd_cage_vertices(int32_t handle) {
  const CageResult* r = lookup(handle);
  return r ? r->cage.vertices.data() : nullptr;
}

EMSCRIPTEN_KEEPALIVE int cd_cage_triangle_count(int32_t handle) {
  const CageResult* r = lookup(handle);
  return r ? r->cage.triangleCount() : -1;
}

EMSCRIPTEN_KEEPALIVE const int32_t* cd_cage_triangles(int32_t handle) {
  const CageResult* r = lookup(handle);
  return r ? r->cage.triangles.data() : nullptr;
}

// cd_cage_timing_count() doubles, seconds per step, named by cd_cage_timing_name.
EMSCRIPTEN_KEEPALIVE const double* cd_cage_timings(int32_t handle) {
  const CageResult* r = lookup(handle);
  return r ? r->timings : nullptr;
}

// The cage side of the check of the result (cd_cage_quality_field_count() doubles, as
// cd_evaluate_cage with parts 1 and generated 1 writes them), or null when not measured.
EMSCRIPTEN_KEEPALIVE const double* cd_cage_side_quality(int32_t handle) {
  const CageResult* r = lookup(handle);
  return r && r->rated ? r->cageSide : nullptr;
}

EMSCRIPTEN_KEEPALIVE void cd_cage_free(int32_t handle) {
  if (lookup(handle)) results[handle - 1].reset();
}

// Regenerate region's shrink-wrap (cage/shrink_region.h): the cage vertices v with movable[v] != 0
// move toward the mesh (V: nV x 3, F: nF x 3), progress through Module.onCageProgress (step
// kStepSimplify). Writes the cage to outV (nCV x 3: unchanged where not movable, everywhere when
// refused) and outF (nCF x 3: changed only around movable vertices, by flips), and counts[0] =
// accepted moves, counts[1] = region faces touching the mesh, counts[2] = mesh pieces outside the
// cage (either > 0: refused, nothing changed), counts[3] = accepted flips.
EMSCRIPTEN_KEEPALIVE int cd_shrink_region(const double* meshV, int nV, const int32_t* meshF, int nF, const double* cageV,
                                          int nCV, const int32_t* cageF, int nCF, const uint8_t* movable,
                                          double clearance, double* outV, int32_t* outF, int32_t* counts) {
  if (!meshV || !meshF || !cageV || !cageF || !movable || !outV || !outF || !counts || nV < 0 || nF < 0 || nCV < 0 || nCF < 0)
    return static_cast<int>(cagedeform::Status::InvalidArgument);
  cagedeform::TriangleMesh cage = cagedeform::TriangleMesh::copyOf(cageV, nCV, cageF, nCF);
  cagedeform::RegionShrinkOptions options;
  options.clearance = clearance;
  cagedeform::RegionShrinkResult result;
  const cagedeform::Progress progress{forwardProgress, nullptr, cagedeform::kStepSimplify};
  const cagedeform::Status status = cagedeform::shrinkRegion(cagedeform::TriangleMesh::copyOf(meshV, nV, meshF, nF),
                                                             std::vector<uint8_t>(movable, movable + nCV), cage, options,
                                                             result, progress);
  if (status != cagedeform::Status::Ok) return static_cast<int>(status);
  std::copy(cage.vertices.begin(), cage.vertices.end(), outV);
  std::copy(cage.triangles.begin(), cage.triangles.end(), outF);
  counts[0] = result.moves;
  counts[1] = result.touchingFaces;
  counts[2] = result.outsidePieces;
  counts[3] = result.flips;
  return 0;
}

EMSCRIPTEN_KEEPALIVE int cd_cage_quality_field_count() { return kQualityCount; }

EMSCRIPTEN_KEEPALIVE const char* cd_cage_quality_field_name(int i) {
  return i >= 0 && i < kQualityCount ? kQualityFields[i].name : nullptr;
}

// Writes cd_cage_quality_field_count() doubles (booleans as 0/1), named by cd_cage_quality_field_name.
// `parts`: 1 the cage side, 2 the mesh side, 3 both (CageQualityPart); `generated` != 0: the
// cage is the generator's for this mesh (CageCheckOptions::generatedForMesh).
EMSCRIPTEN_KEEPALIVE int cd_evaluate_cage(const double* meshV, int nV, const int32_t* meshF, int nF,
                                          const double* cageV, int nCV, const int32_t* cageF, int nCF,
                                          int parts, int generated, double* out) {
  if (!out || (!meshV && nV > 0) || (!meshF && nF > 0) || (!cageV && nCV > 0) || (!cageF && nCF > 0) || nV < 0 ||
      nF < 0 || nCV < 0 || nCF < 0)
    return static_cast<int>(cagedeform::Status::InvalidArgument);
  cagedeform::CageQuality q;
  const cagedeform::Status status =
      cagedeform::evaluateCage(cagedeform::TriangleMesh::copyOf(meshV, nV, meshF, nF),
                               cagedeform::TriangleMesh::copyOf(cageV, nCV, cageF, nCF), q, {parts, generated != 0});
  if (status != cagedeform::Status::Ok) return static_cast<int>(status);
  for (int i = 0; i < kQualityCount; ++i) out[i] = kQualityFields[i].read(q);
  return 0;
}

// Fraction of the cage's vertices (V: nV x 3, F: nF x 3) whose reflection across the plane
// coordinate `axis` = `centre` has a cage vertex within a quarter of the cage's mean edge
// length: how many pair for mirror editing. -1 on bad arguments.
EMSCRIPTEN_KEEPALIVE double cd_cage_mirror_paired_fraction(const double* V, int nV, const int32_t* F, int nF, int axis,
                                                           double centre) {
  if (!V || !F || nV <= 0 || nF <= 0 || axis < 0 || axis > 2) return -1.0;
  std::vector<cagedeform::Vec3> P(nV);
  for (int v = 0; v < nV; ++v) P[v] = cagedeform::Vec3(V[3 * v], V[3 * v + 1], V[3 * v + 2]);
  double edges = 0.0;
  for (int f = 0; f < nF; ++f)
    for (int k = 0; k < 3; ++k) {
      const int32_t a = F[3 * f + k], b = F[3 * f + (k + 1) % 3];
      if (a < 0 || a >= nV || b < 0 || b >= nV) return -1.0;
      edges += (P[a] - P[b]).norm();
    }
  return cagedeform::mirrorPairedFraction(P, axis, centre, 0.25 * edges / (3.0 * nF));
}

}  // extern "C"
