#include "cage/triangle_bvh.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "cage/point_triangle_distance.h"

namespace cagedeform {
namespace {

constexpr int kLeafSize = 4;

constexpr int kMaxMiddleSplitDepth = 48;  // deeper nodes split at the median: depth stays < 48 + 32

// Items are partitioned in place, so every pass reads memory sequentially.
struct Item {
  Vec3 centroid;
  int32_t slot;  // index of the triangle in the input order
};

// The nodes over the centroids in `items` (reordered so that every leaf's items are
// contiguous; leaves refer to those positions).
void splitNodes(std::vector<Item>& items, std::vector<TriangleBvh::Node>& nodes) {
  using Node = TriangleBvh::Node;
  const int32_t n = static_cast<int32_t>(items.size());
  Aabb rootCenters;
  for (const Item& item : items) rootCenters.extend(item.centroid);
  nodes.clear();
  nodes.reserve(n > 0 ? 2 * (n / kLeafSize + 1) : 1);
  nodes.push_back(Node());
  struct Task {
    int32_t node, begin, end, depth;
    Aabb centers;  // bounds of the centroids in [begin, end)
  };
  std::vector<Task> stack;
  stack.push_back({0, 0, n, 0, rootCenters});
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    if (task.end - task.begin <= kLeafSize) {
      nodes[task.node].first = task.begin;
      nodes[task.node].count = task.end - task.begin;
      continue;
    }
    const Vec3 extent = task.centers.hi - task.centers.lo;
    int axis = 0;
    if (extent.y() > extent[axis]) axis = 1;
    if (extent.z() > extent[axis]) axis = 2;
    // Split at the middle of the centroid bounds (cheap, keeps boxes compact); when that
    // leaves a side empty, or the tree gets deep, split at the median (ties by slot).
    const auto first = items.begin() + task.begin, last = items.begin() + task.end;
    const double middle = 0.5 * (task.centers.lo[axis] + task.centers.hi[axis]);
    auto split = std::partition(first, last, [&](const Item& it) { return it.centroid[axis] < middle; });
    if (task.depth >= kMaxMiddleSplitDepth || split == first || split == last) {
      split = first + (last - first) / 2;
      std::nth_element(first, split, last, [&](const Item& x, const Item& y) {
        return x.centroid[axis] != y.centroid[axis] ? x.centroid[axis] < y.centroid[axis] : x.slot < y.slot;
      });
    }
    const int32_t mid = static_cast<int32_t>(split - items.begin());
    Aabb leftCenters, rightCenters;
    for (auto it = first; it != split; ++it) leftCenters.extend(it->centroid);
    for (auto it = split; it != last; ++it) rightCenters.extend(it->centroid);
    const int32_t left = static_cast<int32_t>(nodes.size());
    nodes.push_back(Node());
    nodes.push_back(Node());
    nodes[task.node].first = left;
    nodes[task.node].count = 0;
    stack.push_back({left + 1, mid, task.end, task.depth + 1, rightCenters});
    stack.push_back({left, task.begin, mid, task.depth + 1, leftCenters});
  }
}

}  // namespace

void TriangleBvh::build(std::vector<Triangle3> triangles, std::vector<int32_t> ids) {
  const int32_t n = static_cast<int32_t>(triangles.size());
  if (ids.empty()) {
    ids.resize(n);
    std::iota(ids.begin(), ids.end(), 0);
  }
  std::vector<Item> items(n);
  for (int32_t i = 0; i < n; ++i) items[i] = {(triangles[i].p[0] + triangles[i].p[1] + triangles[i].p[2]) / 3.0, i};
  splitNodes(items, nodes_);
  // Slot k takes triangle items[k].slot: permuted in place, cycle by cycle (marking placed slots
  // with -1), so a large mesh's triangles are not held twice.
  triangles_ = std::move(triangles);
  ids_ = std::move(ids);
  parent_.clear();
  leafOf_.clear();
  for (int32_t k = 0; k < n; ++k) {
    if (items[k].slot < 0) continue;
    const Triangle3 first = triangles_[k];
    const int32_t firstId = ids_[k];
    for (int32_t to = k;;) {
      const int32_t from = items[to].slot;
      items[to].slot = -1;
      if (from == k) {
        triangles_[to] = first;
        ids_[to] = firstId;
        break;
      }
      triangles_[to] = triangles_[from];
      ids_[to] = ids_[from];
      to = from;
    }
  }
  computeBoxes();
}

void TriangleBvh::build(const std::vector<Vec3>& V, const std::vector<int32_t>& T) {
  const int32_t n = static_cast<int32_t>(T.size() / 3);
  const auto corners = [&](int32_t f) { return Triangle3{{V[T[3 * f]], V[T[3 * f + 1]], V[T[3 * f + 2]]}}; };
  std::vector<Item> items(n);
  for (int32_t i = 0; i < n; ++i) {
    const Triangle3 t = corners(i);
    items[i] = {(t.p[0] + t.p[1] + t.p[2]) / 3.0, i};
  }
  splitNodes(items, nodes_);
  // Gathered straight into the tree's order: independent reads of the (smaller) vertex array
  // instead of a permutation chasing cycles through the triangles.
  triangles_.resize(n);
  ids_.resize(n);
  for (int32_t k = 0; k < n; ++k) {
    triangles_[k] = corners(items[k].slot);
    ids_[k] = items[k].slot;
  }
  parent_.clear();
  leafOf_.clear();
  computeBoxes();
}

void TriangleBvh::enableUpdates() {
  parent_.assign(nodes_.size(), -1);
  leafOf_.assign(triangles_.size(), -1);
  for (int32_t i = 0; i < static_cast<int32_t>(nodes_.size()); ++i) {
    const Node& node = nodes_[i];
    if (node.count > 0) {
      for (int32_t k = node.first; k < node.first + node.count; ++k) leafOf_[k] = i;
    } else if (!triangles_.empty()) {
      parent_[node.first] = parent_[node.first + 1] = i;
    }
  }
}

void TriangleBvh::update(int32_t slot, const Triangle3& t) {
  triangles_[slot] = t;
  int32_t i = leafOf_[slot];
  Aabb box;
  for (int32_t k = nodes_[i].first; k < nodes_[i].first + nodes_[i].count; ++k) box.extend(triangleBounds(triangles_[k]));
  nodes_[i].box = box;
  for (i = parent_[i]; i >= 0; i = parent_[i]) {
    Node& node = nodes_[i];
    node.box = nodes_[node.first].box;
    node.box.extend(nodes_[node.first + 1].box);
  }
}

void TriangleBvh::computeBoxes() {
  // Children are stored after their parent: a reverse sweep sees children first.
  for (size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    Aabb box;
    if (node.count > 0) {
      for (int32_t k = node.first; k < node.first + node.count; ++k) box.extend(triangleBounds(triangles_[k]));
    } else if (!triangles_.empty()) {
      box = nodes_[node.first].box;
      box.extend(nodes_[node.first + 1].box);
    }
    node.box = box;
  }
}

double TriangleBvh::squaredDistance(const Vec3& q) const {
  int32_t slot;
  return nearest(q, slot);
}

double TriangleBvh::squaredDistance(const Vec3& q, Triangle3& closest) const {
  int32_t slot = -1;
  const double d = nearest(q, slot);
  if (slot >= 0) closest = triangles_[slot];
  return d;
}

double TriangleBvh::nearest(const Vec3& q, int32_t& slot, double enough, bool* settled) const {
  double best = std::numeric_limits<double>::infinity();
  slot = -1;
  if (settled) *settled = false;
  if (nodes_.empty() || triangles_.empty()) return best;
  // Nearest-child-first traversal with pruning by box distance.
  int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.box.squaredDistance(q) >= best) continue;
    if (node.count > 0) {
      for (int32_t k = node.first; k < node.first + node.count; ++k) {
        const double d = pointTriangleSquaredDistance(q, triangles_[k]);
        if (d < best) {
          best = d;
          slot = k;
        }
      }
      if (best <= enough) {
        *settled = true;
        return best;
      }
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
