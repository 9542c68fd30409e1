// C ABI shared by every module: version, status names, topology checks and a block transpose. The only files that
// include Emscripten headers live in this folder; wasm/src knows nothing of JavaScript.
//
// Lists that cross the boundary (status codes, topology report fields) are exported by name
// and count, so the TypeScript side reads them from here instead of keeping a copy in order.
#include <emscripten/emscripten.h>

#include <cstdint>

#include "common/blend_positions.h"
#include "common/mesh_topology.h"
#include "common/parallel_for.h"
#include "common/transpose.h"
#include "common/vertex_normals.h"
#include "common/status.h"

namespace {

using cagedeform::TopologyReport;

// The report cd_analyze_topology writes, one int per field, in this order.
struct TopologyField {
  const char* name;
  int (*read)(const TopologyReport&);
};

constexpr TopologyField kTopologyFields[] = {
    {"boundaryEdges", [](const TopologyReport& r) { return r.boundaryEdges; }},
    {"nonManifoldEdges", [](const TopologyReport& r) { return r.nonManifoldEdges; }},
    {"inconsistentEdges", [](const TopologyReport& r) { return r.inconsistentEdges; }},
    {"nonManifoldVertices", [](const TopologyReport& r) { return r.nonManifoldVertices; }},
    {"degenerateTriangles", [](const TopologyReport& r) { return r.degenerateTriangles; }},
    {"components", [](const TopologyReport& r) { return r.components; }},
    {"volumeSign", [](const TopologyReport& r) { return r.volumeSign(); }},
    {"zeroAreaTriangles", [](const TopologyReport& r) { return r.zeroAreaTriangles; }},
    {"unusedVertices", [](const TopologyReport& r) { return r.unusedVertices; }},
};
constexpr int kTopologyFieldCount = static_cast<int>(sizeof(kTopologyFields) / sizeof(kTopologyFields[0]));

}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE int cd_abi_version() { return 1; }

EMSCRIPTEN_KEEPALIVE int cd_status_count() { return cagedeform::kStatusCount; }

// Name of status `i` (a static string), or null when out of range.
EMSCRIPTEN_KEEPALIVE const char* cd_status_name(int i) {
  return i >= 0 && i < cagedeform::kStatusCount ? cagedeform::kStatusNames[i] : nullptr;
}

EMSCRIPTEN_KEEPALIVE int cd_topology_field_count() { return kTopologyFieldCount; }

EMSCRIPTEN_KEEPALIVE const char* cd_topology_field_name(int i) {
  return i >= 0 && i < kTopologyFieldCount ? kTopologyFields[i].name : nullptr;
}

// Writes cd_topology_field_count() ints, named by cd_topology_field_name.
EMSCRIPTEN_KEEPALIVE int cd_analyze_topology(const double* vertices, int vertexCount,
                                             const int32_t* triangles, int triangleCount,
                                             int32_t* out) {
  if (!vertices || !triangles || !out || vertexCount < 0 || triangleCount < 0) return 1;
  for (int i = 0; i < 3 * triangleCount; ++i)
    if (triangles[i] < 0 || triangles[i] >= vertexCount) return 1;
  const auto r = cagedeform::analyzeTopology(vertices, vertexCount, triangles, triangleCount);
  for (int i = 0; i < kTopologyFieldCount; ++i) out[i] = kTopologyFields[i].read(r);
  return 0;
}

// out (cols by rows) = in (rows by cols) transposed, float32 (common/transpose.h).
EMSCRIPTEN_KEEPALIVE void cd_transpose_f32(const float* in, int rows, int cols, float* out, double inStride) {
  cagedeform::transposeFloats(in, rows, cols, out, static_cast<int64_t>(inStride));
}

// Area-weighted unit vertex normals of float32 positions and the positions' bounding box
// (common/vertex_normals.h); scratch is vertexCount × 4 float32.
EMSCRIPTEN_KEEPALIVE void cd_vertex_normals(const float* positions, int vertexCount, const int32_t* triangles,
                                            int triangleCount, float* scratch, float* normals, float* bounds) {
  cagedeform::vertexNormals(positions, vertexCount, triangles, triangleCount, scratch, normals, bounds);
}

// The split scatter's plan (common/vertex_normals.h): firstFace vertexCount int32, deferred up to
// triangleCount int32; returns the deferred count.
EMSCRIPTEN_KEEPALIVE int cd_plan_split_normals(const int32_t* triangles, int triangleCount, int vertexCount, int units,
                                               int32_t* firstFace, int32_t* deferred) {
  return cagedeform::planSplitNormals(triangles, triangleCount, vertexCount, units, firstFace, deferred);
}

// cd_vertex_normals' results, bit for bit, split across the threads.
EMSCRIPTEN_KEEPALIVE void cd_vertex_normals_split(const float* positions, int vertexCount, const int32_t* triangles,
                                                  int triangleCount, int units, const int32_t* firstFace,
                                                  const int32_t* deferred, int deferredCount, float* scratch,
                                                  float* normals, float* bounds) {
  cagedeform::vertexNormalsSplit(positions, vertexCount, triangles, triangleCount, units, firstFace, deferred,
                                 deferredCount, scratch, normals, bounds);
}

// out = a blend of count float32 arrays of valueCount values (common/blend_positions.h): sources holds
// their heap addresses, weights count float64 (weights[0] is implied by a sum of 1). Returns 1 on bad arguments.
EMSCRIPTEN_KEEPALIVE int cd_blend_positions(const uint32_t* sources, const double* weights, int count, int valueCount,
                                            float* out) {
  if (!sources || !weights || !out || count < 1 || count > cagedeform::kMaxBlendSources || valueCount < 0) return 1;
  const float* pointers[cagedeform::kMaxBlendSources];
  for (int j = 0; j < count; ++j) {
    if (sources[j] == 0) return 1;
    pointers[j] = reinterpret_cast<const float*>(static_cast<uintptr_t>(sources[j]));
  }
  cagedeform::blendPositions(pointers, weights, count, static_cast<size_t>(valueCount), out);
  return 0;
}

// Threads of the per-frame passes (common/parallel_for.h), the caller included; returns the count in use
// (always 1 in the one-thread build).
EMSCRIPTEN_KEEPALIVE int cd_set_thread_count(int n) { return cagedeform::setThreadCount(n); }
EMSCRIPTEN_KEEPALIVE int cd_thread_count() { return cagedeform::threadCount(); }

}  // extern "C"
