// Argument checks shared by the MVC kernels, and the per-call preparation of a cage for the
// optimized kernel: coordinates normalized to the cage's bounding box, degenerate triangles
// dropped, unused vertices dropped, and the unique undirected edge list (each edge's angle at
// a point is shared by its two triangles, so the kernel evaluates it once per edge).
#pragma once
#include <cstdint>
#include <vector>

#include "common/status.h"

namespace cagedeform {

// Tolerances in units of the cage's bounding-box diagonal.
constexpr double kMvcVertexTolerance = 1e-8;  // closer than this to a cage vertex: weight 1 there
constexpr double kMvcPlaneTolerance = 1e-8;   // closer than this to a triangle's plane: on it
// A point whose Σ|w| exceeds this (~1e30 cage sizes away) could not store its weights in
// float32: its nearest cage vertex gets weight 1 instead.
constexpr double kMvcMaxWeightMagnitude = 1e30;

// Checks pointers, counts, index ranges and finiteness, in that order.
// @param[in] points          #P by 3 (may be null when pointCount == 0)
// @param[in] cageVertices    #C by 3
// @param[in] cageTriangles   #T by 3 0-based indices into cageVertices
// @param[in] weights         output pointer (may be null when pointCount == 0)
// @return InvalidArgument, NonFiniteInput, EmptyMesh (no triangles) or Ok
Status validateMvcArguments(const double* points, int pointCount, const double* cageVertices,
                            int cageVertexCount, const int32_t* cageTriangles, int cageTriangleCount,
                            const void* weights);

// True when the triangle has a repeated index or an area below ~1e-14 × diagonal².
// @param[in] a,b,c  the three corner positions (3 doubles each)
// @param[in] diagonal  the cage's bounding-box diagonal
bool isDegenerateTriangle(const double* a, const double* b, const double* c, double diagonal);

// Bounding-box diagonal of the vertices that triangles reference (0 when none).
double cageDiagonal(const double* cageVertices, const int32_t* cageTriangles, int cageTriangleCount);

struct MvcTriangle {
  int32_t v[3];       // local vertex indices
  int32_t e[3];       // e[i]: edge opposite corner i, i.e. (v[i+1], v[i+2])
  int32_t pattern;    // bit i set when edge e[i] is stored reversed, as (v[i+2], v[i+1])
  double planeTol;    // kMvcPlaneTolerance × twice the (normalized) area
};

struct MvcCage {
  double centre[3] = {0, 0, 0};  // normalized = (p − centre) · scale
  double scale = 1.0;            // 1 / bounding-box diagonal
  int originalVertexCount = 0;
  std::vector<int32_t> vertexIds;         // local vertex -> original cage vertex index
  std::vector<double> x, y, z;            // normalized positions of the local vertices
  std::vector<int32_t> edgeA, edgeB;      // unique undirected edges (local indices)
  std::vector<MvcTriangle> triangles;     // non-degenerate triangles, sorted by pattern
  int32_t patternStart[9] = {};           // triangles of pattern q: [patternStart[q], patternStart[q+1])
};

// Builds the prepared cage; arguments must have passed validateMvcArguments.
// @return EmptyMesh when every triangle is degenerate, else Ok
Status prepareMvcCage(const double* cageVertices, int cageVertexCount, const int32_t* cageTriangles,
                      int cageTriangleCount, MvcCage& cage);

}  // namespace cagedeform
