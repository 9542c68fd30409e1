#include "cage/cage_editor.h"

#include <algorithm>
#include <cmath>

#include "cage/enclose_cage.h"
#include "cage/mesh_intersection.h"
#include "cage/triangle_intersection.h"
#include "cage/winding_number.h"

namespace cagedeform {
double triangleQuality(const Triangle3& t) {
  const double area2 = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]).norm();  // twice the area
  const double edges = (t.p[1] - t.p[0]).squaredNorm() + (t.p[2] - t.p[1]).squaredNorm() +
                       (t.p[0] - t.p[2]).squaredNorm();
  return edges > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / edges : 0.0;
}

CageEditor::CageEditor(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                       std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F)
    : mesh_(mesh), meshContacts_(mesh), reps_(representatives), tol_(tolerance), V_(V), F_(F) {
  const int n = static_cast<int>(V_.size());
  const int m = static_cast<int>(F_.size());
  vertexAlive_.assign(n, 1);
  triangleAlive_.assign(m, 1);
  slotOf_.assign(m, -1);
  inPatch_.assign(m, 0);
  star_.assign(n, {});
  for (int32_t f = 0; f < m; ++f)
    for (int32_t v : F_[f]) star_[v].push_back(f);
  aliveVertices_ = n;
  aliveTriangles_ = m;
  rebuildCageBvh();
}

void CageEditor::ring(int32_t v, std::vector<int32_t>& out) const {
  out.clear();
  for (int32_t f : star_[v])
    for (int32_t w : F_[f])
      if (w != v) out.push_back(w);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void CageEditor::rebuildCageBvh() {
  std::vector<Triangle3> tris;
  std::vector<int32_t> ids;
  for (int32_t f = 0; f < static_cast<int32_t>(F_.size()); ++f) {
    if (!triangleAlive_[f]) continue;
    tris.push_back(corners(f));
    ids.push_back(f);
  }
  cageBvh_.build(std::move(tris), std::move(ids));
  cageBvh_.enableUpdates();
  builtTriangles_ = aliveTriangles_;
  for (int32_t k = 0; k < cageBvh_.size(); ++k) slotOf_[cageBvh_.ids()[k]] = k;
}

void CageEditor::touch(int32_t f) { cageBvh_.update(slotOf_[f], corners(f)); }

bool CageEditor::replacementIsValid() {
  Aabb region;
  for (size_t i = 0; i < newTri_.size(); ++i) {
    const Triangle3 before = corners(survivor_[i]);
    const Triangle3& after = newTri_[i];
    const Vec3 nOld = (before.p[1] - before.p[0]).cross(before.p[2] - before.p[0]);
    const Vec3 nNew = (after.p[1] - after.p[0]).cross(after.p[2] - after.p[0]);
    if (!(nNew.dot(nOld) > 0.0) || degenerateTriangle(after) || triangleQuality(after) < kMinTriangleQuality) return false;
  }
  // The triangle that last touched the mesh first: a refused move is usually retried with a
  // smaller step, and a query that finds a contact stops early while one that does not visits
  // everything near the triangle. The order of the checks does not change the answer.
  size_t first = 0;
  while (first < survivor_.size() && survivor_[first] != lastMeshContact_) ++first;
  if (first < newTri_.size() && meshContacts_.hits(newTri_[first], tol_)) return false;
  for (size_t i = 0; i < newTri_.size(); ++i)
    if (i != first && meshContacts_.hits(newTri_[i], tol_)) {
      lastMeshContact_ = survivor_[i];
      return false;
    }
  for (size_t i = 0; i < newTri_.size(); ++i)
    for (size_t j = i + 1; j < newTri_.size(); ++j)
      if (meshTrianglesIntersect(newIdx_[i].data(), newTri_[i], newIdx_[j].data(), newTri_[j], tol_)) return false;
  // The rest of the cage near the patch, in one BVH pass for the whole patch. Every pair (new
  // triangle, other triangle) whose bounds overlap is tested, whatever the order, so the answer
  // does not depend on how the candidates are found.
  for (int32_t f : patch_) inPatch_[f] = 1;
  Aabb patchBox;
  for (const Triangle3& t : newTri_) patchBox.extend(triangleBounds(t));
  patchBox = patchBox.inflated(tol_);
  near_.clear();
  cageBvh_.traverse([&](const Aabb& node) { return node.overlaps(patchBox); },
                    [&](int32_t g, const Triangle3& tg) {
                      if (triangleAlive_[g] && !inPatch_[g]) {
                        const Aabb box = triangleBounds(tg);
                        if (box.overlaps(patchBox)) near_.push_back({g, box});
                      }
                      return true;
                    });
  bool clear = true;
  for (size_t i = 0; i < newTri_.size() && clear; ++i) {
    const Triangle3& t = newTri_[i];
    const Aabb box = triangleBounds(t).inflated(tol_);
    for (size_t k = 0; k < near_.size() && clear; ++k)
      if (near_[k].box.overlaps(box) && meshTrianglesIntersect(newIdx_[i].data(), t, F_[near_[k].id].data(), corners(near_[k].id), tol_))
        clear = false;
  }
  for (int32_t f : patch_) inPatch_[f] = 0;
  if (!clear) return false;
  // Outside the box of both patches the closed surface (new - old) has winding number 0.
  for (int32_t f : patch_)
    for (const Vec3& p : corners(f).p) region.extend(p);
  for (const Triangle3& t : newTri_)
    for (const Vec3& p : t.p) region.extend(p);
  region = region.inflated(tol_);
  for (const Vec3& q : reps_) {
    if (!region.contains(q)) continue;
    double delta = 0.0;
    for (const Triangle3& t : newTri_) delta += solidAngle(t, q);
    for (int32_t f : patch_) delta -= solidAngle(corners(f), q);
    if (std::abs(delta) > 2.0 * M_PI) return false;
  }
  return true;
}

bool CageEditor::moveIsValid(int32_t v, const Vec3& x) {
  patch_ = star_[v];
  survivor_ = patch_;
  newIdx_.clear();
  newTri_.clear();
  for (int32_t f : patch_) {
    Triangle3 t = corners(f);
    for (int k = 0; k < 3; ++k)
      if (F_[f][k] == v) t.p[k] = x;
    newIdx_.push_back(F_[f]);
    newTri_.push_back(t);
  }
  return replacementIsValid();
}

void CageEditor::applyMove(int32_t v, const Vec3& x) {
  V_[v] = x;
  for (int32_t f : star_[v]) touch(f);
  // The tree keeps the dead triangles' slots and grows looser as triangles merge: rebuilt
  // when half of those it was built with are gone.
  if (2 * aliveTriangles_ < builtTriangles_) rebuildCageBvh();
}

bool CageEditor::linkCondition(int32_t a, int32_t b, int32_t& shared0, int32_t& shared1) {
  shared0 = shared1 = -1;
  int sharedCount = 0;
  for (int32_t f : star_[a])
    if (F_[f][0] == b || F_[f][1] == b || F_[f][2] == b) (sharedCount++ == 0 ? shared0 : shared1) = f;
  if (sharedCount != 2) return false;
  ring(a, scratchA_);
  ring(b, scratchB_);
  int common = 0;
  for (size_t i = 0, j = 0; i < scratchA_.size() && j < scratchB_.size();) {
    if (scratchA_[i] < scratchB_[j]) {
      ++i;
    } else if (scratchB_[j] < scratchA_[i]) {
      ++j;
    } else {
      ++common;
      ++i;
      ++j;
    }
  }
  return common == 2;  // only the two vertices opposite the edge
}

bool CageEditor::collapseIsValid(int32_t a, int32_t b, const Vec3& x) {
  if (aliveVertices_ <= 4 || !linkCondition(a, b, shared0_, shared1_)) return false;
  patch_.clear();
  for (int32_t f : star_[a]) patch_.push_back(f);
  for (int32_t f : star_[b])
    if (f != shared0_ && f != shared1_) patch_.push_back(f);
  std::sort(patch_.begin(), patch_.end());
  survivor_.clear();
  newIdx_.clear();
  newTri_.clear();
  for (int32_t f : patch_) {
    if (f == shared0_ || f == shared1_) continue;
    std::array<int32_t, 3> idx;
    Triangle3 t;
    for (int k = 0; k < 3; ++k) {
      idx[k] = F_[f][k] == b ? a : F_[f][k];
      t.p[k] = idx[k] == a ? x : V_[idx[k]];
    }
    survivor_.push_back(f);
    newIdx_.push_back(idx);
    newTri_.push_back(t);
  }
  return replacementIsValid();
}

void CageEditor::applyCollapse(int32_t a, int32_t b, const Vec3& x) {
  for (int32_t f : {shared0_, shared1_}) {
    triangleAlive_[f] = 0;
    --aliveTriangles_;
    for (int32_t v : F_[f]) {
      auto& s = star_[v];
      s.erase(std::find(s.begin(), s.end(), f));
    }
  }
  for (int32_t f : star_[b]) {
    for (int32_t& v : F_[f])
      if (v == b) v = a;
    star_[a].push_back(f);
  }
  star_[b].clear();
  std::sort(star_[a].begin(), star_[a].end());
  vertexAlive_[b] = 0;
  --aliveVertices_;
  applyMove(a, x);
}

bool CageEditor::flipQuad(int32_t a, int32_t b, int32_t& f0, int32_t& f1, int32_t& c, int32_t& d) const {
  f0 = f1 = c = d = -1;
  for (int32_t f : star_[a])
    for (int k = 0; k < 3; ++k) {
      if (F_[f][k] == a && F_[f][(k + 1) % 3] == b) {
        f0 = f;
        c = F_[f][(k + 2) % 3];
      } else if (F_[f][k] == b && F_[f][(k + 1) % 3] == a) {
        f1 = f;
        d = F_[f][(k + 2) % 3];
      }
    }
  if (f0 < 0 || f1 < 0 || c == d) return false;
  for (int32_t f : star_[c])  // (c, d) must not be an edge already
    for (int32_t v : F_[f])
      if (v == d) return false;
  return true;
}

namespace {
double signedVolume(const Triangle3& t) { return t.p[0].dot(t.p[1].cross(t.p[2])) / 6.0; }
}  // namespace

double CageEditor::flipVolumeChange(int32_t a, int32_t b) const {
  int32_t f0, f1, c, d;
  if (!flipQuad(a, b, f0, f1, c, d)) return std::nan("");
  // The tetrahedron (a, b, c, d) between the old pair of triangles and the new one; relative to
  // a, of the four triangles' signed volumes (p0 . p1 x p2 / 6) only the new (d, b, c) is not 0.
  return signedVolume(Triangle3{{V_[b] - V_[a], V_[c] - V_[a], V_[d] - V_[a]}});
}

bool CageEditor::flipIsValid(int32_t a, int32_t b, double minQuality, double& volumeChange) {
  volumeChange = 0.0;
  int32_t f0, f1, c, d;
  if (!flipQuad(a, b, f0, f1, c, d)) return false;
  volumeChange = flipVolumeChange(a, b);
  patch_ = {std::min(f0, f1), std::max(f0, f1)};
  survivor_ = {f0, f1};
  newIdx_ = {{c, a, d}, {d, b, c}};
  newTri_ = {Triangle3{{V_[c], V_[a], V_[d]}}, Triangle3{{V_[d], V_[b], V_[c]}}};
  if (triangleQuality(newTri_[0]) < minQuality || triangleQuality(newTri_[1]) < minQuality) return false;
  return replacementIsValid();
}

void CageEditor::applyFlip(int32_t a, int32_t b) {
  int32_t f0, f1, c, d;
  flipQuad(a, b, f0, f1, c, d);
  F_[f0] = {c, a, d};
  F_[f1] = {d, b, c};
  const auto drop = [&](int32_t v, int32_t f) { star_[v].erase(std::find(star_[v].begin(), star_[v].end(), f)); };
  const auto add = [&](int32_t v, int32_t f) { star_[v].insert(std::lower_bound(star_[v].begin(), star_[v].end(), f), f); };
  drop(a, f1);
  drop(b, f0);
  add(c, f1);
  add(d, f0);
  touch(f0);
  touch(f1);
}

void CageEditor::compact() {
  std::vector<int32_t> remap(V_.size(), -1);
  std::vector<Vec3> V;
  for (size_t v = 0; v < V_.size(); ++v)
    if (vertexAlive_[v]) {
      remap[v] = static_cast<int32_t>(V.size());
      V.push_back(V_[v]);
    }
  std::vector<std::array<int32_t, 3>> F;
  for (size_t f = 0; f < F_.size(); ++f)
    if (triangleAlive_[f]) F.push_back({remap[F_[f][0]], remap[F_[f][1]], remap[F_[f][2]]});
  V_ = std::move(V);
  F_ = std::move(F);
}

}  // namespace cagedeform
