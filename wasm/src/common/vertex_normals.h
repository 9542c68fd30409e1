// Area-weighted vertex normals of a triangle mesh, the per-frame pass after the interpolation:
//
//   n_v = normalize( Σ_{t ∋ v} (p_b − p_a) × (p_c − p_a) )
//
// (the cross product's length is twice the triangle's area, so the sum weights each face by its
// area), the same definition as web/core/vertex_normals.ts, computed in float32. Under
// -msimd128 each face's cross product and each accumulation is one 4-lane operation on a
// 16-byte slot per vertex (the scratch); elsewhere the same arithmetic lane by lane. The same
// pass returns the positions' bounding box (the view's culling sphere), so a frame reads the
// positions once more, not twice.
#pragma once

#include <cstdint>

namespace cagedeform {

// @param positions  vertexCount × 3 float32
// @param triangles  triangleCount × 3 0-based vertex indices, each in [0, vertexCount)
// @param scratch    vertexCount × 4 float32, overwritten (the sums)
// @param normals    vertexCount × 3 float32 out: unit normals; (0, 0, 0) for a vertex no face
//                   uses or whose faces' areas sum to a zero vector
// @param bounds     6 float32 out: min x, y, z then max x, y, z of the positions (vertexCount > 0)
void vertexNormals(const float* positions, int vertexCount, const int32_t* triangles, int triangleCount,
                   float* scratch, float* normals, float* bounds);

// The same scatter split across the threads of parallel_for.h, bit for bit. The triangles go in
// `units` contiguous ranges; a vertex belongs to the range of its first (lowest) face. Each
// range adds its faces into the vertices it owns, all ranges at once (no two write one vertex);
// then, one thread, the faces that touch an earlier range's vertex add to those, in face order.
// So every vertex sums its faces in ascending order, as vertexNormals does. The deferred faces
// are those along range boundaries: few where the triangle order is spatially coherent (a
// scanned or generated mesh's), all faces of a shuffled one (then the pass is serial, not wrong).
//
// planSplitNormals, once per topology and unit count: firstFace (vertexCount int32 out; INT32_MAX
// for an unused vertex) and the deferred faces (up to triangleCount int32 out); returns their count.
int planSplitNormals(const int32_t* triangles, int triangleCount, int vertexCount, int units, int32_t* firstFace,
                     int32_t* deferred);
// @param scratch  vertexCount × 4 float32, overwritten (the sums)
void vertexNormalsSplit(const float* positions, int vertexCount, const int32_t* triangles, int triangleCount, int units,
                        const int32_t* firstFace, const int32_t* deferred, int deferredCount, float* scratch,
                        float* normals, float* bounds);

}  // namespace cagedeform
