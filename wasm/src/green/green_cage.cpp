#include "green/green_cage.h"

#include <algorithm>
#include <cmath>

#include "mvc/mvc_cage.h"

namespace cagedeform {
namespace {

void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

int greenCageOrientation(const double* cageVertices, const int32_t* cageTriangles, int cageTriangleCount) {
  // Signed volume about the first referenced vertex, in units of the diagonal (no overflow).
  if (cageTriangleCount <= 0) return 1;
  const double diagonal = cageDiagonal(cageVertices, cageTriangles, cageTriangleCount);
  if (!(diagonal > 0) || !std::isfinite(diagonal)) return 1;
  const double* o = cageVertices + 3 * cageTriangles[0];
  double volume = 0;
  for (int t = 0; t < cageTriangleCount; ++t) {
    double p[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) p[i][k] = (cageVertices[3 * cageTriangles[3 * t + i] + k] - o[k]) / diagonal;
    double c[3];
    cross(p[1], p[2], c);
    volume += dot(p[0], c);
  }
  return volume < 0 ? -1 : 1;
}

Status prepareGreenCage(const double* cageVertices, int cageVertexCount, const int32_t* cageTriangles,
                        int cageTriangleCount, GreenCage& cage) {
  cage = GreenCage();
  const Status status = beginNormalizedCage(cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, cage);
  if (status != Status::Ok) return status;
  const double diagonal = cage.diagonal;
  cage.originalTriangleCount = cageTriangleCount;
  cage.orientation = greenCageOrientation(cageVertices, cageTriangles, cageTriangleCount);
  LocalVertices localIndex(cageVertices, cage);

  struct HalfEdge { uint64_t key; int32_t triangle, corner; };
  std::vector<HalfEdge> halfEdges;
  for (int t = 0; t < cageTriangleCount; ++t) {
    const int32_t* tri = cageTriangles + 3 * t;
    if (isDegenerateTriangle(cageVertices + 3 * tri[0], cageVertices + 3 * tri[1], cageVertices + 3 * tri[2], diagonal))
      continue;
    GreenTriangle out{};
    out.face = t;
    // Reversed cages are read as (p0, p2, p1), so every normal below points out; then the
    // corners are rotated (which keeps the orientation) so that edge 2, (v0, v1), is the longest.
    int32_t ids[3] = {tri[0], cage.orientation > 0 ? tri[1] : tri[2], cage.orientation > 0 ? tri[2] : tri[1]};
    auto length2 = [&](int32_t a, int32_t b) {
      double sum = 0;
      for (int k = 0; k < 3; ++k) sum += (cageVertices[3 * a + k] - cageVertices[3 * b + k]) * (cageVertices[3 * a + k] - cageVertices[3 * b + k]);
      return sum;
    };
    int rotation = 0;
    double best = -1;
    for (int r = 0; r < 3; ++r) {
      const double l = length2(ids[r], ids[(r + 1) % 3]);
      if (l > best) best = l, rotation = r;
    }
    for (int i = 0; i < 3; ++i) out.v[i] = localIndex(ids[(i + rotation) % 3]);
    double p[3][3];
    for (int i = 0; i < 3; ++i) p[i][0] = cage.x[out.v[i]], p[i][1] = cage.y[out.v[i]], p[i][2] = cage.z[out.v[i]];
    double e1[3], e2[3], n[3];
    for (int k = 0; k < 3; ++k) e1[k] = p[1][k] - p[0][k], e2[k] = p[2][k] - p[0][k];
    cross(e1, e2, n);
    const double twiceArea = std::sqrt(dot(n, n));
    for (double& nk : n) nk /= twiceArea;
    out.area = 0.5 * twiceArea;
    std::copy(n, n + 3, out.n);
    out.nOffset = dot(n, p[0]);
    double lengths[3];
    for (int i = 0; i < 3; ++i) {
      const double* a = p[(i + 1) % 3];
      const double* b = p[(i + 2) % 3];
      double edge[3], m[3];
      for (int k = 0; k < 3; ++k) edge[k] = b[k] - a[k];
      cross(edge, n, m);  // in the plane, perpendicular to the edge, away from corner i
      lengths[i] = std::sqrt(dot(edge, edge));
      if (i < 2) {
        for (int k = 0; k < 3; ++k) out.m[i][k] = m[k] / lengths[i];
        out.mOffset[i] = dot(out.m[i], a);
      }
      out.a[i] = lengths[i] / (4.0 * M_PI * out.area);
    }
    out.t2Base = twiceArea / lengths[2];
    out.t2From0 = lengths[0] / lengths[2];
    out.t2From1 = lengths[1] / lengths[2];
    // m_2 = −(|e_0| m_0 + |e_1| m_1)/|e_2| (the edge normals weighted by length sum to 0).
    double m2[3];
    for (int k = 0; k < 3; ++k) m2[k] = -(lengths[0] * out.m[0][k] + lengths[1] * out.m[1][k]) / lengths[2];
    out.mm[0] = dot(out.m[0], out.m[1]);
    out.mm[1] = dot(out.m[1], m2);
    out.mm[2] = dot(m2, out.m[0]);
    const int32_t ti = static_cast<int32_t>(cage.triangles.size());
    for (int i = 0; i < 3; ++i) {
      const int32_t a = out.v[(i + 1) % 3], b = out.v[(i + 2) % 3];
      const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
      halfEdges.push_back({key, ti, i});
    }
    cage.triangles.push_back(out);
  }
  if (cage.triangles.empty()) return Status::EmptyMesh;

  std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& a, const HalfEdge& b) { return a.key < b.key; });
  for (size_t i = 0; i < halfEdges.size(); ++i) {
    if (i == 0 || halfEdges[i].key != halfEdges[i - 1].key) {
      const int32_t a = static_cast<int32_t>(halfEdges[i].key >> 32), b = static_cast<int32_t>(halfEdges[i].key & 0xffffffffu);
      cage.edgeA.push_back(a);
      cage.edgeB.push_back(b);
      const double dx = cage.x[a] - cage.x[b], dy = cage.y[a] - cage.y[b], dz = cage.z[a] - cage.z[b];
      cage.edgeLength.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    cage.triangles[halfEdges[i].triangle].e[halfEdges[i].corner] = static_cast<int32_t>(cage.edgeA.size() - 1);
  }
  return Status::Ok;
}

double greenTriangleDistance2(const GreenCage& cage, const GreenTriangle& t, const double* x) {
  // Closest point by regions (Ericson, Real-Time Collision Detection, 5.1.5).
  double a[3], b[3], c[3];
  const int32_t* v = t.v;
  const double* coords[3] = {cage.x.data(), cage.y.data(), cage.z.data()};
  for (int k = 0; k < 3; ++k) a[k] = coords[k][v[0]], b[k] = coords[k][v[1]], c[k] = coords[k][v[2]];
  double ab[3], ac[3], ap[3];
  for (int k = 0; k < 3; ++k) ab[k] = b[k] - a[k], ac[k] = c[k] - a[k], ap[k] = x[k] - a[k];
  auto dist2To = [&](double u, double w) {  // point a + u·ab + w·ac
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = a[k] + u * ab[k] + w * ac[k] - x[k];
      s += d * d;
    }
    return s;
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return dist2To(0, 0);
  double bp[3], cp[3];
  for (int k = 0; k < 3; ++k) bp[k] = x[k] - b[k], cp[k] = x[k] - c[k];
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist2To(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist2To(d1 / (d1 - d3), 0);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist2To(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist2To(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return dist2To(1 - w, w);
  }
  const double denom = 1.0 / (va + vb + vc);
  return dist2To(vb * denom, vc * denom);
}

}  // namespace cagedeform
