#include "cage/mesh_intersection.h"

#include "cage/triangle_box_overlap.h"
#include "cage/triangle_intersection.h"

namespace cagedeform {
namespace {

template <class OnHit>
void forEachHit(const TriangleBvh& mesh, const Triangle3& t, double tolerance, OnHit&& onHit) {
  const Aabb box = triangleBounds(t).inflated(tolerance);
  const Vec3 slack = Vec3::Constant(tolerance);
  const TriangleBoxTester tester(t.p[0], t.p[1], t.p[2]);
  const TriangleTester pair(t, tolerance);
  mesh.traverse(
      [&](const Aabb& node) { return node.overlaps(box) && tester.overlaps(node.center(), node.halfSize() + slack); },
      [&](int32_t, const Triangle3& m) {
        if (!triangleBounds(m).overlaps(box)) return true;
        if (pair.intersects(m)) return onHit();
        return true;
      });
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

int countMeshHits(const TriangleBvh& mesh, const Triangle3& t, double tolerance) {
  int hits = 0;
  forEachHit(mesh, t, tolerance, [&] {
    ++hits;
    return true;
  });
  return hits;
}

}  // namespace cagedeform
