#include "cage/simplify_cage.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <queue>

#include "cage/enclose_cage.h"
#include "cage/mesh_intersection.h"
#include "cage/triangle_intersection.h"
#include "cage/winding_number.h"

namespace cagedeform {
namespace {

using Quadric = Eigen::Matrix4d;

constexpr double kMinQuality = 0.03;  // 4 sqrt(3) area / sum of squared edges; 1 = equilateral

double quality(const Triangle3& t) {
  const double area2 = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]).norm();  // twice the area
  const double edges = (t.p[1] - t.p[0]).squaredNorm() + (t.p[2] - t.p[1]).squaredNorm() +
                       (t.p[0] - t.p[2]).squaredNorm();
  return edges > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / edges : 0.0;
}

struct Entry {
  double cost;
  int32_t a, b;
  uint32_t stampA, stampB;
};
struct LaterEntry {  // min-heap on (cost, a, b)
  bool operator()(const Entry& x, const Entry& y) const {
    if (x.cost != y.cost) return x.cost > y.cost;
    if (x.a != y.a) return x.a > y.a;
    return x.b > y.b;
  }
};

class Simplifier {
 public:
  Simplifier(const TriangleBvh& mesh, const std::vector<Vec3>& reps, double tol, std::vector<Vec3>& V,
             std::vector<std::array<int32_t, 3>>& F)
      : mesh_(mesh), reps_(reps), tol_(tol), V_(V), F_(F) {}

  Status run(int target, SimplifyStats& stats, const Progress& progress) {
    const int n = static_cast<int>(V_.size());
    const int m = static_cast<int>(F_.size());
    vertexAlive_.assign(n, 1);
    vertexStamp_.assign(n, 0);
    triangleAlive_.assign(m, 1);
    triangleStamp_.assign(m, 1);
    builtStamp_.assign(m, 0);
    inRecent_.assign(m, 0);
    inPatch_.assign(m, 0);
    star_.assign(n, {});
    for (int32_t f = 0; f < m; ++f)
      for (int32_t v : F_[f]) star_[v].push_back(f);
    quadric_.assign(n, Quadric::Zero());
    for (int32_t f = 0; f < m; ++f) {
      const Vec3& p = V_[F_[f][0]];
      const Vec3 cross = (V_[F_[f][1]] - p).cross(V_[F_[f][2]] - p);
      const double len = cross.norm();
      if (!(len > 0.0)) continue;
      Eigen::Vector4d plane;
      plane << cross / len, -cross.dot(p) / len;
      const Quadric q = (0.5 * len) * plane * plane.transpose();  // area weighted
      for (int32_t v : F_[f]) quadric_[v] += q;
    }
    aliveVertices_ = n;
    aliveTriangles_ = m;
    rebuildCageBvh();
    for (int32_t f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) {
        const int32_t a = F_[f][k], b = F_[f][(k + 1) % 3];
        if (a < b) push(a, b);  // each interior edge once (closed manifold)
      }
    const int startTriangles = m;
    int sinceReport = 0;
    while (aliveTriangles_ > target && !heap_.empty()) {
      const Entry e = heap_.top();
      heap_.pop();
      if (!vertexAlive_[e.a] || !vertexAlive_[e.b] || vertexStamp_[e.a] != e.stampA || vertexStamp_[e.b] != e.stampB)
        continue;
      if (++sinceReport >= 64) {
        sinceReport = 0;
        const double done = static_cast<double>(startTriangles - aliveTriangles_) / std::max(1, startTriangles - target);
        if (!progress.report(std::min(0.99, done))) return Status::Cancelled;
      }
      if (tryCollapse(e.a, e.b)) {
        ++stats.collapses;
      } else {
        ++stats.rejected;
      }
    }
    compact();
    return Status::Ok;
  }

 private:
  double cost(const Quadric& q, const Vec3& x) const {
    const Eigen::Vector4d h(x.x(), x.y(), x.z(), 1.0);
    return std::max(0.0, h.dot(q * h));
  }

  // Candidate positions for collapsing (a, b), cheapest first.
  int candidates(int32_t a, int32_t b, Vec3 out[4], double costs[4]) const {
    const Quadric q = quadric_[a] + quadric_[b];
    int count = 0;
    const Eigen::Matrix3d A = q.topLeftCorner<3, 3>();
    const Vec3 rhs = -q.topRightCorner<3, 1>();
    const double edge = (V_[a] - V_[b]).norm();
    // The quadric optimum when it is well defined and stays near the edge.
    const double scale = A.norm();
    if (scale > 0.0 && std::abs(A.determinant()) > 1e-9 * scale * scale * scale) {
      const Vec3 x = A.ldlt().solve(rhs);
      if (x.allFinite() && (x - 0.5 * (V_[a] + V_[b])).norm() <= edge) out[count++] = x;
    }
    out[count++] = 0.5 * (V_[a] + V_[b]);
    out[count++] = V_[a];
    out[count++] = V_[b];
    for (int k = 0; k < count; ++k) costs[k] = cost(q, out[k]);
    // Insertion sort by cost (stable: ties keep the order above).
    for (int i = 1; i < count; ++i)
      for (int j = i; j > 0 && costs[j] < costs[j - 1]; --j) {
        std::swap(costs[j], costs[j - 1]);
        std::swap(out[j], out[j - 1]);
      }
    return count;
  }

  void push(int32_t a, int32_t b) {
    if (a > b) std::swap(a, b);
    Vec3 x[4];
    double c[4];
    candidates(a, b, x, c);
    heap_.push({c[0], a, b, vertexStamp_[a], vertexStamp_[b]});
  }

  Triangle3 corners(int32_t f) const { return {{V_[F_[f][0]], V_[F_[f][1]], V_[F_[f][2]]}}; }

  void rebuildCageBvh() {
    std::vector<Triangle3> tris;
    std::vector<int32_t> ids;
    for (int32_t f = 0; f < static_cast<int32_t>(F_.size()); ++f) {
      if (!triangleAlive_[f]) continue;
      tris.push_back(corners(f));
      ids.push_back(f);
      builtStamp_[f] = triangleStamp_[f];
      inRecent_[f] = 0;
    }
    recent_.clear();
    cageBvh_.build(std::move(tris), std::move(ids));
  }

  bool linkConditionHolds(int32_t a, int32_t b, int32_t& shared0, int32_t& shared1) {
    std::vector<int32_t>& na = scratchA_;
    std::vector<int32_t>& nb = scratchB_;
    na.clear();
    nb.clear();
    shared0 = shared1 = -1;
    int sharedCount = 0;
    for (int32_t f : star_[a]) {
      bool hasB = false;
      for (int32_t v : F_[f]) {
        if (v != a) na.push_back(v);
        hasB |= v == b;
      }
      if (hasB) (sharedCount++ == 0 ? shared0 : shared1) = f;
    }
    for (int32_t f : star_[b])
      for (int32_t v : F_[f])
        if (v != b) nb.push_back(v);
    if (sharedCount != 2) return false;
    std::sort(na.begin(), na.end());
    na.erase(std::unique(na.begin(), na.end()), na.end());
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    int common = 0;
    for (size_t i = 0, j = 0; i < na.size() && j < nb.size();) {
      if (na[i] < nb[j]) {
        ++i;
      } else if (nb[j] < na[i]) {
        ++j;
      } else {
        ++common;
        ++i;
        ++j;
      }
    }
    return common == 2;  // only the two vertices opposite the edge
  }

  bool tryCollapse(int32_t a, int32_t b) {
    if (aliveVertices_ <= 4) return false;
    int32_t shared0, shared1;
    if (!linkConditionHolds(a, b, shared0, shared1)) return false;
    // The patch: every triangle around a or b; the two on the edge disappear.
    patch_.clear();
    for (int32_t f : star_[a]) patch_.push_back(f);
    for (int32_t f : star_[b])
      if (f != shared0 && f != shared1) patch_.push_back(f);
    std::sort(patch_.begin(), patch_.end());
    Vec3 positions[4];
    double costs[4];
    const int count = candidates(a, b, positions, costs);
    for (int k = 0; k < count; ++k)
      if (collapseIsValid(a, b, shared0, shared1, positions[k])) {
        apply(a, b, shared0, shared1, positions[k]);
        return true;
      }
    return false;
  }

  // Indices and corners of patch triangle f after collapsing b into a at x.
  void moved(int32_t f, int32_t a, int32_t b, const Vec3& x, std::array<int32_t, 3>& idx, Triangle3& tri) const {
    for (int k = 0; k < 3; ++k) {
      idx[k] = F_[f][k] == b ? a : F_[f][k];
      tri.p[k] = idx[k] == a ? x : V_[idx[k]];
    }
  }

  bool collapseIsValid(int32_t a, int32_t b, int32_t shared0, int32_t shared1, const Vec3& x) {
    newIdx_.clear();
    newTri_.clear();
    Aabb region;
    for (int32_t f : patch_) {
      const Triangle3 before = corners(f);
      for (const Vec3& p : before.p) region.extend(p);
      if (f == shared0 || f == shared1) continue;
      std::array<int32_t, 3> idx;
      Triangle3 after;
      moved(f, a, b, x, idx, after);
      const Vec3 nOld = (before.p[1] - before.p[0]).cross(before.p[2] - before.p[0]);
      const Vec3 nNew = (after.p[1] - after.p[0]).cross(after.p[2] - after.p[0]);
      if (!(nNew.dot(nOld) > 0.0) || degenerateTriangle(after) || quality(after) < kMinQuality) return false;
      newIdx_.push_back(idx);
      newTri_.push_back(after);
    }
    for (const Triangle3& t : newTri_)
      if (triangleHitsMesh(mesh_, t, tol_)) return false;
    // New triangles against each other (they all share a).
    for (size_t i = 0; i < newTri_.size(); ++i)
      for (size_t j = i + 1; j < newTri_.size(); ++j)
        if (meshTrianglesIntersect(newIdx_[i].data(), newTri_[i], newIdx_[j].data(), newTri_[j], tol_)) return false;
    // New triangles against the rest of the cage.
    for (int32_t f : patch_) inPatch_[f] = 1;
    bool clear = true;
    for (size_t i = 0; i < newTri_.size() && clear; ++i) {
      const Triangle3& t = newTri_[i];
      const Aabb box = triangleBounds(t).inflated(tol_);
      const auto test = [&](int32_t g, const Triangle3& tg) {
        if (!triangleBounds(tg).overlaps(box)) return true;
        if (meshTrianglesIntersect(newIdx_[i].data(), t, F_[g].data(), tg, tol_)) clear = false;
        return clear;
      };
      cageBvh_.traverse([&](const Aabb& node) { return node.overlaps(box); },
                        [&](int32_t g, const Triangle3& tg) {
                          if (!triangleAlive_[g] || inPatch_[g] || builtStamp_[g] != triangleStamp_[g]) return true;
                          return test(g, tg);
                        });
      for (size_t r = 0; r < recent_.size() && clear; ++r) {
        const int32_t g = recent_[r];
        if (triangleAlive_[g] && !inPatch_[g]) test(g, corners(g));
      }
    }
    for (int32_t f : patch_) inPatch_[f] = 0;
    if (!clear) return false;
    // Mesh pieces must not change sides: the closed surface (new patch - old patch) has
    // winding number 0 at each representative.
    for (const Triangle3& t : newTri_)
      for (const Vec3& p : t.p) region.extend(p);
    region = region.inflated(tol_);
    for (const Vec3& q : reps_) {
      if (!region.contains(q)) continue;
      double delta = 0.0;
      for (const Triangle3& t : newTri_) delta += solidAngle(t, q);
      for (int32_t f : patch_) delta -= solidAngle(corners(f), q);
      if (std::abs(delta) > 2.0 * M_PI) return false;
    }
    return true;
  }

  void touch(int32_t f) {
    ++triangleStamp_[f];
    if (!inRecent_[f]) {
      inRecent_[f] = 1;
      recent_.push_back(f);
    }
  }

  void apply(int32_t a, int32_t b, int32_t shared0, int32_t shared1, const Vec3& x) {
    for (int32_t f : {shared0, shared1}) {
      triangleAlive_[f] = 0;
      --aliveTriangles_;
      for (int32_t v : F_[f]) {
        auto& s = star_[v];
        s.erase(std::find(s.begin(), s.end(), f));
      }
    }
    for (int32_t f : star_[b]) {
      for (int32_t& v : F_[f])
        if (v == b) v = a;
      star_[a].push_back(f);
    }
    star_[b].clear();
    std::sort(star_[a].begin(), star_[a].end());
    V_[a] = x;
    quadric_[a] += quadric_[b];
    vertexAlive_[b] = 0;
    --aliveVertices_;
    ++vertexStamp_[a];
    for (int32_t f : star_[a]) touch(f);
    if (static_cast<int>(recent_.size()) > std::max(32, aliveTriangles_ / 8)) rebuildCageBvh();
    // Re-queue every edge at a.
    std::vector<int32_t> ring;
    for (int32_t f : star_[a])
      for (int32_t v : F_[f])
        if (v != a) ring.push_back(v);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    for (int32_t v : ring) push(a, v);
  }

  void compact() {
    std::vector<int32_t> remap(V_.size(), -1);
    std::vector<Vec3> V;
    for (size_t v = 0; v < V_.size(); ++v)
      if (vertexAlive_[v]) {
        remap[v] = static_cast<int32_t>(V.size());
        V.push_back(V_[v]);
      }
    std::vector<std::array<int32_t, 3>> F;
    for (size_t f = 0; f < F_.size(); ++f)
      if (triangleAlive_[f]) F.push_back({remap[F_[f][0]], remap[F_[f][1]], remap[F_[f][2]]});
    V_ = std::move(V);
    F_ = std::move(F);
  }

  const TriangleBvh& mesh_;
  const std::vector<Vec3>& reps_;
  const double tol_;
  std::vector<Vec3>& V_;
  std::vector<std::array<int32_t, 3>>& F_;

  std::vector<char> vertexAlive_, triangleAlive_, inRecent_, inPatch_;
  std::vector<uint32_t> vertexStamp_, triangleStamp_, builtStamp_;
  std::vector<std::vector<int32_t>> star_;
  std::vector<Quadric> quadric_;
  std::priority_queue<Entry, std::vector<Entry>, LaterEntry> heap_;
  TriangleBvh cageBvh_;
  std::vector<int32_t> recent_, patch_, scratchA_, scratchB_;
  std::vector<std::array<int32_t, 3>> newIdx_;
  std::vector<Triangle3> newTri_;
  int aliveVertices_ = 0, aliveTriangles_ = 0;
};

}  // namespace

Status simplifyCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    int targetFaces, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                    SimplifyStats& stats, const Progress& progress) {
  stats = SimplifyStats();
  if (static_cast<int>(F.size()) <= targetFaces) return Status::Ok;
  Simplifier simplifier(mesh, representatives, tolerance, V, F);
  return simplifier.run(targetFaces, stats, progress);
}

}  // namespace cagedeform
