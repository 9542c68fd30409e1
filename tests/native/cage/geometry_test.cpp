// Geometric kernels of the cage module against independent oracles: triangle/triangle
// intersection (Möller–Trumbore edge piercing), winding numbers (ray count vs solid angles),
// point/triangle distance, the cotangent Laplacian and the PCA frame.
#include <gtest/gtest.h>

#include <random>

#include "cage/cotangent_laplacian.h"
#include "cage/pca_frame.h"
#include "cage/point_triangle_distance.h"
#include "cage/triangle_bvh.h"
#include "cage/triangle_intersection.h"
#include "cage/winding_number.h"

namespace cagedeform {
namespace {

Vec3 randomPoint(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Vec3(u(rng), u(rng), u(rng));
}

// Segment [p, q] crosses triangle t (general position). `margin` reports how close the
// decision was (smallest barycentric or segment parameter distance to a boundary).
bool segmentPierces(const Vec3& p, const Vec3& q, const Triangle3& t, double& margin) {
  const Vec3 d = q - p, e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-12) {
    margin = 0;
    return false;
  }
  const Vec3 s = p - t.p[0];
  const double u = s.dot(h) / det;
  const Vec3 qv = s.cross(e1);
  const double v = d.dot(qv) / det, w = e2.dot(qv) / det;
  margin = std::min({std::abs(u), std::abs(v), std::abs(1 - u - v), std::abs(w), std::abs(1 - w)});
  return u >= 0 && v >= 0 && u + v <= 1 && w >= 0 && w <= 1;
}

class TriangleTriangleOracle : public ::testing::TestWithParam<unsigned> {};

TEST_P(TriangleTriangleOracle, AgreesWithEdgePiercing) {
  std::mt19937 rng(GetParam());
  int hits = 0, checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Triangle3 a{{randomPoint(rng, 1), randomPoint(rng, 1), randomPoint(rng, 1)}};
    Triangle3 b{{randomPoint(rng, 1), randomPoint(rng, 1), randomPoint(rng, 1)}};
    // Non-coplanar triangles intersect iff an edge of one pierces the other.
    bool pierced = false;
    double closest = 1;
    for (int k = 0; k < 3; ++k) {
      double m1, m2;
      pierced |= segmentPierces(a.p[k], a.p[(k + 1) % 3], b, m1);
      pierced |= segmentPierces(b.p[k], b.p[(k + 1) % 3], a, m2);
      closest = std::min({closest, m1, m2});
    }
    if (closest < 1e-6) continue;  // too close to call for the oracle
    ++checked;
    hits += pierced;
    EXPECT_EQ(trianglesIntersect(a, b, 0.0), pierced) << "trial " << trial;
    EXPECT_EQ(trianglesIntersect(b, a, 0.0), pierced) << "trial " << trial;
  }
  EXPECT_GT(checked, 2500);
  EXPECT_GT(hits, 200);
  EXPECT_LT(hits, checked - 200);
}

TEST_P(TriangleTriangleOracle, GapWiderThanToleranceSeparates) {
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 1000; ++trial) {
    Vec3 n(unit(rng), unit(rng), unit(rng));
    if (n.norm() < 0.1) continue;
    n.normalize();
    const double gap = 1e-3 + 0.1 * std::abs(unit(rng));
    Triangle3 a, b;
    for (Vec3& p : a.p) p = randomPoint(rng, 1) - (std::abs(unit(rng)) + 2) * n;  // below the plane n.x = 0
    for (Vec3& p : a.p) p -= std::max(0.0, p.dot(n)) * n;
    for (Vec3& p : b.p) p = randomPoint(rng, 1), p += (gap - p.dot(n) + std::abs(unit(rng))) * n;
    EXPECT_FALSE(trianglesIntersect(a, b, 0.5 * gap)) << trial;  // a real gap wider than the tolerance
    EXPECT_TRUE(trianglesIntersect(a, b, 1e3));                   // a huge tolerance always touches
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, TriangleTriangleOracle, ::testing::Values(5u, 99u, 31337u),
                         [](const ::testing::TestParamInfo<unsigned>& info) {
                           return "seed" + std::to_string(info.param);
                         });

TEST(TriangleIntersection, CoplanarAndDegenerateCases) {
  const Triangle3 a{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}};
  EXPECT_TRUE(trianglesIntersect(a, {{Vec3(0.2, 0.2, 0), Vec3(2, 0.2, 0), Vec3(0.2, 2, 0)}}, 0));   // coplanar overlap
  EXPECT_FALSE(trianglesIntersect(a, {{Vec3(0.6, 0.6, 0), Vec3(2, 0.6, 0), Vec3(0.6, 2, 0)}}, 0));  // coplanar apart
  EXPECT_TRUE(trianglesIntersect(a, {{Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0)}}, 0));            // shared corner
  // A segment-like (degenerate) triangle piercing a, and one passing beside it.
  EXPECT_TRUE(trianglesIntersect(a, {{Vec3(0.2, 0.2, -1), Vec3(0.2, 0.2, 1), Vec3(0.2, 0.2, 0.5)}}, 0));
  EXPECT_FALSE(trianglesIntersect(a, {{Vec3(0.8, 0.8, -1), Vec3(0.8, 0.8, 1), Vec3(0.8, 0.8, 0.5)}}, 0));
  // Parallel segments and points.
  EXPECT_FALSE(trianglesIntersect({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)}},
                                  {{Vec3(0, 1e-3, 0), Vec3(1, 1e-3, 0), Vec3(1, 1e-3, 0)}}, 1e-6));
  EXPECT_FALSE(trianglesIntersect({{Vec3(3, 3, 3), Vec3(3, 3, 3), Vec3(3, 3, 3)}}, a, 1e-6));
  EXPECT_TRUE(trianglesIntersect({{Vec3(0.1, 0.1, 0), Vec3(0.1, 0.1, 0), Vec3(0.1, 0.1, 0)}}, a, 1e-6));
}

TEST(TriangleIntersection, NeighboursInAMeshOnlyMeetWhenFolded) {
  // A flat fan around vertex 0 and the shared-edge neighbour of its first triangle.
  const Vec3 p[] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
  const int32_t f0[3] = {0, 1, 2}, f1[3] = {0, 2, 3}, f2[3] = {0, 3, 4};
  const Triangle3 t0{{p[0], p[1], p[2]}}, t1{{p[0], p[2], p[3]}}, t2{{p[0], p[3], p[4]}};
  EXPECT_FALSE(meshTrianglesIntersect(f0, t0, f1, t1, 1e-9));  // edge neighbours, flat
  EXPECT_FALSE(meshTrianglesIntersect(f0, t0, f2, t2, 1e-9));  // vertex neighbours, flat
  // Fold t1 over onto t0: same plane, same side of the shared edge (0, 2).
  const Triangle3 folded{{p[0], p[2], Vec3(0.5, 0.2, 0)}};
  const int32_t ff[3] = {0, 2, 5};
  EXPECT_TRUE(meshTrianglesIntersect(f0, t0, ff, folded, 1e-9));
  // A vertex neighbour that pierces t0 away from the shared vertex.
  const Triangle3 pierce{{p[0], Vec3(0.3, 0.3, -1), Vec3(0.3, 0.3, 1)}};
  const int32_t fp[3] = {0, 6, 7};
  EXPECT_TRUE(meshTrianglesIntersect(f0, t0, fp, pierce, 1e-9));
  // A vertex neighbour standing up out of the plane only meets t0 at the vertex.
  const Triangle3 upright{{p[0], Vec3(-1, -1, 1), Vec3(-1, -1, 2)}};
  EXPECT_FALSE(meshTrianglesIntersect(f0, t0, fp, upright, 1e-9));
  const int32_t same[3] = {2, 0, 1};
  EXPECT_TRUE(meshTrianglesIntersect(f0, t0, same, {{p[2], p[0], p[1]}}, 1e-9));  // a repeated triangle
}

// A closed, outward octahedron.
void octahedron(std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F) {
  V = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  F = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}

TEST(WindingNumber, RayCountMatchesSolidAngles) {
  std::vector<Vec3> V;
  std::vector<std::array<int32_t, 3>> F;
  octahedron(V, F);
  std::vector<Triangle3> tris;
  for (const auto& f : F) tris.push_back({{V[f[0]], V[f[1]], V[f[2]]}});
  TriangleBvh bvh;
  bvh.build(tris);
  std::mt19937 rng(8);
  int inside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 q = randomPoint(rng, 1.5);
    const double direct = windingNumberDirect(V, F, q);
    const bool in = std::abs(q.x()) + std::abs(q.y()) + std::abs(q.z()) < 1;
    EXPECT_NEAR(direct, in ? 1.0 : 0.0, 1e-9);
    int ray = -7;
    ASSERT_TRUE(windingNumberByRay(bvh, q, ray));
    EXPECT_EQ(ray, in ? 1 : 0);
    inside += in;
  }
  EXPECT_GT(inside, 50);  // the octahedron fills 5 % of the sampled cube
  // Points on axes and diagonals, where rays of simple directions would graze edges.
  for (const Vec3& q : {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(0.25, 0.25, 0.25), Vec3(2, 0, 0), Vec3(1, 1, 1)}) {
    int ray;
    ASSERT_TRUE(windingNumberByRay(bvh, q, ray));
    EXPECT_EQ(ray, std::abs(q.x()) + std::abs(q.y()) + std::abs(q.z()) < 1 ? 1 : 0);
  }
  int onSurface;
  EXPECT_FALSE(windingNumberByRay(bvh, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3), onSurface));  // on a face
}

TEST(PointTriangleDistance, MatchesDenseSampling) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    const Triangle3 t{{randomPoint(rng, 1), randomPoint(rng, 1), randomPoint(rng, 1)}};
    const Vec3 q = randomPoint(rng, 2);
    double best = 1e300;
    const int steps = 200;
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        const Vec3 p = t.p[0] + (t.p[1] - t.p[0]) * i / steps + (t.p[2] - t.p[0]) * j / steps;
        best = std::min(best, (p - q).squaredNorm());
      }
    const double exact = pointTriangleSquaredDistance(q, t);
    EXPECT_LE(exact, best + 1e-12);
    EXPECT_NEAR(std::sqrt(exact), std::sqrt(best), 2e-2);
  }
}

TEST(CotangentLaplacian, ConstantsAreInTheNullSpaceAndPlanesAreHarmonic) {
  // A bumpy 5x5 grid of quads in the plane z = 0 (all interior vertices planar).
  std::vector<Vec3> V;
  std::vector<std::array<int32_t, 3>> F;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 5; ++i) V.emplace_back(i + jitter(rng), j + jitter(rng), 0);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const int a = j * 6 + i;
      F.push_back({a, a + 1, a + 7});
      F.push_back({a, a + 7, a + 6});
    }
  const Eigen::SparseMatrix<double> W = cotangentWeights(V, F, -1e300, 1e300);
  const Eigen::SparseMatrix<double> L = laplacianFromWeights(W);
  EXPECT_LT((L * Eigen::VectorXd::Ones(V.size())).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((Eigen::MatrixXd(L) - Eigen::MatrixXd(L).transpose()).cwiseAbs().maxCoeff(), 1e-15);
  // Linear precision: L x = 0 at interior vertices of a planar mesh.
  Eigen::VectorXd x(V.size()), y(V.size());
  for (size_t v = 0; v < V.size(); ++v) x[v] = V[v].x(), y[v] = V[v].y();
  const Eigen::VectorXd Lx = L * x, Ly = L * y;
  for (int j = 1; j < 5; ++j)
    for (int i = 1; i < 5; ++i) {
      EXPECT_NEAR(Lx[j * 6 + i], 0.0, 1e-12);
      EXPECT_NEAR(Ly[j * 6 + i], 0.0, 1e-12);
    }
  // Clamped weights keep the null space and make every weight positive.
  const Eigen::SparseMatrix<double> Wc = cotangentWeights(V, F, 1e-2, 1e2);
  EXPECT_LT((laplacianFromWeights(Wc) * Eigen::VectorXd::Ones(V.size())).cwiseAbs().maxCoeff(), 1e-12);
  for (int c = 0; c < Wc.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Wc, c); it; ++it) EXPECT_GE(it.value(), 1e-2);
}

TEST(PcaFrame, FindsTheLongAxisDeterministically) {
  // A box stretched along (1, 1, 0): the first axis must be +-(1, 1, 0)/sqrt 2, sign fixed.
  std::vector<double> pts;
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const double s = 10 * u(rng), t = u(rng), w = 0.1 * u(rng);
    pts.insert(pts.end(), {5 + (s - t) / std::sqrt(2.0), -3 + (s + t) / std::sqrt(2.0), 2 + w});
  }
  const PcaFrame f = computePcaFrame(pts.data(), 500);
  EXPECT_NEAR(f.axes.col(0).x(), 1 / std::sqrt(2.0), 1e-2);
  EXPECT_NEAR(f.axes.col(0).y(), 1 / std::sqrt(2.0), 1e-2);
  EXPECT_NEAR(std::abs(f.axes.col(2).z()), 1.0, 1e-3);
  EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
  EXPECT_LT((f.axes.transpose() * f.axes - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  for (int k = 0; k < 2; ++k) {
    Eigen::Index big;
    f.axes.col(k).cwiseAbs().maxCoeff(&big);
    EXPECT_GT(f.axes(big, k), 0.0);
  }
  const Vec3 p(1, 2, 3);
  EXPECT_LT((f.toWorld(f.toLocal(p)) - p).norm(), 1e-12);
}

}  // namespace
}  // namespace cagedeform
