#include "cage/tighten_cage.h"

#include <cmath>

#include "cage/cage_editor.h"

namespace cagedeform {

Status tightenCage(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                   double clearance, int sweeps, int halvings, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                   TightenStats& stats, const Progress& progress) {
  stats = TightenStats();
  CageEditor editor(mesh, representatives, tolerance, V, F);
  const int n = static_cast<int>(V.size());
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    if (!progress.report(static_cast<double>(sweep) / sweeps)) return Status::Cancelled;
    int moved = 0;
    for (int32_t v = 0; v < n; ++v) {
      const Vec3 p = editor.position(v);
      const double room = std::sqrt(mesh.squaredDistance(p)) - clearance;
      if (!(room > 0.0)) continue;
      Vec3 normal = Vec3::Zero();
      for (int32_t f : editor.star(v)) {
        const Triangle3 t = editor.corners(f);
        normal += (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);  // area weighted
      }
      const double len = normal.norm();
      if (!(len > 0.0)) continue;
      // Moving by s changes the distance to the mesh by at most s: s < room keeps the clearance.
      double step = 0.8 * room;
      for (int attempt = 0; attempt <= halvings; ++attempt, step *= 0.5) {
        const Vec3 x = p - (step / len) * normal;
        if (editor.moveIsValid(v, x)) {
          editor.applyMove(v, x);
          ++moved;
          break;
        }
      }
    }
    stats.moves += moved;
    if (moved == 0) break;
  }
  return Status::Ok;
}

}  // namespace cagedeform
