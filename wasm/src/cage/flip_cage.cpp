#include "cage/flip_cage.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "cage/cage_editor.h"

namespace cagedeform {

Status flipToShrink(const TriangleBvh& mesh, const std::vector<Vec3>& representatives, double tolerance,
                    double minQuality, int passes, std::vector<Vec3>& V, std::vector<std::array<int32_t, 3>>& F,
                    FlipStats& stats, const Progress& progress, const std::vector<uint8_t>* movable) {
  stats = FlipStats();
  CageEditor editor(mesh, representatives, tolerance, V, F);
  // Volumes below this are rounding noise (the cage is in the unit frame, volumes ~ 1e-2).
  constexpr double kMinGain = 1e-12;
  struct Candidate {
    double change;
    int32_t a, b;
  };
  std::vector<Candidate> candidates;
  for (int pass = 0; pass < passes; ++pass) {
    if (!progress.report(static_cast<double>(pass) / passes)) return Status::Cancelled;
    candidates.clear();
    for (int32_t f = 0; f < static_cast<int32_t>(F.size()); ++f)
      for (int k = 0; k < 3; ++k) {
        const int32_t a = editor.triangle(f)[k], b = editor.triangle(f)[(k + 1) % 3];
        if (a > b) continue;  // each edge once
        if (movable && !(*movable)[a] && !(*movable)[b]) continue;
        const double change = editor.flipVolumeChange(a, b);
        if (change < -kMinGain) candidates.push_back({change, a, b});
      }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      return std::tie(x.change, x.a, x.b) < std::tie(y.change, y.a, y.b);
    });
    int flipped = 0;
    for (const Candidate& c : candidates) {
      double change = 0.0;
      // Earlier flips of this pass may have changed or removed the edge: rated again.
      if (!(editor.flipVolumeChange(c.a, c.b) < -kMinGain)) continue;
      if (editor.flipIsValid(c.a, c.b, minQuality, change)) {
        editor.applyFlip(c.a, c.b);
        ++flipped;
      } else {
        ++stats.refused;
      }
    }
    stats.flips += flipped;
    if (flipped == 0) break;
  }
  editor.compact();
  return Status::Ok;
}

}  // namespace cagedeform
