// Helpers shared by the Green coordinates tests: evaluation through both kernels, the cage's
// outward unit normals, x = Σ φ v + Σ ψ (face vector) for one point, an independent inside test.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "cage/winding_number.h"
#include "green/green_cage.h"
#include "green/green_coordinates.h"
#include "green/green_interpolate.h"
#include "green/green_reference.h"
#include "mvc/mvc_test_util.h"

namespace cagedeform::testing {

// (#C + #T) by #P float32 from the optimized kernel; empty on a non-Ok status.
inline std::vector<float> greenFast(const std::vector<double>& points, const TriangleMesh& cage,
                                    const std::vector<int32_t>* triangles = nullptr) {
  const std::vector<int32_t>& t = triangles ? *triangles : cage.triangles;
  const int n = static_cast<int>(points.size() / 3);
  std::vector<float> w(static_cast<size_t>(n) * (cage.vertexCount() + t.size() / 3));
  const Status s = greenCoordinates(points.data(), n, cage.vertices.data(), cage.vertexCount(), t.data(),
                                    static_cast<int>(t.size() / 3), w.data());
  if (s != Status::Ok) w.clear();
  return w;
}

inline std::vector<double> greenReference(const std::vector<double>& points, const TriangleMesh& cage) {
  const int n = static_cast<int>(points.size() / 3);
  std::vector<double> w(static_cast<size_t>(n) * (cage.vertexCount() + cage.triangleCount()));
  const Status s = greenCoordinatesReference(points.data(), n, cage.vertices.data(), cage.vertexCount(),
                                             cage.triangles.data(), cage.triangleCount(), w.data());
  if (s != Status::Ok) w.clear();
  return w;
}

// s_t n'_t of every face of `posed` (rest cage `rest`), through the product's per-frame code.
inline std::vector<double> faceVectors(const TriangleMesh& rest, const std::vector<double>& posed) {
  std::vector<double> out(3 * rest.triangleCount());
  greenFaceVectors(rest.vertices.data(), posed.data(), nullptr, rest.triangles.data(),
                   greenCageOrientation(rest.vertices.data(), rest.triangles.data(), rest.triangleCount()), nullptr,
                   rest.triangleCount(), out.data());
  return out;
}

// Outward unit normals of the cage computed here, independently of greenFaceVectors.
inline std::vector<double> outwardNormals(const TriangleMesh& cage) {
  double volume = 0;
  std::vector<double> normals(3 * cage.triangleCount());
  for (int t = 0; t < cage.triangleCount(); ++t) {
    const double* a = &cage.vertices[3 * cage.triangles[3 * t]];
    const double* b = &cage.vertices[3 * cage.triangles[3 * t + 1]];
    const double* c = &cage.vertices[3 * cage.triangles[3 * t + 2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    volume += a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) normals[3 * t + k] = length > 0 ? n[k] / length : 0.0;
  }
  if (volume < 0)
    for (double& x : normals) x = -x;
  return normals;
}

// Σ_c φ_c v_c + Σ_t ψ_t f_t at point p, in double.
template <class W>
inline void combineGreen(const W& w, int pointCount, int p, const std::vector<double>& cageVertices,
                         const std::vector<double>& faceVectors, double* out) {
  const int c = static_cast<int>(cageVertices.size() / 3), t = static_cast<int>(faceVectors.size() / 3);
  out[0] = out[1] = out[2] = 0;
  for (int v = 0; v < c; ++v)
    for (int k = 0; k < 3; ++k) out[k] += static_cast<double>(w[static_cast<size_t>(v) * pointCount + p]) * cageVertices[3 * v + k];
  for (int f = 0; f < t; ++f)
    for (int k = 0; k < 3; ++k)
      out[k] += static_cast<double>(w[static_cast<size_t>(c + f) * pointCount + p]) * faceVectors[3 * f + k];
}

// Whether each point is inside the cage by the generalized winding number (cage/), which
// shares no code with the Green kernel.
inline std::vector<char> insideCage(const std::vector<double>& points, const TriangleMesh& cage) {
  std::vector<Vec3> v;
  for (int i = 0; i < cage.vertexCount(); ++i) v.emplace_back(cage.vertices[3 * i], cage.vertices[3 * i + 1], cage.vertices[3 * i + 2]);
  std::vector<std::array<int32_t, 3>> f;
  for (int t = 0; t < cage.triangleCount(); ++t)
    f.push_back({cage.triangles[3 * t], cage.triangles[3 * t + 1], cage.triangles[3 * t + 2]});
  std::vector<char> inside;
  for (size_t p = 0; p < points.size(); p += 3)
    inside.push_back(std::abs(windingNumberDirect(v, f, Vec3(points[p], points[p + 1], points[p + 2]))) > 0.5);
  return inside;
}

}  // namespace cagedeform::testing
