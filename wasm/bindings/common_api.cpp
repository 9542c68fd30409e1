// C ABI shared by every module: version and topology checks. The only files that include
// Emscripten headers live in this folder; wasm/src knows nothing of JavaScript.
#include <emscripten/emscripten.h>

#include <cstdint>

#include "common/mesh_topology.h"

extern "C" {

EMSCRIPTEN_KEEPALIVE int cd_abi_version() { return 1; }

// Writes 7 ints: boundary, non-manifold edges, inconsistent edges, non-manifold vertices,
// degenerate triangles, components, and sign of volume (+1, 0, -1).
EMSCRIPTEN_KEEPALIVE int cd_analyze_topology(const double* vertices, int vertexCount,
                                             const int32_t* triangles, int triangleCount,
                                             int32_t* out) {
  if (!vertices || !triangles || !out || vertexCount < 0 || triangleCount < 0) return 1;
  for (int i = 0; i < 3 * triangleCount; ++i)
    if (triangles[i] < 0 || triangles[i] >= vertexCount) return 1;
  const auto r = cagedeform::analyzeTopology(vertices, vertexCount, triangles, triangleCount);
  out[0] = r.boundaryEdges;
  out[1] = r.nonManifoldEdges;
  out[2] = r.inconsistentEdges;
  out[3] = r.nonManifoldVertices;
  out[4] = r.degenerateTriangles;
  out[5] = r.components;
  out[6] = r.signedVolume > 0 ? 1 : (r.signedVolume < 0 ? -1 : 0);
  return 0;
}

}  // extern "C"
