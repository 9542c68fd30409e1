#include "cage/optimize_cage.h"

#include <algorithm>
#include <cmath>

#include "cage/cage_editor.h"
#include "cage/enclose_cage.h"
#include "cage/mesh_intersection.h"
#include "cage/point_triangle_distance.h"
#include "cage/triangle_box_overlap.h"
#include "cage/triangle_intersection.h"
#include "cage/winding_number.h"

namespace cagedeform {
namespace {

using Faces = std::vector<std::array<int32_t, 3>>;

Triangle3 cornersOf(const std::vector<Vec3>& X, const std::array<int32_t, 3>& t) { return {{X[t[0]], X[t[1]], X[t[2]]}}; }

double volumeOf(const std::vector<Vec3>& V, const Faces& F) {
  double sum = 0.0;
  for (const auto& t : F) sum += V[t[0]].dot(V[t[1]].cross(V[t[2]]));
  return sum / 6.0;
}

// Per vertex: its triangles' area vectors summed (the volume's gradient, times 3), its mean
// edge over its triangles, and its distinct neighbours.
struct Stars {
  std::vector<Vec3> normal;
  std::vector<double> meanEdge;
  std::vector<std::vector<int32_t>> ring;
};

Stars starsOf(const std::vector<Vec3>& V, const Faces& F) {
  Stars s;
  const size_t n = V.size();
  s.normal.assign(n, Vec3::Zero());
  s.meanEdge.assign(n, 0.0);
  s.ring.assign(n, {});
  std::vector<int> count(n, 0);
  for (const auto& t : F) {
    const Vec3 area = 0.5 * (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]);
    double edges = 0.0;
    for (int k = 0; k < 3; ++k) edges += (V[t[k]] - V[t[(k + 1) % 3]]).norm();
    for (int k = 0; k < 3; ++k) {
      s.normal[t[k]] += area;
      s.meanEdge[t[k]] += edges / 3.0;
      ++count[t[k]];
      s.ring[t[k]].push_back(t[(k + 1) % 3]);
    }
  }
  for (size_t v = 0; v < n; ++v) {
    s.meanEdge[v] /= std::max(1, count[v]);
    std::sort(s.ring[v].begin(), s.ring[v].end());
    s.ring[v].erase(std::unique(s.ring[v].begin(), s.ring[v].end()), s.ring[v].end());
  }
  return s;
}

// Step 1: against the gradient, `trust` mean star edges long, smoothed.
std::vector<Vec3> descentSteps(const Stars& s, double trust, int smoothing) {
  const size_t n = s.normal.size();
  std::vector<Vec3> D(n, Vec3::Zero());
  for (size_t v = 0; v < n; ++v) {
    const double len = s.normal[v].norm();
    if (len > 0.0) D[v] = -(trust * s.meanEdge[v] / len) * s.normal[v];
  }
  for (int pass = 0; pass < smoothing; ++pass) {
    std::vector<Vec3> next(n);
    for (size_t v = 0; v < n; ++v) {
      Vec3 mean = Vec3::Zero();
      for (int32_t w : s.ring[v]) mean += D[w];
      next[v] = s.ring[v].empty() ? D[v] : Vec3(0.5 * D[v] + (0.5 / static_cast<double>(s.ring[v].size())) * mean);
    }
    D = std::move(next);
  }
  return D;
}

// Step 2: n . sum_k lambda[k] d_{v[k]} >= bound.
struct Constraint {
  std::array<int32_t, 3> v;
  std::array<double, 3> lambda;
  Vec3 n;
  double bound;
};

// The most constraining mesh point in each barycentric region of one triangle (the cells of
// a grid of kBinSteps steps along each barycentric coordinate): by its height s above it.
constexpr int kBinSteps = 4;
constexpr int kBins = kBinSteps * kBinSteps;
struct FaceBins {
  std::array<double, kBins> height;
  std::array<std::array<double, 3>, kBins> lambda{};
  FaceBins() { height.fill(1e300); }

  // p under triangle t (outward unit normal n, area vector length twice `area2`): kept when
  // it projects inside t and lies at most `band` below it.
  void offer(const Triangle3& t, const Vec3& n, double area2, const Vec3& p, double band) {
    const double s = n.dot(t.p[0] - p);
    if (s < -band || s > band) return;
    const Vec3 q = p + s * n;
    std::array<double, 3> l;
    for (int k = 0; k < 3; ++k)
      l[k] = (t.p[(k + 1) % 3] - q).cross(t.p[(k + 2) % 3] - q).dot(n) / area2;
    if (std::min({l[0], l[1], l[2]}) < -0.02) return;
    double sum = 0.0;
    for (double& x : l) sum += (x = std::max(x, 0.0));
    for (double& x : l) x /= sum;
    const int i = std::min(kBinSteps - 1, static_cast<int>(l[0] * kBinSteps));
    const int j = std::min(kBinSteps - 1, static_cast<int>(l[1] * kBinSteps));
    const int bin = i * kBinSteps + j;
    if (s < height[bin]) {
      height[bin] = s;
      lambda[bin] = l;
    }
  }
};

std::vector<Constraint> linearisedConstraints(const TriangleBvh& mesh, const std::vector<Vec3>& V, const Faces& F,
                                              const Stars& stars, double trust, double clearance) {
  std::vector<Constraint> out;
  for (int32_t f = 0; f < static_cast<int32_t>(F.size()); ++f) {
    const Triangle3 t = cornersOf(V, F[f]);
    const Vec3 area = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
    const double area2 = area.norm();
    if (!(area2 > 0.0)) continue;
    const Vec3 n = area / area2;
    double edge = 0.0;
    for (int32_t v : F[f]) edge = std::max(edge, stars.meanEdge[v]);
    // No point of the triangle moves farther than its farthest corner, at most trust * edge.
    const double band = clearance + trust * edge;
    FaceBins bins;
    const Aabb box = triangleBounds(t).inflated(band);
    const TriangleBoxTester slab(t.p[0], t.p[1], t.p[2]);
    const Vec3 slack = Vec3::Constant(band);
    mesh.traverse([&](const Aabb& node) { return node.overlaps(box) && slab.overlaps(node.center(), node.halfSize() + slack); },
                  [&](int32_t, const Triangle3& m) {
                    for (const Vec3& p : m.p) bins.offer(t, n, area2, p, band);
                    return true;
                  });
    // Samples on a barycentric grid, for meshes whose triangles are large beside the cage's.
    for (int i = 0; i < kBinSteps; ++i)
      for (int j = 0; i + j < kBinSteps; ++j) {
        const double a = (i + 1.0 / 3.0) / (kBinSteps + 1.0 / 3.0), b = (j + 1.0 / 3.0) / (kBinSteps + 1.0 / 3.0);
        const Vec3 q = a * t.p[0] + b * t.p[1] + (1.0 - a - b) * t.p[2];
        Triangle3 nearest;
        if (mesh.squaredDistance(q, nearest) <= band * band) bins.offer(t, n, area2, closestPointOnTriangle(q, nearest), band);
      }
    for (int b = 0; b < kBins; ++b)
      if (bins.height[b] < 1e299) out.push_back({F[f], bins.lambda[b], n, std::min(0.0, clearance - bins.height[b])});
  }
  // Each vertex's distance to its nearest mesh point p, to first order along (x - p) / |x - p|.
  for (int32_t v = 0; v < static_cast<int32_t>(V.size()); ++v) {
    Triangle3 nearest;
    const double distance = std::sqrt(mesh.squaredDistance(V[v], nearest));
    const Vec3 away = V[v] - closestPointOnTriangle(V[v], nearest);
    if (distance > clearance + 2.0 * trust * stars.meanEdge[v] || !(away.norm() > 0.0)) continue;
    out.push_back({{v, v, v}, {1.0, 0.0, 0.0}, away / away.norm(), std::min(0.0, clearance - distance)});
  }
  return out;
}

// Dykstra's algorithm: the projection of D onto the intersection of the constraints'
// half-spaces and the vertices' balls (each set's last correction is undone before it is
// projected onto again, so the passes converge to the nearest point, not just any one).
void project(const std::vector<Constraint>& constraints, const std::vector<double>& radius,
             int passes, std::vector<Vec3>& D) {
  std::vector<double> nu(constraints.size(), 0.0);
  std::vector<Vec3> ball(D.size(), Vec3::Zero());
  for (int pass = 0; pass < passes; ++pass) {
    for (size_t i = 0; i < constraints.size(); ++i) {
      const Constraint& c = constraints[i];
      double value = 0.0, weight = 0.0;
      for (int k = 0; k < 3; ++k) {
        D[c.v[k]] -= (nu[i] * c.lambda[k]) * c.n;
        value += c.lambda[k] * c.n.dot(D[c.v[k]]);
        weight += c.lambda[k] * c.lambda[k];
      }
      nu[i] = weight > 0.0 ? std::max(0.0, (c.bound - value) / weight) : 0.0;
      for (int k = 0; k < 3; ++k) D[c.v[k]] += (nu[i] * c.lambda[k]) * c.n;
    }
    for (size_t v = 0; v < D.size(); ++v) {
      const Vec3 z = D[v] + ball[v];
      const double len = z.norm();
      D[v] = len > radius[v] ? Vec3((radius[v] / len) * z) : z;
      ball[v] = z - D[v];
    }
  }
}

// Step 3: which vertices of a moved cage X (from the valid P) belong to triangles that break a
// promise. Per-triangle mesh contacts and per-vertex clearances are remembered by position,
// so a re-check after some steps were halved only queries what changed.
class JointCheck {
 public:
  JointCheck(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance, double clearance,
             const Faces& F)
      : mesh_(mesh), contacts_(mesh), reps_(representatives), tol_(tolerance), clearance_(clearance), F_(F) {}

  // @param[out] bad  per vertex: a moved vertex of an offending triangle
  // @return whether any triangle offends
  bool offenders(const std::vector<Vec3>& P, const std::vector<Vec3>& X, std::vector<uint8_t>& bad) {
    const size_t m = F_.size();
    bad.assign(X.size(), 0);
    if (checked_.size() != m) {
      checked_.assign(m, Triangle3{{Vec3::Constant(NAN), Vec3::Constant(NAN), Vec3::Constant(NAN)}});
      hits_.assign(m, 0);
    }
    std::vector<uint8_t> movedFace(m, 0), near(X.size(), 0);
    for (size_t v = 0; v < X.size(); ++v) near[v] = X[v] != P[v] && mesh_.squaredDistance(X[v]) < clearance_ * clearance_;
    std::vector<Triangle3> tris(m);
    bool any = false;
    const auto mark = [&](int32_t f) {
      any = true;
      for (int32_t v : F_[f])
        if (X[v] != P[v]) bad[v] = 1;
    };
    for (size_t f = 0; f < m; ++f) {
      tris[f] = cornersOf(X, F_[f]);
      for (int32_t v : F_[f]) movedFace[f] |= X[v] != P[v];
      if (movedFace[f] && (near[F_[f][0]] || near[F_[f][1]] || near[F_[f][2]] ||
                           !triangleIsValid(static_cast<int32_t>(f), cornersOf(P, F_[f]), tris[f])))
        mark(static_cast<int32_t>(f));
    }
    TriangleBvh cage;
    cage.build(tris);
    for (size_t f = 0; f < m; ++f) {
      if (!movedFace[f]) continue;
      const Aabb box = triangleBounds(tris[f]).inflated(tol_);
      cage.traverse([&](const Aabb& node) { return node.overlaps(box); },
                    [&](int32_t g, const Triangle3& tg) {
                      if (static_cast<size_t>(g) == f || (movedFace[g] && static_cast<size_t>(g) < f)) return true;
                      if (triangleBounds(tg).overlaps(box) &&
                          meshTrianglesIntersect(F_[f].data(), tris[f], F_[g].data(), tg, tol_)) {
                        mark(static_cast<int32_t>(f));
                        mark(g);
                      }
                      return true;
                    });
    }
    // Outside the bounds of the moved triangles before and after, the winding number is
    // unchanged (that of the closed surface "after minus before" is 0 there).
    Aabb region;
    for (size_t f = 0; f < m; ++f)
      if (movedFace[f]) region.extend(triangleBounds(tris[f])), region.extend(triangleBounds(cornersOf(P, F_[f])));
    region = region.inflated(tol_);
    if (any) return true;  // the representatives are checked once the triangles pass
    for (const Vec3& q : reps_) {
      if (!region.contains(q)) continue;
      int winding = 0;
      const bool found = windingNumberByRay(cage, q, winding);
      if (found ? winding != 1 : windingNumberDirect(X, F_, q) < 0.5) {
        for (size_t v = 0; v < X.size(); ++v) bad[v] = X[v] != P[v];
        return true;
      }
    }
    return any;
  }

 private:
  // Orientation, shape and no contact with the mesh.
  bool triangleIsValid(int32_t f, const Triangle3& before, const Triangle3& after) {
    const Vec3 nOld = (before.p[1] - before.p[0]).cross(before.p[2] - before.p[0]);
    const Vec3 nNew = (after.p[1] - after.p[0]).cross(after.p[2] - after.p[0]);
    if (!(nNew.dot(nOld) > 0.0) || degenerateTriangle(after) || triangleQuality(after) < kMinTriangleQuality) return false;
    const Triangle3& last = checked_[f];
    if (!(last.p[0] == after.p[0] && last.p[1] == after.p[1] && last.p[2] == after.p[2])) {
      checked_[f] = after;
      hits_[f] = contacts_.hits(after, tol_);
    }
    return !hits_[f];
  }

  const TriangleBvh& mesh_;
  MeshContactQuery contacts_;
  const std::vector<Vec3>& reps_;
  const double tol_, clearance_;
  const Faces& F_;
  std::vector<Triangle3> checked_;  // per triangle: the corners of its last contact query
  std::vector<uint8_t> hits_;       // and its answer

};

// Step 2 for the given radii: the descent steps G projected onto the linearised constraints
// (a vertex of radius 0 stays put). Since 0 is feasible, the projection does not increase the
// volume to first order (|P(G) - G| <= |G| gives P(G) . G >= 0).
std::vector<Vec3> solveStep(const std::vector<Vec3>& G, const std::vector<Constraint>& constraints,
                            const std::vector<double>& radius, int passes) {
  std::vector<Vec3> D = G;
  project(constraints, radius, passes, D);
  for (size_t v = 0; v < D.size(); ++v)
    if (!(radius[v] > 0.0)) D[v] = Vec3::Zero();
  return D;
}

// Step 3: the steps solved again with the radii of offending vertices halved (then 0) until
// the moved cage passes every check. @return the moved cage
std::vector<Vec3> validStep(JointCheck& check, const std::vector<Vec3>& P, const std::vector<Vec3>& G,
                            const std::vector<Constraint>& constraints, std::vector<double> radius,
                            const OptimizeOptions& options) {
  const size_t n = P.size();
  std::vector<int> halved(n, 0);
  std::vector<Vec3> X(n);
  std::vector<uint8_t> bad;
  for (;;) {
    const std::vector<Vec3> D = solveStep(G, constraints, radius, options.projectionPasses);
    for (size_t v = 0; v < n; ++v) X[v] = P[v] + D[v];
    if (!check.offenders(P, X, bad)) return X;
    for (size_t v = 0; v < n; ++v)
      if (bad[v]) radius[v] = ++halved[v] > options.halvings ? 0.0 : 0.5 * radius[v];
  }
}

}  // namespace

Status optimizeCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    const OptimizeOptions& options, std::vector<Vec3>& V, const Faces& F, OptimizeStats& stats,
                    const Progress& progress) {
  stats = OptimizeStats();
  double volume = volumeOf(V, F);
  stats.volumeBefore = stats.volumeAfter = volume;
  JointCheck check(mesh, representatives, tolerance, options.clearance, F);
  double trust = options.trust;
  for (int it = 0; it < options.iterations && trust >= options.minTrust; ++it) {
    if (!progress.report(static_cast<double>(it) / options.iterations)) return Status::Cancelled;
    ++stats.iterations;
    const Stars stars = starsOf(V, F);
    std::vector<Vec3> D = descentSteps(stars, trust, options.smoothing);
    std::vector<double> radius(V.size());
    for (size_t v = 0; v < V.size(); ++v) radius[v] = trust * stars.meanEdge[v];
    const std::vector<Constraint> constraints = linearisedConstraints(mesh, V, F, stars, trust, options.clearance);
    std::vector<Vec3> X = validStep(check, V, D, constraints, radius, options);
    const double after = volumeOf(X, F);
    if (after < volume) {
      if (after > volume * (1.0 - options.minDecrease)) trust *= 0.5;
      V = std::move(X);
      volume = after;
      ++stats.kept;
    } else {
      trust *= 0.5;
    }
  }
  stats.volumeAfter = volume;
  return Status::Ok;
}

}  // namespace cagedeform
