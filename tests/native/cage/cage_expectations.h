// The promise every generated cage keeps, checked the same way by every cage test.
#pragma once
#include <gtest/gtest.h>

#include "cage/cage_quality.h"
#include "common/triangle_mesh.h"

namespace cagedeform::testing {

/** Evaluates `cage` against `mesh`: closed, manifold, outward, every mesh vertex inside, and no
 *  cage/mesh or cage/cage intersections. The measured quality goes to `quality` when given. */
inline void expectEnclosingCage(const TriangleMesh& mesh, const TriangleMesh& cage, CageQuality* quality = nullptr) {
  CageQuality q;
  ASSERT_EQ(evaluateCage(mesh, cage, q), Status::Ok);
  EXPECT_TRUE(q.closed);
  EXPECT_TRUE(q.manifold);
  EXPECT_TRUE(q.outward);
  EXPECT_EQ(q.insideFraction, 1.0);
  EXPECT_EQ(q.intersections, 0);
  EXPECT_EQ(q.selfIntersections, 0);
  if (quality) *quality = q;
}

}  // namespace cagedeform::testing
