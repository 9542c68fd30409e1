#include "cage/mesh_intersection.h"

#include <algorithm>

#include "cage/triangle_box_overlap.h"
#include "cage/triangle_intersection.h"

namespace cagedeform {
namespace {

// The tests of one query: a node is entered when its box passes `node`, a triangle in a
// leaf so entered is a contact when it passes `triangle`.
class ContactTest {
 public:
  ContactTest(const Triangle3& t, double tolerance)
      : box_(triangleBounds(t).inflated(tolerance)),
        slack_(Vec3::Constant(tolerance)),
        tester_(t.p[0], t.p[1], t.p[2]),
        pair_(t, tolerance) {}
  bool node(const Aabb& b) const { return b.overlaps(box_) && tester_.overlaps(b.center(), b.halfSize() + slack_); }
  bool triangle(const Triangle3& m) const { return triangleBounds(m).overlaps(box_) && pair_.intersects(m); }

 private:
  Aabb box_;
  Vec3 slack_;
  TriangleBoxTester tester_;
  TriangleTester pair_;
};

template <class OnHit>
void forEachHit(const TriangleBvh& mesh, const Triangle3& t, double tolerance, OnHit&& onHit) {
  const ContactTest test(t, tolerance);
  mesh.traverse([&](const Aabb& node) { return test.node(node); },
                [&](int32_t, const Triangle3& m) { return test.triangle(m) ? onHit() : true; });
}

}  // namespace

bool triangleHitsMesh(const TriangleBvh& mesh, const Triangle3& t, double tolerance) {
  bool hit = false;
  forEachHit(mesh, t, tolerance, [&] {
    hit = true;
    return false;
  });
  return hit;
}

bool MeshContactQuery::hits(const Triangle3& t, double tolerance) {
  if (mesh_.empty()) return false;
  const ContactTest test(t, tolerance);
  const auto& nodes = mesh_.nodes();
  const auto& triangles = mesh_.triangles();
  if (pathLength_ > 0) {
    bool reached = true;
    for (int d = 0; d < pathLength_ && reached; ++d) reached = test.node(nodes[path_[d]].box);
    if (reached && test.triangle(triangles[slot_])) return true;
  }
  // The traversal of TriangleBvh::traverse, keeping the path to the current node (in `walk`:
  // path_ must stay the remembered contact's path when this query finds none).
  struct Entry {
    int32_t node, depth;
  };
  Entry stack[128];
  int32_t walk[128];
  int top = 0;
  stack[top++] = {0, 0};
  while (top > 0) {
    const Entry e = stack[--top];
    const TriangleBvh::Node& node = nodes[e.node];
    walk[e.depth] = e.node;
    if (!test.node(node.box)) continue;
    if (node.count > 0) {
      for (int32_t k = node.first; k < node.first + node.count; ++k)
        if (test.triangle(triangles[k])) {
          pathLength_ = e.depth + 1;
          std::copy(walk, walk + pathLength_, path_);
          slot_ = k;
          return true;
        }
    } else {
      stack[top++] = {node.first + 1, e.depth + 1};
      stack[top++] = {node.first, e.depth + 1};
    }
  }
  return false;
}

int countMeshHits(const TriangleBvh& mesh, const Triangle3& t, double tolerance) {
  int hits = 0;
  forEachHit(mesh, t, tolerance, [&] {
    ++hits;
    return true;
  });
  return hits;
}

}  // namespace cagedeform
