#include "cage/triangle_bvh.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "cage/point_triangle_distance.h"

namespace cagedeform {
namespace {

constexpr int kLeafSize = 4;

constexpr int kMaxMiddleSplitDepth = 48;  // deeper nodes split at the median: depth stays < 48 + 32

struct BuildTask {
  int32_t node, begin, end, depth;
};

}  // namespace

void TriangleBvh::build(std::vector<Triangle3> triangles, std::vector<int32_t> ids) {
  const int32_t n = static_cast<int32_t>(triangles.size());
  if (ids.empty()) {
    ids.resize(n);
    std::iota(ids.begin(), ids.end(), 0);
  }
  std::vector<Vec3> centroid(n);
  std::vector<Aabb> bounds(n);
  for (int32_t i = 0; i < n; ++i) {
    bounds[i] = triangleBounds(triangles[i]);
    centroid[i] = (triangles[i].p[0] + triangles[i].p[1] + triangles[i].p[2]) / 3.0;
  }
  std::vector<int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);

  nodes_.clear();
  nodes_.reserve(n > 0 ? 2 * (n / kLeafSize + 1) : 1);
  nodes_.push_back(Node());
  std::vector<BuildTask> stack;
  std::vector<std::pair<double, int32_t>> keys;
  stack.push_back({0, 0, n, 0});
  while (!stack.empty()) {
    const BuildTask task = stack.back();
    stack.pop_back();
    Aabb box, centers;
    for (int32_t k = task.begin; k < task.end; ++k) {
      box.extend(bounds[order[k]]);
      centers.extend(centroid[order[k]]);
    }
    nodes_[task.node].box = box;
    if (task.end - task.begin <= kLeafSize) {
      nodes_[task.node].first = task.begin;
      nodes_[task.node].count = task.end - task.begin;
      continue;
    }
    const Vec3 extent = centers.hi - centers.lo;
    int axis = 0;
    if (extent.y() > extent[axis]) axis = 1;
    if (extent.z() > extent[axis]) axis = 2;
    // Split at the middle of the centroid bounds (cheap, keeps boxes compact); when that
    // leaves a side empty, split at the median instead (ties by id).
    keys.clear();
    for (int32_t k = task.begin; k < task.end; ++k) keys.emplace_back(centroid[order[k]][axis], order[k]);
    const double middle = 0.5 * (centers.lo[axis] + centers.hi[axis]);
    auto split = std::partition(keys.begin(), keys.end(), [&](const std::pair<double, int32_t>& key) { return key.first < middle; });
    if (task.depth >= kMaxMiddleSplitDepth || split == keys.begin() || split == keys.end()) {
      split = keys.begin() + keys.size() / 2;
      std::nth_element(keys.begin(), split, keys.end());
    }
    const int32_t mid = task.begin + static_cast<int32_t>(split - keys.begin());
    for (int32_t k = task.begin; k < task.end; ++k) order[k] = keys[k - task.begin].second;
    const int32_t left = static_cast<int32_t>(nodes_.size());
    nodes_.push_back(Node());
    nodes_.push_back(Node());
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    stack.push_back({left + 1, mid, task.end, task.depth + 1});
    stack.push_back({left, task.begin, mid, task.depth + 1});
  }
  ids_.resize(n);
  std::vector<Triangle3> sorted(n);
  for (int32_t k = 0; k < n; ++k) {
    sorted[k] = triangles[order[k]];
    ids_[k] = ids[order[k]];
  }
  triangles_ = std::move(sorted);
  if (n == 0) nodes_.front().box = Aabb();
}

double TriangleBvh::squaredDistance(const Vec3& q) const {
  double best = std::numeric_limits<double>::infinity();
  if (nodes_.empty() || triangles_.empty()) return best;
  // Nearest-child-first traversal with pruning by box distance.
  int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.box.squaredDistance(q) >= best) continue;
    if (node.count > 0) {
      for (int32_t k = node.first; k < node.first + node.count; ++k)
        best = std::min(best, pointTriangleSquaredDistance(q, triangles_[k]));
      continue;
    }
    const int32_t l = node.first, r = node.first + 1;
    const double dl = nodes_[l].box.squaredDistance(q), dr = nodes_[r].box.squaredDistance(q);
    if (dl < dr) {
      stack[top++] = r;
      stack[top++] = l;
    } else {
      stack[top++] = l;
      stack[top++] = r;
    }
  }
  return best;
}

}  // namespace cagedeform
