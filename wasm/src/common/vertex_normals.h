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

// Each vertex's triangles in ascending order (a triangle naming v twice is listed twice):
// faces[offsets[v] .. offsets[v + 1]). The gather below reads it; computed once per topology.
// @param offsets  vertexCount + 1 int32 out
// @param faces    3 · triangleCount int32 out
void vertexFaceIncidence(const int32_t* triangles, int triangleCount, int vertexCount, int32_t* offsets,
                         int32_t* faces);

// vertexNormals' normals and bounds, bit for bit, in two passes that split across the threads of
// parallel_for.h without write races: every face's cross product into faceNormals, then every
// vertex sums its faces' in ascending face order — the order in which vertexNormals' scatter
// adds them — and normalizes.
// @param faceNormals  triangleCount × 4 float32, overwritten
void vertexNormalsGathered(const float* positions, int vertexCount, const int32_t* triangles, int triangleCount,
                           const int32_t* offsets, const int32_t* faces, float* faceNormals, float* normals,
                           float* bounds);

}  // namespace cagedeform
