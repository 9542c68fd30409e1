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
  Simplifier(CageEditor& editor, int vertexCount) : editor_(editor) {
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
    std::vector<int32_t> ring;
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
      Vec3 positions[4];
      double costs[4];
      const int count = candidates(e.a, e.b, positions, costs);
      bool done = false;
      for (int k = 0; k < count && !done; ++k)
        if (editor_.collapseIsValid(e.a, e.b, positions[k])) {
          editor_.applyCollapse(e.a, e.b, positions[k]);
          quadric_[e.a] += quadric_[e.b];
          ++stamp_[e.a];
          editor_.ring(e.a, ring);
          for (int32_t v : ring) push(e.a, v);
          done = true;
        }
      ++(done ? stats.collapses : stats.rejected);
    }
    return Status::Ok;
  }

 private:
  static double cost(const Quadric& q, const Vec3& x) {
    const Eigen::Vector4d h(x.x(), x.y(), x.z(), 1.0);
    return std::max(0.0, h.dot(q * h));
  }

  // Candidate positions for collapsing (a, b), cheapest first.
  int candidates(int32_t a, int32_t b, Vec3 out[4], double costs[4]) const {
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
    candidates(a, b, x, c);
    heap_.push({c[0], a, b, stamp_[a], stamp_[b]});
  }

  CageEditor& editor_;
  std::vector<uint32_t> stamp_;
  std::vector<Quadric> quadric_;
  std::priority_queue<Entry, std::vector<Entry>, LaterEntry> heap_;
};

}  // namespace

Status simplifyCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    int targetFaces, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                    SimplifyStats& stats, const Progress& progress) {
  stats = SimplifyStats();
  if (static_cast<int>(F.size()) <= targetFaces) return Status::Ok;
  CageEditor editor(mesh, representatives, tolerance, V, F);
  Simplifier simplifier(editor, static_cast<int>(V.size()));
  const Status status = simplifier.run(targetFaces, static_cast<int>(F.size()), stats, progress);
  editor.compact();
  return status;
}

}  // namespace cagedeform
