// Local edits of a valid cage (vertex moves, edge collapses) that keep it valid: every edit
// replaces a patch of triangles, and is accepted only when the replacement
//  - neither flips, degenerates nor badly squashes a triangle (orientation and quality),
//  - does not touch the mesh (mesh BVH, SAT test with tolerance),
//  - does not intersect the rest of the cage (a cage BVH refitted along the path of each
//    changed triangle, rebuilt when half of its triangles are gone) or itself,
//  - does not move a mesh piece's representative across the cage (the winding number of
//    the closed surface "new patch minus old patch" must stay 0 there).
// Shared by simplify_cage (collapses) and tighten_cage (moves).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cage/mesh_intersection.h"
#include "cage/triangle_bvh.h"

namespace cagedeform {

// 4 sqrt(3) area / sum of squared edges: 1 for an equilateral triangle, 0 for a degenerate one.
double triangleQuality(const Triangle3& t);
// The least quality of a triangle an edit may leave.
constexpr double kMinTriangleQuality = 0.03;

class CageEditor {
 public:
  // @param[in]     mesh             BVH of the mesh triangles
  // @param[in]     representatives  points that must stay inside
  // @param[in]     tolerance        clearance (length) counted as touching
  // @param[in,out] V, F             the cage (closed, manifold, outward, valid); edited in place,
  //                                 dead elements are dropped by compact()
  CageEditor(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
             std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F);

  const std::vector<int32_t>& star(int32_t v) const { return star_[v]; }
  bool vertexAlive(int32_t v) const { return vertexAlive_[v] != 0; }
  int aliveVertices() const { return aliveVertices_; }
  int aliveTriangles() const { return aliveTriangles_; }
  const Vec3& position(int32_t v) const { return V_[v]; }
  const std::array<int32_t, 3>& triangle(int32_t f) const { return F_[f]; }
  Triangle3 corners(int32_t f) const { return {{V_[F_[f][0]], V_[F_[f][1]], V_[F_[f][2]]}}; }

  // Sorted distinct neighbours of v.
  void ring(int32_t v, std::vector<int32_t>& out) const;

  // Moving v to x keeps the cage valid.
  bool moveIsValid(int32_t v, const Vec3& x);
  void applyMove(int32_t v, const Vec3& x);

  // Collapsing edge (a, b) into a at x keeps the cage manifold (link condition, > 4 vertices)
  // and valid.
  bool collapseIsValid(int32_t a, int32_t b, const Vec3& x);
  // Removes b and the two triangles on the edge; a moves to x. Only after collapseIsValid.
  void applyCollapse(int32_t a, int32_t b, const Vec3& x);

  // Flipping edge (a, b), between triangles (a, b, c) and (b, a, d), to (c, d) keeps the cage
  // valid and both new triangles have at least `minQuality` (see triangleQuality).
  // @param[out] volumeChange  enclosed volume after minus before (also when refused; 0 when
  //                           the edge cannot flip at all)
  bool flipIsValid(int32_t a, int32_t b, double minQuality, double& volumeChange);
  // The enclosed volume change of flipping (a, b), without any check; NaN when it cannot flip.
  double flipVolumeChange(int32_t a, int32_t b) const;
  // Only after flipIsValid(a, b).
  void applyFlip(int32_t a, int32_t b);

  // Drops dead vertices and triangles, keeping the order of the survivors. The editor must
  // not be used afterwards.
  void compact();

 private:
  bool linkCondition(int32_t a, int32_t b, int32_t& shared0, int32_t& shared1);
  // The two triangles on edge (a, b) and their third corners c (in the one with a -> b) and d.
  bool flipQuad(int32_t a, int32_t b, int32_t& f0, int32_t& f1, int32_t& c, int32_t& d) const;
  // Patch triangles (patch_) become newTri_/newIdx_ (replacing survivor_[i]); the rest vanish.
  bool replacementIsValid();
  void touch(int32_t f);
  void rebuildCageBvh();

  const TriangleBvh& mesh_;
  MeshContactQuery meshContacts_;
  const std::vector<Vec3>& reps_;
  const double tol_;
  std::vector<Vec3>& V_;
  std::vector<std::array<int32_t, 3>>& F_;

  std::vector<char> vertexAlive_, triangleAlive_, inPatch_;
  std::vector<std::vector<int32_t>> star_;
  // The cage BVH, kept current by point updates (dead triangles stay in it until a rebuild).
  TriangleBvh cageBvh_;
  std::vector<int32_t> slotOf_;  // per triangle: its slot in cageBvh_
  int builtTriangles_ = 0;       // alive triangles at the last build
  struct Nearby {
    int32_t id;
    Aabb box;
  };
  std::vector<Nearby> near_;  // the rest of the cage near the patch being tested
  std::vector<int32_t> patch_, survivor_, scratchA_, scratchB_;
  std::vector<std::array<int32_t, 3>> newIdx_;
  std::vector<Triangle3> newTri_;
  int32_t shared0_ = -1, shared1_ = -1;
  int32_t lastMeshContact_ = -1;  // the patch triangle whose replacement last touched the mesh
  int aliveVertices_ = 0, aliveTriangles_ = 0;
};

}  // namespace cagedeform
