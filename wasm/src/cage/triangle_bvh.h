// Bounding volume hierarchy over triangles: split at the middle of the longest centroid axis, leaves
// of up to 4 triangles, sibling nodes stored next to each other. The build is deterministic (ties are
// broken by triangle id), so queries visit the same triangles in the same order every run.
#pragma once
#include <cstdint>
#include <vector>

#include "cage/aabb.h"

namespace cagedeform {

class TriangleBvh {
 public:
  struct Node {
    Aabb box;
    int32_t first = 0;  // leaf: first triangle slot; inner: index of the left child
    int32_t count = 0;  // leaf: number of triangles; inner: 0 (right child = first + 1)
  };

  // @param[in] triangles  corner positions
  // @param[in] ids        id reported for each triangle (empty = 0..n-1)
  void build(std::vector<Triangle3> triangles, std::vector<int32_t> ids = {});
  // The same tree as build() of the triangles (V[T[3f]], V[T[3f + 1]], V[T[3f + 2]]) with ids
  // f, without holding them in input order first: for a large mesh, half the memory, and they
  // are gathered in the tree's order instead of permuted into it.
  void build(const std::vector<Vec3>& V, const std::vector<int32_t>& T);

  // Replaces every triangle's corners by `corners(id)` (same ids, new positions) and updates
  // the boxes, keeping the tree: cheap when only some triangles moved a little.
  template <class Corners>
  void refit(Corners&& corners) {
    for (size_t k = 0; k < triangles_.size(); ++k) triangles_[k] = corners(ids_[k]);
    computeBoxes();
  }

  // Point updates, for a tree whose triangles move one at a time: after enableUpdates(),
  // update(slot, t) gives slot's triangle the corners t and recomputes the boxes on its way to
  // the root (the others stay exact), O(depth). A new build() turns them off.
  void enableUpdates();
  void update(int32_t slot, const Triangle3& t);

  int size() const { return static_cast<int>(triangles_.size()); }
  bool empty() const { return triangles_.empty(); }
  const Aabb& bounds() const { return nodes_.front().box; }
  const std::vector<Node>& nodes() const { return nodes_; }
  // The triangles in the tree's slot order (a permutation of those given to build()).
  const std::vector<Triangle3>& triangles() const { return triangles_; }
  // The id of each slot's triangle (ids()[k] belongs to triangles()[k]).
  const std::vector<int32_t>& ids() const { return ids_; }

  // Visits every triangle in a leaf whose node boxes all pass `boxTest(const Aabb&)`;
  // `visit(int32_t id, const Triangle3&)` returns false to stop early.
  // @return false when a visit stopped the traversal
  template <class BoxTest, class Visit>
  bool traverse(BoxTest&& boxTest, Visit&& visit) const {
    if (triangles_.empty()) return true;
    int32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!boxTest(node.box)) continue;
      if (node.count > 0) {
        for (int32_t k = node.first; k < node.first + node.count; ++k)
          if (!visit(ids_[k], triangles_[k])) return false;
      } else {
        stack[top++] = node.first + 1;
        stack[top++] = node.first;
      }
    }
    return true;
  }

  // Squared distance from q to the nearest triangle (infinity when empty).
  double squaredDistance(const Vec3& q) const;
  // The same, also giving that triangle's corners (unchanged when empty).
  double squaredDistance(const Vec3& q, Triangle3& closest) const;
  // The same, giving the nearest triangle's slot in triangles() (-1 when empty).
  double nearestSlot(const Vec3& q, int32_t& slot) const { return nearest(q, slot); }
  // nearestSlot's traversal, stopped at the first triangle within squared distance `enough`:
  // returns its squared distance and slot with `settled` = true (an upper bound of the
  // nearest's), else the nearest's exactly (then above `enough`) with `settled` = false.
  double nearestWithin(const Vec3& q, double enough, int32_t& slot, bool& settled) const {
    return nearest(q, slot, enough, &settled);
  }

 private:
  double nearest(const Vec3& q, int32_t& slot, double enough = -1.0, bool* settled = nullptr) const;
  void computeBoxes();

  std::vector<Node> nodes_;
  std::vector<Triangle3> triangles_;
  std::vector<int32_t> ids_;
  std::vector<int32_t> parent_, leafOf_;  // per node (-1 at the root), per slot; for update()
};

}  // namespace cagedeform
