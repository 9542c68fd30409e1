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

// The frame both coordinate kernels (MVC, green/green_cage.h) work in: positions relative to
// the bounding-box centre of the vertices triangles reference, in units of its diagonal, and
// those vertices in first-use order.
struct NormalizedCage {
  double centre[3] = {0, 0, 0};  // normalized = (p − centre) · scale
  double scale = 1.0;            // 1 / bounding-box diagonal
  double diagonal = 1.0;
  int originalVertexCount = 0;
  std::vector<int32_t> vertexIds;         // local vertex -> original cage vertex index
  std::vector<double> x, y, z;            // normalized positions of the local vertices
  std::vector<int32_t> edgeA, edgeB;      // unique undirected edges (local indices)
};

// Sets the frame of `cage` (centre, scale, diagonal, originalVertexCount); lists stay empty.
// @return EmptyMesh for a cage of zero size, NonFiniteInput when it is too large for doubles, else Ok
Status beginNormalizedCage(const double* cageVertices, int cageVertexCount, const int32_t* cageTriangles,
                           int cageTriangleCount, NormalizedCage& cage);

// Local index of cage vertex v, appending it (id and normalized position) at its first use.
class LocalVertices {
 public:
  LocalVertices(const double* cageVertices, NormalizedCage& cage)
      : cageVertices_(cageVertices), cage_(cage), local_(cage.originalVertexCount, -1) {}
  int32_t operator()(int32_t v) {
    if (local_[v] < 0) {
      local_[v] = static_cast<int32_t>(cage_.vertexIds.size());
      cage_.vertexIds.push_back(v);
      cage_.x.push_back((cageVertices_[3 * v + 0] - cage_.centre[0]) * cage_.scale);
      cage_.y.push_back((cageVertices_[3 * v + 1] - cage_.centre[1]) * cage_.scale);
      cage_.z.push_back((cageVertices_[3 * v + 2] - cage_.centre[2]) * cage_.scale);
    }
    return local_[v];
  }

 private:
  const double* cageVertices_;
  NormalizedCage& cage_;
  std::vector<int32_t> local_;
};

// Points [first, first + lanes) of `points` in the cage's normalized frame, one per SIMD lane
// of V; lanes past pointCount repeat the last point (their results are not stored).
template <class V>
void loadNormalizedLanes(const NormalizedCage& cage, const double* points, int pointCount, int first, V& px, V& py,
                         V& pz) {
  for (int l = 0; l < static_cast<int>(sizeof(V) / sizeof(double)); ++l) {
    const double* p = points + 3 * (first + l < pointCount ? first + l : pointCount - 1);
    px[l] = (p[0] - cage.centre[0]) * cage.scale;
    py[l] = (p[1] - cage.centre[1]) * cage.scale;
    pz[l] = (p[2] - cage.centre[2]) * cage.scale;
  }
}

struct MvcTriangle {
  int32_t v[3];       // local vertex indices
  int32_t e[3];       // e[i]: edge opposite corner i, i.e. (v[i+1], v[i+2])
  int32_t pattern;    // bit i set when edge e[i] is stored reversed, as (v[i+2], v[i+1])
  double planeTol;    // kMvcPlaneTolerance × twice the (normalized) area
};

struct MvcCage : NormalizedCage {
  std::vector<MvcTriangle> triangles;     // non-degenerate triangles, sorted by pattern
  int32_t patternStart[9] = {};           // triangles of pattern q: [patternStart[q], patternStart[q+1])
};

// Builds the prepared cage; arguments must have passed validateMvcArguments.
// @return EmptyMesh when every triangle is degenerate, else Ok
Status prepareMvcCage(const double* cageVertices, int cageVertexCount, const int32_t* cageTriangles,
                      int cageTriangleCount, MvcCage& cage);

}  // namespace cagedeform
