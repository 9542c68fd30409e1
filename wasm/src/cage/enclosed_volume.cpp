#include "cage/enclosed_volume.h"

namespace cagedeform {

double enclosedVolume(const std::vector<Triangle3>& triangles) {
  double sum = 0.0;
  for (const Triangle3& t : triangles) sum += t.p[0].dot(t.p[1].cross(t.p[2]));
  return sum / 6.0;
}

}  // namespace cagedeform
