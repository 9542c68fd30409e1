#include "cage/tighten_cage.h"

#include <cmath>
#include <cstdlib>

#include "cage/cage_editor.h"
#include "cage/point_triangle_distance.h"

namespace cagedeform {
namespace {

// Moves v to x, and its mirror partner w (when it has one) to the reflection of x.
bool moveWithPartner(CageEditor& editor, int32_t v, const Vec3& x, const MirrorPairs* mirror) {
  if (!editor.moveIsValid(v, x)) return false;
  const int32_t w = mirror ? mirror->partner[v] : -1;
  if (w < 0 || w == v) {
    editor.applyMove(v, x);
    return true;
  }
  const Vec3 before = editor.position(v);
  editor.applyMove(v, x);
  if (editor.moveIsValid(w, mirror->reflect(x))) {
    editor.applyMove(w, mirror->reflect(x));
    return true;
  }
  editor.applyMove(v, before);  // the cage as it was, which was valid
  return false;
}

// Tries p - step * away / |away|, halving the step up to `halvings` times; with `clearance` >
// 0, only where the new position keeps that distance from the mesh. @return accepted
bool tryMove(CageEditor& editor, int32_t v, const Vec3& p, const Vec3& away, double len, double step, int halvings,
             const MirrorPairs* mirror, const TriangleBvh* mesh = nullptr, double clearance = 0.0) {
  for (int attempt = 0; attempt <= halvings; ++attempt, step *= 0.5) {
    const Vec3 x = p - (step / len) * away;
    if (mesh && mesh->squaredDistance(x) < clearance * clearance) continue;
    if (moveWithPartner(editor, v, x, mirror)) return true;
  }
  return false;
}

// `d` kept within the mirror plane for a vertex on it.
Vec3 alongPlane(Vec3 d, int32_t v, const MirrorPairs* mirror) {
  if (mirror && mirror->onPlane(v)) d[mirror->axis] = 0.0;
  return d;
}

// Bounds of v's star (its triangles' corners).
Aabb starBounds(const CageEditor& editor, int32_t v) {
  Aabb box;
  for (int32_t f : editor.star(v))
    for (const Vec3& q : editor.corners(f).p) box.extend(q);
  return box;
}

// Mean length of the edges of v's triangles (each counted once per triangle).
double meanStarEdge(const CageEditor& editor, int32_t v) {
  double edges = 0.0;
  for (int32_t f : editor.star(v)) {
    const Triangle3 t = editor.corners(f);
    for (int k = 0; k < 3; ++k) edges += (t.p[k] - t.p[(k + 1) % 3]).norm();
  }
  return edges / (3.0 * static_cast<double>(editor.star(v).size()));
}

// The slide of TightenOptions::slide from p, whose area-weighted normal is `normal` (length
// len): kSlideDirections steps tilted kSlideTilt from -normal, in a fixed order. Extends
// `region` by every position tried. @return accepted
bool trySlide(CageEditor& editor, const TriangleBvh& mesh, int32_t v, const Vec3& p, const Vec3& normal, double len,
              const TightenOptions& options, const MirrorPairs* mirror, Aabb& region) {
  const double step = options.slide * meanStarEdge(editor, v);
  const Vec3 n = normal / len;
  const Vec3 t1 = (std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)).cross(n).normalized();
  const Vec3 t2 = n.cross(t1);
  for (int k = 0; k < kSlideDirections; ++k) {
    const double phi = 2.0 * M_PI * k / kSlideDirections;
    const Vec3 tangent = std::cos(phi) * t1 + std::sin(phi) * t2;
    // x = p - step * away: mostly along `tangent`, a little along -n.
    const Vec3 away = alongPlane(std::cos(kSlideTilt) * n - std::sin(kSlideTilt) * tangent, v, mirror);
    const double awayLen = away.norm();
    if (!(awayLen > 0.0)) continue;
    region.extend(p - (step / awayLen) * away);
    if (tryMove(editor, v, p, away, awayLen, step, 1, mirror, &mesh, options.clearance)) return true;
  }
  return false;
}

}  // namespace

Status tightenCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                   const TightenOptions& options, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                   TightenStats& stats, const Progress& progress, const MirrorPairs* mirror) {
  stats = TightenStats();
  if (mirror && !mirror->active()) mirror = nullptr;
  const std::vector<uint8_t>* movable = options.movable;
  if (movable && (mirror || movable->size() != V.size())) return Status::InvalidArgument;
  CageEditor editor(mesh, representatives, tolerance, V, F);
  const int n = static_cast<int>(V.size());
  // A vertex whose every attempt was refused is refused again as long as no accepted move has
  // touched the region its attempts were tested in (its star with every position tried, as
  // the checks see it: the mesh does not change, and only cage triangles overlapping that
  // region enter them). Such vertices are skipped: the same cage, fewer checks.
  constexpr size_t kMaxScan = 256;  // moves to look through before simply trying again
  std::vector<Aabb> moves;          // per accepted move: its star before and after
  std::vector<int64_t> refusedAt(n, -1);  // moves.size() when v was last refused; -1: try it
  std::vector<Aabb> refusedRegion(n);
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    if (!progress.report(static_cast<double>(sweep) / options.sweeps)) return Status::Cancelled;
    int moved = 0;
    for (int32_t v = 0; v < n; ++v) {
      if (movable && !(*movable)[v]) continue;
      const bool paired = mirror && mirror->partner[v] >= 0 && mirror->partner[v] != v;
      if (paired && mirror->partner[v] < v) continue;  // moved with its partner
      if (refusedAt[v] >= 0 && moves.size() - static_cast<size_t>(refusedAt[v]) <= kMaxScan) {
        bool touched = false;
        for (size_t k = static_cast<size_t>(refusedAt[v]); k < moves.size() && !touched; ++k)
          touched = moves[k].overlaps(refusedRegion[v]);
        if (!touched) {
          refusedAt[v] = static_cast<int64_t>(moves.size());
          continue;
        }
      }
      refusedAt[v] = -1;
      const Vec3 p = editor.position(v);
      Triangle3 nearest;
      const double distance = std::sqrt(mesh.squaredDistance(p, nearest));
      const double room = distance - options.clearance;
      if (!(room > 0.0)) continue;
      Aabb region = starBounds(editor, v);
      const Aabb before = region;
      bool accepted = false;
      // Moving by s changes the distance to the mesh by at most s: s < room keeps the clearance.
      if (options.towardNearest) {
        const Vec3 away = alongPlane(p - closestPointOnTriangle(p, nearest), v, mirror);
        const double len = away.norm();
        if (len > 0.0) {
          accepted = tryMove(editor, v, p, away, len, 0.8 * room, options.halvings, mirror);
          region.extend(p - ((0.8 * room) / len) * away);
        }
      }
      if (!accepted) {
        Vec3 normal = Vec3::Zero();
        for (int32_t f : editor.star(v)) {
          const Triangle3 t = editor.corners(f);
          normal += (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);  // area weighted
        }
        normal = alongPlane(normal, v, mirror);
        const double len = normal.norm();
        if (len > 0.0) {
          accepted = tryMove(editor, v, p, normal, len, 0.8 * room, options.halvings, mirror);
          region.extend(p - ((0.8 * room) / len) * normal);
          if (!accepted && options.slide > 0.0) accepted = trySlide(editor, mesh, v, p, normal, len, options, mirror, region);
        }
      }
      if (accepted) {
        ++moved;
        Aabb box = before;
        box.extend(starBounds(editor, v));
        if (paired) {  // the partner's star before (the reflection of v's) and after
          box.extend(mirror->reflect(before.lo));
          box.extend(mirror->reflect(before.hi));
          box.extend(starBounds(editor, mirror->partner[v]));
        }
        moves.push_back(box);
      } else if (!paired) {  // a pair's refusal also depends on the partner's region: no cache
        refusedAt[v] = static_cast<int64_t>(moves.size());
        refusedRegion[v] = region.inflated(2.0 * tolerance + 1e-12 * region.diagonal());
      }
    }
    stats.moves += moved;
    if (moved == 0) break;
  }
  return Status::Ok;
}

}  // namespace cagedeform
