#include "cage/tighten_cage.h"

#include <cmath>
#include <cstdlib>

#include "cage/cage_editor.h"
#include "cage/point_triangle_distance.h"

namespace cagedeform {
namespace {

// Tries p - step * away / |away|, halving the step up to `halvings` times. @return accepted
bool tryMove(CageEditor& editor, int32_t v, const Vec3& p, const Vec3& away, double len, double step, int halvings) {
  for (int attempt = 0; attempt <= halvings; ++attempt, step *= 0.5) {
    const Vec3 x = p - (step / len) * away;
    if (editor.moveIsValid(v, x)) {
      editor.applyMove(v, x);
      return true;
    }
  }
  return false;
}

}  // namespace

Status tightenCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                   const TightenOptions& options, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                   TightenStats& stats, const Progress& progress) {
  stats = TightenStats();
  CageEditor editor(mesh, representatives, tolerance, V, F);
  const int n = static_cast<int>(V.size());
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    if (!progress.report(static_cast<double>(sweep) / options.sweeps)) return Status::Cancelled;
    int moved = 0;
    for (int32_t v = 0; v < n; ++v) {
      const Vec3 p = editor.position(v);
      Triangle3 nearest;
      const double distance = std::sqrt(mesh.squaredDistance(p, nearest));
      const double room = distance - options.clearance;
      if (!(room > 0.0)) continue;
      // Moving by s changes the distance to the mesh by at most s: s < room keeps the clearance.
      if (options.towardNearest) {
        const Vec3 away = p - closestPointOnTriangle(p, nearest);
        const double len = away.norm();
        if (len > 0.0 && tryMove(editor, v, p, away, len, 0.8 * room, options.halvings)) {
          ++moved;
          continue;
        }
      }
      Vec3 normal = Vec3::Zero();
      for (int32_t f : editor.star(v)) {
        const Triangle3 t = editor.corners(f);
        normal += (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);  // area weighted
      }
      const double len = normal.norm();
      if (!(len > 0.0)) continue;
      if (tryMove(editor, v, p, normal, len, 0.8 * room, options.halvings)) ++moved;
    }
    stats.moves += moved;
    if (moved == 0) break;
  }
  return Status::Ok;
}

}  // namespace cagedeform
