#include "cage/pull_toward_mesh.h"

#include <cmath>

#include "cage/point_triangle_distance.h"

namespace cagedeform {

void pullTowardMesh(const TriangleBvh& mesh, double clearance, std::vector<Vec3>& V) {
  for (Vec3& p : V) {
    Triangle3 nearest;
    const double d = std::sqrt(mesh.squaredDistance(p, nearest));
    if (d > clearance) p += (closestPointOnTriangle(p, nearest) - p) * ((d - clearance) / d);
  }
}

}  // namespace cagedeform
