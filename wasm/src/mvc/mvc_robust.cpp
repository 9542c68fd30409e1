#include "mvc/mvc_robust.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cagedeform {
namespace {

// |v| without overflow or underflow for any finite v.
double safeNorm(double x, double y, double z) {
  const double m = std::max({std::abs(x), std::abs(y), std::abs(z)});
  if (!(m > 0) || !std::isfinite(m)) return m;
  x /= m, y /= m, z /= m;
  return m * std::sqrt(x * x + y * y + z * z);
}

void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void setSingle(const MvcCage& cage, int v, double* w) {
  std::fill(w, w + cage.vertexIds.size(), 0.0);
  w[v] = 1.0;
}

}  // namespace

int nearestCageVertex(const MvcCage& cage, const double* point) {
  const int n = static_cast<int>(cage.vertexIds.size());
  double y[3];
  for (int k = 0; k < 3; ++k) y[k] = (point[k] - cage.centre[k]) * cage.scale;
  int best = 0;
  if (std::isfinite(y[0]) && std::isfinite(y[1]) && std::isfinite(y[2])) {
    double bestDistance = INFINITY;
    for (int v = 0; v < n; ++v) {
      const double d = safeNorm(cage.x[v] - y[0], cage.y[v] - y[1], cage.z[v] - y[2]);
      if (d < bestDistance) bestDistance = d, best = v;
    }
    return best;
  }
  // Too far to even normalize: the nearest vertex is the one furthest along the direction.
  double dir[3];
  for (int k = 0; k < 3; ++k) dir[k] = point[k] * 0x1p-600 - cage.centre[k] * 0x1p-600;
  double bestAlong = -INFINITY;
  for (int v = 0; v < n; ++v) {
    const double along = cage.x[v] * dir[0] + cage.y[v] * dir[1] + cage.z[v] * dir[2];
    if (along > bestAlong) bestAlong = along, best = v;
  }
  return best;
}

void robustMeanValueWeights(const MvcCage& cage, const double* point, double* w) {
  const int n = static_cast<int>(cage.vertexIds.size());
  double x[3];
  for (int k = 0; k < 3; ++k) x[k] = (point[k] - cage.centre[k]) * cage.scale;
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    return setSingle(cage, nearestCageVertex(cage, point), w);

  std::vector<double> u(3 * n), d(n);
  int nearest = 0;
  for (int v = 0; v < n; ++v) {
    const double e[3] = {cage.x[v] - x[0], cage.y[v] - x[1], cage.z[v] - x[2]};
    d[v] = safeNorm(e[0], e[1], e[2]);
    for (int k = 0; k < 3; ++k) u[3 * v + k] = d[v] > 0 ? e[k] / d[v] : 0.0;
    if (d[v] < d[nearest]) nearest = v;
  }
  if (!(d[nearest] >= kMvcVertexTolerance)) return setSingle(cage, nearest, w);

  // On a triangle (or its edge): barycentric weights of the projection onto its plane.
  std::vector<char> skip(cage.triangles.size(), 0);
  for (size_t t = 0; t < cage.triangles.size(); ++t) {
    const MvcTriangle& tri = cage.triangles[t];
    double p[3][3];
    for (int i = 0; i < 3; ++i) p[i][0] = cage.x[tri.v[i]], p[i][1] = cage.y[tri.v[i]], p[i][2] = cage.z[tri.v[i]];
    double e1[3], e2[3], normal[3], r[3];
    for (int k = 0; k < 3; ++k) e1[k] = p[1][k] - p[0][k], e2[k] = p[2][k] - p[0][k], r[k] = x[k] - p[0][k];
    cross(e1, e2, normal);
    const double twiceArea = std::sqrt(dot(normal, normal));
    if (!(std::abs(dot(r, normal)) < kMvcPlaneTolerance * twiceArea)) continue;
    double b[3];
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      double rj[3], rk[3], c[3];
      for (int a = 0; a < 3; ++a) rj[a] = p[j][a] - x[a], rk[a] = p[k][a] - x[a];
      cross(rj, rk, c);
      b[i] = dot(c, normal) / (twiceArea * twiceArea);
      const double edgeLength = safeNorm(p[k][0] - p[j][0], p[k][1] - p[j][1], p[k][2] - p[j][2]);
      // b_i · 2A / |edge_i| is the signed distance of the projection to edge i's line.
      if (b[i] * twiceArea < -kMvcPlaneTolerance * edgeLength) inside = false;
    }
    if (inside) {
      std::fill(w, w + n, 0.0);
      double sum = 0;
      for (double& bi : b) bi = std::max(bi, 0.0), sum += bi;
      for (int i = 0; i < 3; ++i) w[tri.v[i]] += sum > 0 ? b[i] / sum : 1.0 / 3.0;
      return;
    }
    skip[t] = 1;  // coplanar but outside: the projected spherical triangle has no area
  }

  std::fill(w, w + n, 0.0);
  for (size_t t = 0; t < cage.triangles.size(); ++t) {
    if (skip[t]) continue;
    const MvcTriangle& tri = cage.triangles[t];
    const double* uc[3] = {&u[3 * tri.v[0]], &u[3 * tri.v[1]], &u[3 * tri.v[2]]};
    double normals[3][3], m[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      const double* a = uc[(i + 1) % 3];
      const double* b = uc[(i + 2) % 3];
      cross(a, b, normals[i]);
      const double s = 0.5 * safeNorm(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      const double c = 0.5 * safeNorm(a[0] + b[0], a[1] + b[1], a[2] + b[2]);
      const double theta = 2.0 * std::atan2(s, c);
      const double sinTheta = 2.0 * s * c;
      // θ/(2 sin θ) → 1/2 as θ → 0; θ → π would put the point on this edge (handled above).
      const double f = sinTheta > 1e-300 ? theta / (2.0 * sinTheta) : (theta < 1.0 ? 0.5 : 0.0);
      for (int k = 0; k < 3; ++k) m[k] += f * normals[i][k];
    }
    const double det = dot(uc[0], normals[0]);
    if (!(std::abs(det) > 0)) continue;
    for (int i = 0; i < 3; ++i) w[tri.v[i]] += dot(m, normals[i]) / (det * d[tri.v[i]]);
  }

  double total = 0;
  for (int v = 0; v < n; ++v) total += w[v];
  bool finite = std::isfinite(total) && total != 0;
  if (finite) {
    const double inverse = 1.0 / total;
    double check = 0;
    for (int v = 0; v < n; ++v) w[v] *= inverse, check += std::abs(w[v]);
    finite = check < kMvcMaxWeightMagnitude;  // false for NaN too
  }
  if (!finite) setSingle(cage, nearest, w);
}

}  // namespace cagedeform
