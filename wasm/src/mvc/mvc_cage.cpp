#include "mvc/mvc_cage.h"

#include <algorithm>
#include <cmath>

namespace cagedeform {

Status validateMvcArguments(const double* points, int pointCount, const double* cageVertices,
                            int cageVertexCount, const int32_t* cageTriangles, int cageTriangleCount,
                            const void* weights) {
  if (pointCount < 0 || cageVertexCount < 0 || cageTriangleCount < 0) return Status::InvalidArgument;
  if (pointCount > 0 && (!points || !weights)) return Status::InvalidArgument;
  if ((cageVertexCount > 0 && !cageVertices) || (cageTriangleCount > 0 && !cageTriangles))
    return Status::InvalidArgument;
  for (int i = 0; i < 3 * cageTriangleCount; ++i)
    if (cageTriangles[i] < 0 || cageTriangles[i] >= cageVertexCount) return Status::InvalidArgument;
  for (int i = 0; i < 3 * cageVertexCount; ++i)
    if (!std::isfinite(cageVertices[i])) return Status::NonFiniteInput;
  for (int i = 0; i < 3 * pointCount; ++i)
    if (!std::isfinite(points[i])) return Status::NonFiniteInput;
  if (cageTriangleCount == 0) return Status::EmptyMesh;
  return Status::Ok;
}

bool isDegenerateTriangle(const double* a, const double* b, const double* c, double diagonal) {
  // In units of the diagonal, so that tiny or huge cages neither underflow nor overflow.
  const double unit = 1.0 / diagonal;
  double e[3][3];
  for (int k = 0; k < 3; ++k) {
    e[0][k] = (b[k] - a[k]) * unit;
    e[1][k] = (c[k] - b[k]) * unit;
    e[2][k] = (a[k] - c[k]) * unit;
  }
  double longest = 0;
  for (auto& edge : e) longest = std::max(longest, edge[0] * edge[0] + edge[1] * edge[1] + edge[2] * edge[2]);
  const double nx = e[0][1] * e[2][2] - e[0][2] * e[2][1];
  const double ny = e[0][2] * e[2][0] - e[0][0] * e[2][2];
  const double nz = e[0][0] * e[2][1] - e[0][1] * e[2][0];
  const double twiceArea = std::sqrt(nx * nx + ny * ny + nz * nz);
  // A needle or cap (relative height below 1e-8) makes the three corner directions nearly
  // dependent, so the per-triangle weights would be noise; its true contribution is ~1e-8.
  return !(longest > 1e-24) || !(twiceArea > 1e-8 * longest);
}

double cageDiagonal(const double* cageVertices, const int32_t* cageTriangles, int cageTriangleCount) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int i = 0; i < 3 * cageTriangleCount; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], cageVertices[3 * cageTriangles[i] + k]);
      hi[k] = std::max(hi[k], cageVertices[3 * cageTriangles[i] + k]);
    }
  if (cageTriangleCount == 0) return 0;
  // Scale before squaring so huge but finite cages do not overflow.
  const double m = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(m > 0) || !std::isfinite(m)) return std::isfinite(m) ? 0 : INFINITY;
  const double a = (hi[0] - lo[0]) / m, b = (hi[1] - lo[1]) / m, c = (hi[2] - lo[2]) / m;
  return m * std::sqrt(a * a + b * b + c * c);
}

Status beginNormalizedCage(const double* cageVertices, int cageVertexCount, const int32_t* cageTriangles,
                           int cageTriangleCount, NormalizedCage& cage) {
  cage.originalVertexCount = cageVertexCount;
  const double diagonal = cageDiagonal(cageVertices, cageTriangles, cageTriangleCount);
  if (!(diagonal > 0) || !std::isfinite(diagonal)) return diagonal > 0 ? Status::NonFiniteInput : Status::EmptyMesh;
  // Centre and scale from the referenced vertices' bounding box.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int i = 0; i < 3 * cageTriangleCount; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], cageVertices[3 * cageTriangles[i] + k]);
      hi[k] = std::max(hi[k], cageVertices[3 * cageTriangles[i] + k]);
    }
  for (int k = 0; k < 3; ++k) cage.centre[k] = 0.5 * lo[k] + 0.5 * hi[k];
  cage.diagonal = diagonal;
  cage.scale = 1.0 / diagonal;
  return Status::Ok;
}

Status prepareMvcCage(const double* cageVertices, int cageVertexCount, const int32_t* cageTriangles,
                      int cageTriangleCount, MvcCage& cage) {
  cage = MvcCage();
  const Status status = beginNormalizedCage(cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, cage);
  if (status != Status::Ok) return status;
  const double diagonal = cage.diagonal;
  LocalVertices localIndex(cageVertices, cage);

  // Directed half-edges of the kept triangles, keyed by (min, max) so both directions meet.
  struct HalfEdge { uint64_t key; int32_t triangle, corner; bool reversed; };
  std::vector<HalfEdge> halfEdges;
  for (int t = 0; t < cageTriangleCount; ++t) {
    const int32_t* tri = cageTriangles + 3 * t;
    if (isDegenerateTriangle(cageVertices + 3 * tri[0], cageVertices + 3 * tri[1], cageVertices + 3 * tri[2],
                             diagonal))
      continue;
    MvcTriangle out{};
    for (int i = 0; i < 3; ++i) out.v[i] = localIndex(tri[i]);
    const int32_t ti = static_cast<int32_t>(cage.triangles.size());
    for (int i = 0; i < 3; ++i) {
      const int32_t a = out.v[(i + 1) % 3], b = out.v[(i + 2) % 3];
      const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
      halfEdges.push_back({key, ti, i, a > b});
    }
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
      const double* p[3] = {&cage.x[0], &cage.y[0], &cage.z[0]};
      e1[k] = p[k][out.v[1]] - p[k][out.v[0]];
      e2[k] = p[k][out.v[2]] - p[k][out.v[0]];
    }
    const double nx = e1[1] * e2[2] - e1[2] * e2[1], ny = e1[2] * e2[0] - e1[0] * e2[2],
                 nz = e1[0] * e2[1] - e1[1] * e2[0];
    out.planeTol = kMvcPlaneTolerance * std::sqrt(nx * nx + ny * ny + nz * nz);
    cage.triangles.push_back(out);
  }
  if (cage.triangles.empty()) return Status::EmptyMesh;

  std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& a, const HalfEdge& b) { return a.key < b.key; });
  for (size_t i = 0; i < halfEdges.size(); ++i) {
    if (i == 0 || halfEdges[i].key != halfEdges[i - 1].key) {
      cage.edgeA.push_back(static_cast<int32_t>(halfEdges[i].key >> 32));
      cage.edgeB.push_back(static_cast<int32_t>(halfEdges[i].key & 0xffffffffu));
    }
    MvcTriangle& t = cage.triangles[halfEdges[i].triangle];
    t.e[halfEdges[i].corner] = static_cast<int32_t>(cage.edgeA.size() - 1);
    if (halfEdges[i].reversed) t.pattern |= 1 << halfEdges[i].corner;
  }
  // Grouped by orientation pattern, the kernel's loops carry the signs at compile time.
  std::stable_sort(cage.triangles.begin(), cage.triangles.end(),
                   [](const MvcTriangle& a, const MvcTriangle& b) { return a.pattern < b.pattern; });
  for (int q = 0, t = 0; q <= 8; ++q) {
    while (t < static_cast<int>(cage.triangles.size()) && cage.triangles[t].pattern < q) ++t;
    cage.patternStart[q] = t;
  }
  return Status::Ok;
}

}  // namespace cagedeform
