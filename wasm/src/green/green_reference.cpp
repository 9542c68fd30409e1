#include "green/green_reference.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "green/green_cage.h"
#include "mvc/mvc_cage.h"

namespace cagedeform {
namespace {

struct Vec {
  double x, y, z;
  Vec operator+(const Vec& b) const { return {x + b.x, y + b.y, z + b.z}; }
  Vec operator-(const Vec& b) const { return {x - b.x, y - b.y, z - b.z}; }
  Vec operator*(double s) const { return {x * s, y * s, z * s}; }
};
double dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(const Vec& a, const Vec& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }
double clampedAcos(double c) { return std::acos(std::max(-1.0, std::min(1.0, c))); }

// The paper's GCTriInt(p, v1, v2, η): the integral over triangle (p, v1, v2) of
// 1/|ξ − η| (times −1/(4π)), for η on the line through p normal to the triangle's plane.
double gcTriInt(const Vec& p, const Vec& v1, const Vec& v2, const Vec& eta) {
  const double alpha = clampedAcos(dot(v2 - v1, p - v1) / (norm(v2 - v1) * norm(p - v1)));
  const double beta = clampedAcos(dot(v1 - p, v2 - p) / (norm(v1 - p) * norm(v2 - p)));
  const double lambda = dot(p - v1, p - v1) * std::sin(alpha) * std::sin(alpha);
  const double c = dot(p - eta, p - eta);
  const double sqrtC = std::sqrt(c), sqrtLambda = std::sqrt(lambda);
  double integral[2];
  const double thetas[2] = {M_PI - alpha, M_PI - alpha - beta};
  for (int i = 0; i < 2; ++i) {
    const double s = std::sin(thetas[i]), cs = std::cos(thetas[i]);
    // When p lies on the line through v1 and v2 (λ = 0) the second term is 0 · log 0 → 0.
    const double logTerm = lambda > 0 ? sqrtLambda * std::log(2.0 * sqrtLambda * s * s / ((1.0 - cs) * (1.0 - cs)) *
                                         (1.0 - 2.0 * c * cs / (c * (1.0 + cs) + lambda +
                                                                std::sqrt(lambda * lambda + lambda * c * s * s))))
                                      : 0.0;
    integral[i] = -sign(s) / 2.0 * (2.0 * sqrtC * std::atan(sqrtC * cs / std::sqrt(lambda + s * s * c)) + logTerm);
  }
  return -1.0 / (4.0 * M_PI) * std::abs(integral[0] - integral[1] - sqrtC * beta);
}

}  // namespace

Status greenCoordinatesReference(const double* points, int pointCount, const double* cageVertices,
                                 int cageVertexCount, const int32_t* cageTriangles, int cageTriangleCount,
                                 double* coordinates) {
  Status status = validateMvcArguments(points, pointCount, cageVertices, cageVertexCount, cageTriangles,
                                       cageTriangleCount, coordinates);
  if (status != Status::Ok) return status;
  const double diagonal = cageDiagonal(cageVertices, cageTriangles, cageTriangleCount);
  if (!(diagonal > 0) || !std::isfinite(diagonal)) return diagonal > 0 ? Status::NonFiniteInput : Status::EmptyMesh;
  const int orientation = greenCageOrientation(cageVertices, cageTriangles, cageTriangleCount);
  std::vector<int32_t> kept;
  for (int t = 0; t < cageTriangleCount; ++t) {
    const int32_t* v = cageTriangles + 3 * t;
    if (!isDegenerateTriangle(cageVertices + 3 * v[0], cageVertices + 3 * v[1], cageVertices + 3 * v[2], diagonal))
      kept.push_back(t);
  }
  if (kept.empty()) return Status::EmptyMesh;

  const size_t rows = static_cast<size_t>(cageVertexCount) + cageTriangleCount;
  std::vector<double> row(rows);
  auto vertex = [&](int i) { return Vec{cageVertices[3 * i], cageVertices[3 * i + 1], cageVertices[3 * i + 2]}; };
  for (int q = 0; q < pointCount; ++q) {
    const Vec eta{points[3 * q], points[3 * q + 1], points[3 * q + 2]};
    std::fill(row.begin(), row.end(), 0.0);
    for (int32_t t : kept) {
      int32_t ids[3] = {cageTriangles[3 * t], cageTriangles[3 * t + 1], cageTriangles[3 * t + 2]};
      if (orientation < 0) std::swap(ids[1], ids[2]);
      Vec v[3];
      for (int l = 0; l < 3; ++l) v[l] = vertex(ids[l]) - eta;
      const Vec raw = cross(v[1] - v[0], v[2] - v[0]);
      const Vec n = raw * (1.0 / norm(raw));
      const Vec p = n * dot(v[0], n);
      double s[3], I[3], II[3];
      Vec N[3];
      for (int l = 0; l < 3; ++l) {
        const Vec& a = v[l];
        const Vec& b = v[(l + 1) % 3];
        s[l] = sign(dot(cross(a - p, b - p), n));
        I[l] = gcTriInt(p, a, b, Vec{0, 0, 0});
        II[l] = gcTriInt(Vec{0, 0, 0}, b, a, Vec{0, 0, 0});
        const Vec qv = cross(b, a);
        N[l] = qv * (1.0 / norm(qv));
      }
      const double total = -std::abs(s[0] * I[0] + s[1] * I[1] + s[2] * I[2]);
      row[cageVertexCount + t] = -total;
      const Vec w = n * total + N[0] * II[0] + N[1] * II[1] + N[2] * II[2];
      if (norm(w) > 1e-300) {
        for (int l = 0; l < 3; ++l) {
          const Vec& next = N[(l + 1) % 3];
          row[ids[l]] += dot(next, w) / dot(next, v[l]);
        }
      }
    }
    for (size_t r = 0; r < rows; ++r) coordinates[r * pointCount + q] = row[r];
  }
  return Status::Ok;
}

}  // namespace cagedeform
