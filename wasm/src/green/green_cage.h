// Per-call preparation of a cage for the Green coordinates kernels: coordinates normalized to
// the cage's bounding box (as for MVC, mvc/mvc_cage.h, whose argument checks and degenerate-
// triangle rule are reused), triangles ordered so that their normals point out of the cage,
// the unique undirected edge list (each edge's line integral at a point is shared by its two
// triangles), and the per-triangle constants of the closed forms (green_coordinates.cpp).
#pragma once
#include <cstdint>
#include <vector>

#include "common/status.h"
#include "mvc/mvc_cage.h"

namespace cagedeform {

// Points closer than this to a cage vertex (units of the cage diagonal) use this distance
// instead; cos²(θ/2) of an edge seen at angle θ → π (a point on the edge) is clamped to
// kGreenMinEdgeCos2. Both only matter for points ON the cage, where the coordinates have no
// meaning; they keep every output finite.
constexpr double kGreenMinVertexDistance = 1e-12;
constexpr double kGreenMinEdgeCos2 = 1e-290;

// +1 when the triangles, as given, wind so that their normals (p1 − p0) × (p2 − p0) point out
// of the closed cage (positive signed volume), −1 when they point in. Both kernels and the
// per-frame face terms use this, so either consistent orientation gives the same coordinates.
// @param[in] cageVertices  #C by 3; @param[in] cageTriangles #T by 3 (indices in range)
int greenCageOrientation(const double* cageVertices, const int32_t* cageTriangles, int cageTriangleCount);

struct GreenTriangle {
  int32_t v[3];          // local vertex indices, in outward order
  int32_t e[3];          // e[i]: local edge opposite corner i, i.e. (v[i+1], v[i+2])
  int32_t face;          // index of the triangle in the caller's list (its ψ row)
  double n[3];           // outward unit normal
  double nOffset;        // n · p0, so the height of p0 over a point x is nOffset − n · x
  double m[2][3];        // m[k]: unit normal of edge k in the triangle's plane, pointing out of it
  double mOffset[2];     // m[k] · (a point of edge k)
  // Edge 2 is the longest (corners are rotated so): its in-plane distance follows from the
  // other two by Σ_k t_k |e_k| = 2A as t_2 = t2Base − t2From0 t_0 − t2From1 t_1, with
  // coefficients ≤ 1, so nothing is amplified.
  double t2Base, t2From0, t2From1;
  double area;
  double a[3];           // |edge i| / (4π area) (the kernel carries Ω/2 and L/2)
  double mm[3];          // m[0]·m[1], m[1]·m[2], m[2]·m[0]
};

// The frame, vertex and edge lists as for MVC (mvc/mvc_cage.h's NormalizedCage).
struct GreenCage : NormalizedCage {
  int originalTriangleCount = 0;
  int orientation = 1;                    // greenCageOrientation of the input
  std::vector<double> edgeLength;         // normalized
  std::vector<GreenTriangle> triangles;   // non-degenerate triangles
};

// Builds the prepared cage; arguments must have passed validateMvcArguments.
// @return EmptyMesh when every triangle is degenerate, NonFiniteInput when the cage is too
//         large for doubles, else Ok
Status prepareGreenCage(const double* cageVertices, int cageVertexCount, const int32_t* cageTriangles,
                        int cageTriangleCount, GreenCage& cage);

// Squared distance from x to triangle t of the prepared cage (normalized coordinates).
double greenTriangleDistance2(const GreenCage& cage, const GreenTriangle& t, const double* x);

}  // namespace cagedeform
