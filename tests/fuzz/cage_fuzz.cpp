// libFuzzer target: automatic cage generation (generateCage) with small parameters, on
// meshes decoded from the fuzzer's bytes, and evaluateCage on the result.
//
// Layout: [mode] [scale] [sparseness] [target faces] [smoothing steps] [lambda] then the mesh.
//   mode bit 0: triangle soup (up to 40 vertices, 80 triangles) instead of parts;
//   mode bits 1-2: coordinate encoding (fuzz_input.h), bit 3: raw int32 indices (soup),
//   bit 7: also check that a second run gives the identical cage.
//   parts (1-3): a box or octahedron, moved, scaled per axis (down to 1e-6: very thin),
//   jittered, with some faces dropped (open, several boundary loops) and fins added
//   (an edge shared by three triangles: non-manifold).
// Checks: the status is the one the input calls for (EmptyMesh, NonFiniteInput,
// InvalidArgument in validateMesh's order, then InvalidArgument for bad parameters); on Ok the
// cage is finite, closed, manifold, outward, holds every mesh vertex, meets neither the mesh
// nor itself, and (mode bit 7) a second run gives the identical cage.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "cage/cage_quality.h"
#include "cage/generate_cage.h"
#include "cage/normalize_coordinates.h"
#include "common/mesh_topology.h"
#include "fuzz_input.h"

using cagedeform::CageParams;
using cagedeform::Status;
using cagedeform::TriangleMesh;
using namespace cagedeform::fuzz;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const double kSparseness[] = {0.5, 0.1, 1, 4, 20, 100, 0, -1, kNaN, 101, kInf, 1e-9};
const int kTargetFaces[] = {0, 0, 0, 0, 12, 30, 60, 120, -1};
const int kSmoothIterations[] = {2, 0, 1, 5, -1, 101};
const double kLambda[] = {0.5, 0, 1, 3, -0.5, kNaN};

template <class T, size_t N>
T pick(const T (&table)[N], uint8_t b) {
  return table[b % N];
}

const double kBox[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const int32_t kBoxFaces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                  {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
const double kOctahedron[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const int32_t kOctahedronFaces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                        {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

template <int NV, int NF>
void addPart(FuzzInput& in, const double (&V)[NV][3], const int32_t (&F)[NF][3], int encoding, double scale,
             TriangleMesh& mesh) {
  const int32_t base = mesh.vertexCount();
  double centre[3], size[3];
  for (double& c : centre) c = static_cast<int8_t>(in.byte()) / 16.0;
  for (double& s : size) {
    const uint8_t b = in.byte();
    s = b < 16 ? std::pow(10.0, -1.0 - b % 6) : b / 64.0;  // 1e-1 .. 1e-6: thin slabs
  }
  for (int v = 0; v < NV; ++v)
    for (int k = 0; k < 3; ++k) {
      const double jitter = encoding == 0 ? in.rawDouble() : static_cast<int8_t>(in.byte()) / 512.0;
      mesh.vertices.push_back((centre[k] + size[k] * V[v][k] + jitter) * (encoding == 2 ? scale : 1.0));
    }
  // Bits of `keep` drop faces; all-ones (the common case of a zero byte) keeps the part closed.
  const uint16_t drop = in.byte() < 192 ? 0 : static_cast<uint16_t>(in.byte() | (in.byte() << 8));
  for (int f = 0; f < NF; ++f)
    if (!((drop >> f) & 1))
      for (int k = 0; k < 3; ++k) mesh.triangles.push_back(base + F[f][k]);
  // A fin on face 0's first edge: a third triangle on that edge.
  if (in.byte() % 4 == 3) {
    mesh.vertices.push_back(mesh.vertices[3 * (base + F[0][0])] + 0.5);
    mesh.vertices.push_back(mesh.vertices[3 * (base + F[0][0]) + 1] + 0.25);
    mesh.vertices.push_back(mesh.vertices[3 * (base + F[0][0]) + 2] - 0.5);
    const int32_t tip = mesh.vertexCount() - 1;
    for (int32_t i : {base + F[0][0], base + F[0][1], tip}) mesh.triangles.push_back(i);
  }
}

TriangleMesh decodeMesh(FuzzInput& in, uint8_t mode, double scale) {
  const int encoding = std::min((mode >> 1) & 3, 2);
  TriangleMesh mesh;
  if (mode & 1) {
    const int nV = in.byte() % 41, nT = in.byte() % 81;
    for (int i = 0; i < 3 * nV; ++i) mesh.vertices.push_back(in.coordinate(encoding, scale));
    for (int i = 0; i < 3 * nT; ++i) mesh.triangles.push_back(in.index((mode >> 3) & 1 ? 0 : 1, nV));
    return mesh;
  }
  const int parts = 1 + in.byte() % 3;
  for (int p = 0; p < parts; ++p) {
    if (in.byte() % 2)
      addPart(in, kBox, kBoxFaces, encoding, scale, mesh);
    else
      addPart(in, kOctahedron, kOctahedronFaces, encoding, scale, mesh);
  }
  return mesh;
}

Status expectedStatus(const TriangleMesh& mesh, const CageParams& p) {
  if (mesh.vertices.empty() || mesh.triangles.empty()) return Status::EmptyMesh;
  for (double x : mesh.vertices)
    if (!std::isfinite(x)) return Status::NonFiniteInput;
  for (int32_t i : mesh.triangles)
    if (i < 0 || i >= mesh.vertexCount()) return Status::InvalidArgument;
  if (p.targetFaces < 0 || p.smoothIterations < 0 || p.smoothIterations > 100) return Status::InvalidArgument;
  if (!std::isfinite(p.lambda) || p.lambda < 0) return Status::InvalidArgument;
  if (p.targetFaces == 0 && !(p.sparseness > 0 && p.sparseness <= 100)) return Status::InvalidArgument;
  return Status::Ok;
}

// Magnitudes where the full promises hold: generateCage and evaluateCage work on a copy
// normalized to the mesh's bounding box, so any scale is fine as long as every |coordinate|
// <= 1e300 (the cage around it still fits in a double), the bounding-box diagonal is >= 1e-290
// (coordinates are normal doubles) and >= 1e-9 of the largest coordinate (coordinates resolve
// the mesh), or all vertices are on one point. Outside it a refusal is acceptable.
bool inSupportedRange(const TriangleMesh& mesh) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY}, largest = 0;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const double x = mesh.vertices[i];
    if (!(std::fabs(x) <= 1e300)) return false;
    largest = std::max(largest, std::fabs(x));
    lo[i % 3] = std::min(lo[i % 3], x), hi[i % 3] = std::max(hi[i % 3], x);
  }
  const double diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  return diagonal == 0 || (diagonal >= 1e-290 && diagonal >= 1e-9 * largest);  // a single point is fine
}

// CD_FUZZ_DUMP=1 ./cage_fuzz crash-file prints the decoded case (for bug reports).
void dump(const TriangleMesh& mesh, const CageParams& p, Status status, const TriangleMesh& cage,
          const cagedeform::CageTimings& t) {
  std::fprintf(stderr, "params: sparseness %g targetFaces %d smoothIterations %d lambda %g\nmesh vertices:\n",
               p.sparseness, p.targetFaces, p.smoothIterations, p.lambda);
  for (size_t i = 0; i < mesh.vertices.size(); i += 3)
    std::fprintf(stderr, "  %.17g, %.17g, %.17g,\n", mesh.vertices[i], mesh.vertices[i + 1], mesh.vertices[i + 2]);
  std::fprintf(stderr, "mesh triangles:\n");
  for (size_t i = 0; i + 2 < mesh.triangles.size(); i += 3)
    std::fprintf(stderr, "  %d, %d, %d,\n", mesh.triangles[i], mesh.triangles[i + 1], mesh.triangles[i + 2]);
  std::fprintf(stderr, "status %d, cage %d vertices %d triangles, seconds: pca %g voxelize %g flood %g extract %g "
               "smooth %g enclose %g simplify %g total %g\n", static_cast<int>(status), cage.vertexCount(),
               cage.triangleCount(), t.pca, t.voxelize, t.floodFill, t.extract, t.smooth, t.enclose, t.simplify, t.total);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  const uint8_t mode = in.byte();
  const double scale = decodeScale(in.byte());
  CageParams params;
  params.sparseness = pick(kSparseness, in.byte());
  params.targetFaces = pick(kTargetFaces, in.byte());
  params.smoothIterations = pick(kSmoothIterations, in.byte());
  params.lambda = pick(kLambda, in.byte());
  const TriangleMesh mesh = decodeMesh(in, mode, scale);

  TriangleMesh cage;
  cagedeform::CageTimings timings;
  const Status status = cagedeform::generateCage(mesh, params, cage, timings);
  const int code = static_cast<int>(status);
  if (std::getenv("CD_FUZZ_DUMP")) dump(mesh, params, status, cage, timings);
  require(code >= 0 && code <= static_cast<int>(Status::InternalError), "status out of range", code);
  require(status == Status::Ok || cage.vertices.empty() && cage.triangles.empty(), "a failed call left a cage");
  for (double x : cage.vertices) require(std::isfinite(x), "cage vertex not finite", x);
  const Status expected = expectedStatus(mesh, params);
  if (expected != Status::Ok || inSupportedRange(mesh)) {
    require(status == expected, "status differs from the input checks", code);
  } else {
    // Coordinates beyond 1e300, denormal extents or ones the coordinates cannot resolve: a
    // box or cage that does not fit in a double is refused, a crash or NaN is not acceptable.
    require(status == Status::Ok || status == Status::NonFiniteInput, "unexpected status outside the supported range",
            code);
  }
  if (status != Status::Ok) return 0;

  if (!inSupportedRange(mesh)) return 0;  // only status and finiteness are promised there
  require(!cage.triangles.empty() && cage.vertices.size() % 3 == 0, "empty cage");
  for (int32_t i : cage.triangles) require(i >= 0 && i < cage.vertexCount(), "cage index out of range", i);
  for (double t : {timings.pca, timings.voxelize, timings.smooth, timings.enclose, timings.total})
    require(std::isfinite(t) && t >= 0, "timing not finite", t);

  // The signed volume overflows for cages near 1e240: rate the topology at unit size.
  cagedeform::CoordinateFrame unit;
  require(cagedeform::boundingFrame(cage, unit) == Status::Ok, "cage box does not fit in a double");
  TriangleMesh unitCage;
  require(cagedeform::toFrame(cage, unit, unitCage), "cage does not normalize");
  const cagedeform::TopologyReport topo = cagedeform::analyzeTopology(
      unitCage.vertices.data(), unitCage.vertexCount(), unitCage.triangles.data(), unitCage.triangleCount());
  require(topo.closed(), "cage not closed", topo.boundaryEdges);
  require(topo.manifold(), "cage not manifold", topo.nonManifoldEdges + topo.nonManifoldVertices);
  require(topo.outward(), "cage not outward", topo.signedVolume);

  cagedeform::CageQuality q;
  require(cagedeform::evaluateCage(mesh, cage, q) == Status::Ok, "evaluateCage failed on a generated cage");
  require(q.insideFraction == 1.0, "mesh vertex outside the cage", q.insideFraction);
  require(q.intersections == 0, "cage intersects the mesh", q.intersections);
  require(q.selfIntersections == 0, "cage intersects itself", q.selfIntersections);
  require(std::isfinite(q.meanDistance), "mean distance not finite", q.meanDistance);
  require(std::isfinite(q.hausdorff) && q.hausdorff >= q.meanDistance, "Hausdorff below the mean distance", q.hausdorff);
  require(std::isfinite(q.volumeRatio) && q.volumeRatio >= 0.0, "volume ratio not finite", q.volumeRatio);

  if (!(mode & 0x80)) return 0;  // the determinism check doubles the cost: only when asked
  TriangleMesh again;
  require(cagedeform::generateCage(mesh, params, again, timings) == Status::Ok, "second run failed");
  require(again.vertices == cage.vertices && again.triangles == cage.triangles, "not deterministic");
  return 0;
}
