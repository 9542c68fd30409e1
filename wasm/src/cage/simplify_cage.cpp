#include "cage/simplify_cage.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <queue>

#include "cage/cage_editor.h"

namespace cagedeform {
namespace {

using Quadric = Eigen::Matrix4d;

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
  Simplifier(CageEditor& editor, int vertexCount, MirrorPairs* mirror) : editor_(editor), mirror_(mirror) {
    stamp_.assign(vertexCount, 0);
    quadric_.assign(vertexCount, Quadric::Zero());
  }

  Status run(int target, int triangleCount, SimplifyStats& stats, const Progress& progress) {
    for (int32_t f = 0; f < triangleCount; ++f) {
      const Triangle3 t = editor_.corners(f);
      const Vec3 cross = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
      const double len = cross.norm();
      if (!(len > 0.0)) continue;
      Eigen::Vector4d plane;
      plane << cross / len, -cross.dot(t.p[0]) / len;
      const Quadric q = (0.5 * len) * plane * plane.transpose();  // area weighted
      for (int32_t v : editor_.triangle(f)) quadric_[v] += q;
    }
    for (int32_t f = 0; f < triangleCount; ++f)
      for (int k = 0; k < 3; ++k) {
        const int32_t a = editor_.triangle(f)[k], b = editor_.triangle(f)[(k + 1) % 3];
        if (a < b) push(a, b);  // each edge once (closed manifold)
      }
    int sinceReport = 0;
    while (editor_.aliveTriangles() > target && !heap_.empty()) {
      const Entry e = heap_.top();
      heap_.pop();
      if (!editor_.vertexAlive(e.a) || !editor_.vertexAlive(e.b) || stamp_[e.a] != e.stampA || stamp_[e.b] != e.stampB)
        continue;
      if (++sinceReport >= 64) {
        sinceReport = 0;
        const double done = static_cast<double>(triangleCount - editor_.aliveTriangles()) /
                            std::max(1, triangleCount - target);
        if (!progress.report(std::min(0.99, done))) return Status::Cancelled;
      }
      const bool done = mirror_ ? collapseMirrored(e.a, e.b) : collapse(e.a, e.b, false);
      ++(done ? stats.collapses : stats.rejected);
    }
    return Status::Ok;
  }

 private:
  // Collapses (a, b) into a at its cheapest accepted candidate (on the mirror plane when asked).
  bool collapse(int32_t a, int32_t b, bool onPlane) {
    Vec3 positions[4];
    double costs[4];
    const int count = candidates(a, b, positions, costs, onPlane);
    for (int k = 0; k < count; ++k)
      if (editor_.collapseIsValid(a, b, positions[k])) {
        apply(a, b, positions[k]);
        return true;
      }
    return false;
  }

  void apply(int32_t a, int32_t b, const Vec3& x) {
    editor_.applyCollapse(a, b, x);
    quadric_[a] += quadric_[b];
    ++stamp_[a];
    editor_.ring(a, ring_);
    for (int32_t v : ring_) push(a, v);
  }

  void unpair(int32_t v) {
    std::vector<int32_t>& partner = mirror_->partner;
    if (partner[v] >= 0) partner[partner[v]] = -1;
    partner[v] = -1;
  }

  // (a, b), then its mirror image: (R a, R b) into R a at the reflected position, or, when the
  // edge touches the plane, both into a on the plane.
  bool collapseMirrored(int32_t a, int32_t b) {
    std::vector<int32_t>& partner = mirror_->partner;
    const int32_t ma = partner[a], mb = partner[b];
    if (ma < 0 || mb < 0) {  // unpaired: on its own, and what it moves is unpaired too
      if (!collapse(a, b, false)) return false;
      unpair(a);
      unpair(b);
      return true;
    }
    const bool touchesPlane = ma == a || mb == b || ma == b;
    if (!collapse(a, b, touchesPlane)) return false;
    const Vec3 x = editor_.position(a);
    if ((ma == a && mb == b) || ma == b) {  // the edge is its own mirror image: a is on the plane
      partner[a] = a;
      return true;
    }
    if (touchesPlane) {  // a is on the plane now; its other mirrored neighbour follows
      const int32_t other = ma == a ? mb : ma;
      partner[a] = a;
      if (editor_.collapseIsValid(a, other, x)) apply(a, other, x);
      else unpair(other);
      return true;
    }
    partner[b] = -1;
    if (editor_.collapseIsValid(ma, mb, mirror_->reflect(x))) {
      apply(ma, mb, mirror_->reflect(x));
      partner[a] = ma;
      partner[ma] = a;
      partner[mb] = -1;
    } else {
      partner[a] = -1;
      partner[ma] = -1;
      partner[mb] = -1;
    }
    return true;
  }

  static double cost(const Quadric& q, const Vec3& x) {
    const Eigen::Vector4d h(x.x(), x.y(), x.z(), 1.0);
    return std::max(0.0, h.dot(q * h));
  }

  // Candidate positions for collapsing (a, b), cheapest first; projected onto the mirror plane
  // when `onPlane`.
  int candidates(int32_t a, int32_t b, Vec3 out[4], double costs[4], bool onPlane) const {
    const Quadric q = quadric_[a] + quadric_[b];
    const Vec3 &pa = editor_.position(a), &pb = editor_.position(b);
    int count = 0;
    const Eigen::Matrix3d A = q.topLeftCorner<3, 3>();
    const double scale = A.norm();
    // The quadric optimum when it is well defined and stays near the edge.
    if (scale > 0.0 && std::abs(A.determinant()) > 1e-9 * scale * scale * scale) {
      const Vec3 x = A.ldlt().solve(-q.topRightCorner<3, 1>());
      if (x.allFinite() && (x - 0.5 * (pa + pb)).norm() <= (pa - pb).norm()) out[count++] = x;
    }
    out[count++] = 0.5 * (pa + pb);
    out[count++] = pa;
    out[count++] = pb;
    if (onPlane)
      for (int k = 0; k < count; ++k) out[k][mirror_->axis] = 0.0;
    for (int k = 0; k < count; ++k) costs[k] = cost(q, out[k]);
    for (int i = 1; i < count; ++i)  // insertion sort: ties keep the order above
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
    candidates(a, b, x, c, touchesPlane(a, b));
    heap_.push({c[0], a, b, stamp_[a], stamp_[b]});
  }

  bool touchesPlane(int32_t a, int32_t b) const {
    if (!mirror_) return false;
    const std::vector<int32_t>& partner = mirror_->partner;
    return partner[a] == a || partner[b] == b || (partner[a] == b && b >= 0);
  }

  CageEditor& editor_;
  MirrorPairs* mirror_;
  std::vector<int32_t> ring_;
  std::vector<uint32_t> stamp_;
  std::vector<Quadric> quadric_;
  std::priority_queue<Entry, std::vector<Entry>, LaterEntry> heap_;
};

}  // namespace

Status simplifyCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    int targetFaces, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                    SimplifyStats& stats, const Progress& progress, MirrorPairs* mirror) {
  stats = SimplifyStats();
  if (static_cast<int>(F.size()) <= targetFaces) return Status::Ok;
  CageEditor editor(mesh, representatives, tolerance, V, F);
  if (mirror && !mirror->active()) mirror = nullptr;
  Simplifier simplifier(editor, static_cast<int>(V.size()), mirror);
  const Status status = simplifier.run(targetFaces, static_cast<int>(F.size()), stats, progress);
  if (mirror) {  // the partners' new ids, as compact() renumbers the survivors in order
    std::vector<int32_t> newId(V.size(), -1);
    int32_t next = 0;
    for (int32_t v = 0; v < static_cast<int32_t>(V.size()); ++v)
      if (editor.vertexAlive(v)) newId[v] = next++;
    std::vector<int32_t> partner(next, -1);
    for (int32_t v = 0; v < static_cast<int32_t>(V.size()); ++v)
      if (newId[v] >= 0 && mirror->partner[v] >= 0) partner[newId[v]] = newId[mirror->partner[v]];
    mirror->partner = std::move(partner);
  }
  editor.compact();
  return status;
}

}  // namespace cagedeform
