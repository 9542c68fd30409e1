#include "mvc/mvc_reference.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mvc/mvc_cage.h"

namespace cagedeform {

Status meanValueCoordinatesReference(const double* points, int pointCount, const double* cageVertices,
                                     int cageVertexCount, const int32_t* cageTriangles,
                                     int cageTriangleCount, double* weights) {
  Status status = validateMvcArguments(points, pointCount, cageVertices, cageVertexCount, cageTriangles,
                                       cageTriangleCount, weights);
  if (status != Status::Ok) return status;
  const double diagonal = cageDiagonal(cageVertices, cageTriangles, cageTriangleCount);
  // A cage too large for doubles is non-finite input, as the optimized kernel reports it.
  if (!(diagonal > 0) || !std::isfinite(diagonal)) return diagonal > 0 ? Status::NonFiniteInput : Status::EmptyMesh;
  std::vector<int32_t> kept;
  std::vector<char> used(cageVertexCount, 0);
  for (int t = 0; t < cageTriangleCount; ++t) {
    const int32_t* v = cageTriangles + 3 * t;
    if (isDegenerateTriangle(cageVertices + 3 * v[0], cageVertices + 3 * v[1], cageVertices + 3 * v[2], diagonal))
      continue;
    kept.push_back(t);
    used[v[0]] = used[v[1]] = used[v[2]] = 1;
  }
  if (kept.empty()) return Status::EmptyMesh;

  const double eps = kMvcReferenceAngleEpsilon;
  std::vector<double> d(cageVertexCount), u(3 * cageVertexCount), w(cageVertexCount);
  for (int p = 0; p < pointCount; ++p) {
    const double* x = points + 3 * p;
    std::fill(w.begin(), w.end(), 0.0);
    int nearest = -1;
    for (int j = 0; j < cageVertexCount; ++j) {
      if (!used[j]) continue;
      const double e[3] = {cageVertices[3 * j] - x[0], cageVertices[3 * j + 1] - x[1], cageVertices[3 * j + 2] - x[2]};
      d[j] = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      for (int k = 0; k < 3; ++k) u[3 * j + k] = e[k] / d[j];
      if (nearest < 0 || d[j] < d[nearest]) nearest = j;
    }
    bool done = false;
    if (d[nearest] < kMvcVertexTolerance * diagonal) {
      w[nearest] = 1.0;
      done = true;
    }
    for (size_t q = 0; q < kept.size() && !done; ++q) {
      const int32_t* v = cageTriangles + 3 * kept[q];
      double theta[3], l[3];
      for (int i = 0; i < 3; ++i) {
        const double* a = &u[3 * v[(i + 1) % 3]];
        const double* b = &u[3 * v[(i + 2) % 3]];
        l[i] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        theta[i] = 2.0 * std::asin(std::min(l[i] / 2.0, 1.0));
      }
      const double h = (theta[0] + theta[1] + theta[2]) / 2.0;
      if (M_PI - h < eps) {
        // x lies on the triangle: 2D barycentric coordinates.
        double b[3], sum = 0;
        for (int i = 0; i < 3; ++i) sum += b[i] = std::sin(theta[i]) * d[v[(i + 2) % 3]] * d[v[(i + 1) % 3]];
        std::fill(w.begin(), w.end(), 0.0);
        for (int i = 0; i < 3; ++i) w[v[i]] += b[i] / sum;
        done = true;
        break;
      }
      double c[3], s[3];
      const double* u0 = &u[3 * v[0]];
      const double* u1 = &u[3 * v[1]];
      const double* u2 = &u[3 * v[2]];
      const double det = u0[0] * (u1[1] * u2[2] - u1[2] * u2[1]) - u0[1] * (u1[0] * u2[2] - u1[2] * u2[0]) +
                         u0[2] * (u1[0] * u2[1] - u1[1] * u2[0]);
      const double sign = det > 0 ? 1.0 : (det < 0 ? -1.0 : 0.0);
      bool coplanar = false;
      for (int i = 0; i < 3; ++i) {
        c[i] = 2.0 * std::sin(h) * std::sin(h - theta[i]) / (std::sin(theta[(i + 1) % 3]) * std::sin(theta[(i + 2) % 3])) - 1.0;
        s[i] = sign * std::sqrt(std::max(0.0, 1.0 - c[i] * c[i]));
        if (!(std::abs(s[i]) > eps)) coplanar = true;
      }
      if (coplanar) continue;  // x is in the triangle's plane, outside it: no contribution
      for (int i = 0; i < 3; ++i) {
        const int next = (i + 1) % 3, prev = (i + 2) % 3;
        w[v[i]] += (theta[i] - c[next] * theta[prev] - c[prev] * theta[next]) / (d[v[i]] * std::sin(theta[next]) * s[prev]);
      }
    }
    if (!done) {
      double total = 0;
      for (int j = 0; j < cageVertexCount; ++j) total += w[j];
      double check = 0;
      for (int j = 0; j < cageVertexCount; ++j) check += std::abs(w[j] / total);
      if (std::isfinite(check) && total != 0) {
        for (int j = 0; j < cageVertexCount; ++j) w[j] /= total;
      } else {
        std::fill(w.begin(), w.end(), 0.0);
        w[nearest] = 1.0;
      }
    }
    for (int j = 0; j < cageVertexCount; ++j) weights[static_cast<size_t>(j) * pointCount + p] = w[j];
  }
  return Status::Ok;
}

}  // namespace cagedeform
