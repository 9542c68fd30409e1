// Progress reporting and cancellation shared by the cage steps.
#pragma once

namespace cagedeform {

// Called with the step index (see CageStep in generate_cage.h) and the fraction of that step
// done; returning false cancels the computation (Status::Cancelled).
using ProgressCallback = bool (*)(void* context, int step, double fraction);

struct Progress {
  ProgressCallback callback = nullptr;
  void* context = nullptr;
  int step = 0;
  // @return false when the caller asked to stop
  bool report(double fraction) const { return callback == nullptr || callback(context, step, fraction); }
};

}  // namespace cagedeform
